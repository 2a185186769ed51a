//! Road friction, model-neutral: the one scaling of a tire's data by the
//! road's friction scale μ ([`TireParams::on_friction`]) and the map of μ
//! over the road ([`FrictionMap`]: rectangles, a μ-split). Both models use
//! these, so a low-grip road means the same thing to each.
//!
//! The scaling is Pacejka's λμ on the paper's Magic Formulas (eqs. 20–21):
//! the peaks Dx, Dy are multiplied by μ and the stiffness factors Bx, By, Bφ
//! divided by it, so B·C·D (the slip and camber stiffnesses at the origin)
//! is kept and only the grip changes. The shape factors C, the curvatures E,
//! the moment coefficients and the pneumatic trail are the dry tire's.

use serde::{Deserialize, Serialize};

use crate::ranges::FRICTION_SCALE;
use crate::tire_params::TireParams;

/// Friction scale of a road where no patch says otherwise: the vehicle's
/// own tire data [-].
pub const DRY: f64 = 1.0;

impl TireParams {
    /// The tire's data on a road of friction scale `mu` [-] (μ > 0): peaks
    /// Dx, Dy times μ, stiffness factors Bx, By, Bφ over μ; everything else
    /// as it is. At μ = 1 exactly the data are returned unchanged, bit for
    /// bit (no multiply-and-divide round trip).
    pub fn on_friction(&self, mu: f64) -> TireParams {
        let mut p = self.clone();
        if mu != DRY {
            p.dx *= mu;
            p.dy *= mu;
            p.bx /= mu;
            p.by /= mu;
            p.b_phi /= mu;
        }
        p
    }
}

/// A rectangle of scaled friction, paper axes (x forward, y right); it
/// contains the points with x_min ≤ x < x_max and y_min ≤ y < y_max.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionPatch {
    /// Lower x bound [m].
    pub x_min: f64,
    /// Upper x bound [m].
    pub x_max: f64,
    /// Lower y bound [m].
    pub y_min: f64,
    /// Upper y bound [m].
    pub y_max: f64,
    /// Friction scale μ over the vehicle's tire data [-].
    pub scale: f64,
}

impl FrictionPatch {
    /// Whether the patch contains the paper point (x, y) [m].
    pub fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.x_min && x < self.x_max && y >= self.y_min && y < self.y_max
    }
}

/// The road's friction scale over the plane: the first patch that contains
/// a point sets its scale, elsewhere it is [`DRY`]. Written as the list of
/// patches (`friction = [ {...}, ... ]` in a road description).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct FrictionMap {
    /// The patches, in priority order.
    pub patches: Vec<FrictionPatch>,
}

/// A friction map that breaks a rule: the field (`road.friction[i].scale`),
/// its value and the rule.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("field `{field}` = {value}: {rule}")]
pub struct FrictionError {
    /// Dotted path of the field at fault.
    pub field: String,
    /// Its value.
    pub value: f64,
    /// The rule it breaks.
    pub rule: String,
}

impl From<Vec<FrictionPatch>> for FrictionMap {
    fn from(patches: Vec<FrictionPatch>) -> Self {
        Self { patches }
    }
}

impl FrictionMap {
    /// Two friction levels split along the line y = `y_split` [m] (paper
    /// axes): `left` for y < y_split, `right` for y ≥ y_split [-]; two
    /// half-plane patches.
    pub fn mu_split(y_split: f64, left: f64, right: f64) -> Self {
        let far = f64::MAX;
        let half = |y_min, y_max, scale| FrictionPatch {
            x_min: -far,
            x_max: far,
            y_min,
            y_max,
            scale,
        };
        vec![half(-far, y_split, left), half(y_split, far, right)].into()
    }

    /// Friction scale at the paper point (x, y) [m] → [-].
    pub fn scale_at(&self, x: f64, y: f64) -> f64 {
        self.patches
            .iter()
            .find(|p| p.contains(x, y))
            .map_or(DRY, |p| p.scale)
    }

    /// Whether the map is [`DRY`] everywhere by construction (no patch).
    pub fn is_empty(&self) -> bool {
        self.patches.is_empty()
    }

    /// Check every patch: a scale in [`FRICTION_SCALE`], non-empty ranges
    /// (infinite bounds allowed: a half-plane; NaN refused). Fields are
    /// named `road.friction[i].…`.
    pub fn check(&self) -> Result<(), FrictionError> {
        for (i, p) in self.patches.iter().enumerate() {
            if let Err(rule) = FRICTION_SCALE.check(p.scale) {
                return Err(FrictionError {
                    field: format!("road.friction[{i}].scale"),
                    value: p.scale,
                    rule,
                });
            }
            for (lo, hi, axis) in [(p.x_min, p.x_max, "x"), (p.y_min, p.y_max, "y")] {
                if lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less) {
                    return Err(FrictionError {
                        field: format!("road.friction[{i}].{axis}_max"),
                        value: hi,
                        rule: format!("must exceed {axis}_min = {lo}"),
                    });
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
