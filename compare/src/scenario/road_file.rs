//! The `[road]` section of a manoeuvre file: the road the models drive on
//! (flat, or a height field read from a file; friction patches; a
//! μ-split), turned into a [`multibody::Road`] and a friction map.
//!
//! ```toml
//! [road]
//! height_field = "../roads/bump.toml"   # optional: x0, y0, dx, dy, heights (m, paper axes),
//!                                      # relative to the manoeuvre file; absent: the plane z = 0
//! mu_split = { y_m = 0.0, left = 0.3, right = 1.0 }   # optional: friction scale for y < y_m, y ≥ y_m
//! friction = [ { x_min = 50.0, x_max = inf, y_min = -inf, y_max = inf, scale = 0.4 } ]
//! ```
//!
//! Patches come first (the first containing a point sets its friction scale),
//! then the μ-split; elsewhere the scale is 1. The friction map
//! ([`RoadSection::friction_map`], `vehicle::FrictionMap`) is every model's:
//! the symbolic models take it too, but not a height field, which is refused
//! for them by name ([`crate::scenario::manoeuvre::refuse_for_symbolic`]).

use std::path::{Path, PathBuf};

use multibody::road::{HeightGrid, Road, Surface};
use serde::{Deserialize, Serialize};
use vehicle::friction::{FrictionMap, FrictionPatch};
use vehicle::ranges::FRICTION_SCALE;

use crate::scenario::check::{Checker, ManoeuvreError, parse_error};

/// The `[road]` section as written.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoadSection {
    /// Height-field file (TOML: `x0`, `y0`, `dx`, `dy` [m], `heights[i][j]` [m]
    /// at (x0 + i dx, y0 + j dy), paper axes, up positive), relative to the
    /// manoeuvre file; absent: flat.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height_field: Option<PathBuf>,
    /// Two friction levels split along a line of constant y.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mu_split: Option<MuSplit>,
    /// Rectangles of scaled friction [m, -], checked before the μ-split.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub friction: Vec<FrictionPatch>,
    /// The height field as read at load time (not written back).
    #[serde(skip)]
    pub grid: Option<HeightGrid>,
}

/// A μ-split: friction scale `left` for y < `y_m`, `right` for y ≥ `y_m`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MuSplit {
    /// The split line's y, paper axes (y to the right) [m].
    pub y_m: f64,
    /// Friction scale on the left, over the vehicle's tire data [-].
    pub left: f64,
    /// Friction scale on the right [-].
    pub right: f64,
}

impl RoadSection {
    /// Read the height field named by the section, relative to `manoeuvre_file`.
    pub(crate) fn load(&mut self, manoeuvre_file: &Path) -> Result<(), ManoeuvreError> {
        let Some(rel) = &self.height_field else {
            return Ok(());
        };
        let k = Checker::new(manoeuvre_file, "");
        let dir = manoeuvre_file.parent().unwrap_or(Path::new(""));
        let path = dir.join(rel);
        let shown = rel.display();
        let text = std::fs::read_to_string(&path).map_err(|e| {
            k.fail_text(
                "road.height_field",
                &shown,
                format!("cannot read {}: {e}", path.display()),
            )
        })?;
        let grid: HeightGrid = toml::from_str(&text).map_err(|e| {
            k.fail_text(
                "road.height_field",
                &shown,
                format!("{}: not a height grid: {}", path.display(), e.message()),
            )
        })?;
        self.grid = Some(grid);
        Ok(())
    }

    /// The `[road]` table of a TOML file (a manoeuvre file's, or a file
    /// holding only that table), read, loaded relative to the file and
    /// checked; the file's other tables are not looked at.
    pub fn from_file(path: &Path) -> Result<Self, ManoeuvreError> {
        let k = Checker::new(path, "");
        let text = std::fs::read_to_string(path).map_err(|source| ManoeuvreError::Io {
            file: path.to_path_buf(),
            source,
        })?;
        let table: toml::Table = toml::from_str(&text).map_err(|e| parse_error(&text, path, &e))?;
        let Some(road) = table.get("road") else {
            return Err(k.fail_text("road", "(absent)", "the file must hold a [road] table"));
        };
        let mut road = RoadSection::deserialize(road.clone())
            .map_err(|e| k.fail_text("road", "(the table)", e.message()))?;
        road.load(path)?;
        road.check(path)?;
        Ok(road)
    }

    /// The multibody road of this section.
    pub fn road(&self) -> Road {
        let surface = match &self.grid {
            Some(g) => Surface::HeightField(g.clone()),
            None => Surface::Flat,
        };
        Road {
            surface,
            friction: self.friction_map(),
        }
    }

    /// The friction map of this section, model-neutral: the patches, then
    /// the μ-split's two half-planes.
    pub fn friction_map(&self) -> FrictionMap {
        let mut map = FrictionMap::from(self.friction.clone());
        if let Some(s) = self.mu_split {
            map.patches
                .extend(FrictionMap::mu_split(s.y_m, s.left, s.right).patches);
        }
        map
    }

    /// Whether the section is just the flat road with the vehicle's friction.
    pub fn is_plain(&self) -> bool {
        self.height_field.is_none() && self.mu_split.is_none() && self.friction.is_empty()
    }

    /// Check the section (after [`RoadSection::load`]); the first violation is returned.
    pub(crate) fn check(&self, file: &Path) -> Result<(), ManoeuvreError> {
        let k = Checker::new(file, "");
        if let Some(s) = self.mu_split {
            k.finite("road.mu_split.y_m", s.y_m)?;
            k.within("road.mu_split.left", s.left, &FRICTION_SCALE)?;
            k.within("road.mu_split.right", s.right, &FRICTION_SCALE)?;
        }
        if let (Some(path), None) = (&self.height_field, &self.grid) {
            return Err(k.fail_text(
                "road.height_field",
                path.display(),
                "was not read: load the manoeuvre with Manoeuvre::from_file",
            ));
        }
        self.road().check().map_err(|(field, value, rule)| {
            let field = field.replacen("road.surface", "road.height_field", 1);
            k.fail(&field, value, rule)
        })
    }
}
