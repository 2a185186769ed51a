//! [`ModelId`]: the models of the workbench, each with its name, its physics
//! in a line and how its engine is set up, written once in [`ModelId::spec`].

use serde::{Deserialize, Serialize};
use symbolic::Options;

/// A model of the workbench. The declaration order is the family table's
/// (each thin model beside its counterpart, then the toroidal ones).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModelId {
    /// The paper's 7-DOF Lagrangian model, thin discs.
    Symbolic,
    /// The multibody's equivalence configuration: thin stiff tires,
    /// suspension locked, the paper's law at static loads.
    MultibodyEquivalent,
    /// The paper's thin discs with its width stand-in: the camber part of
    /// the overturning moment (eq. 22) with each tire's qsx2 = ρ/R from its
    /// crown radius (`symbolic::Overturning::CrownOffset`).
    SymbolicThinMx,
    /// The Lagrangian model with toroidal tires and the exact front contact,
    /// constant static loads.
    SymbolicToroidalStatic,
    /// The equivalence configuration with the toroidal crown radii kept.
    MultibodyTorusEquivalent,
    /// The Lagrangian model with toroidal tires, the exact front contact and
    /// the quasi-static load transfer: the one compared with the full machine.
    SymbolicToroidal,
    /// The full multibody machine: suspensions, toroidal tires, PAC-MC
    /// combined slip with relaxation, dynamic loads.
    Multibody,
    /// A throwaway model that exists only in this crate's unit tests: the
    /// demonstration that adding a model is its variant, its `ALL` entry and
    /// its `spec` arm, nothing else (issue 18).
    #[cfg(test)]
    Throwaway,
}

/// How a model's engine is set up.
#[derive(Debug, Clone, Copy)]
pub enum Setup {
    /// The Lagrangian model, its options derived from the suite's options of
    /// the paper's model.
    Symbolic(fn(Options) -> Options),
    /// The rapier machine in this configuration.
    Multibody(fn() -> multibody::Config),
}

/// One catalogue entry.
#[derive(Debug, Clone, Copy)]
pub struct Spec {
    /// Name in files, reports, the CLI and Python.
    pub name: &'static str,
    /// What differs from the paper's model, in a few words.
    pub physics: &'static str,
    /// How the engine is set up.
    pub setup: Setup,
}

/// A model's engine, set up.
#[derive(Debug, Clone)]
pub enum Engine {
    /// The Lagrangian model with these options.
    Symbolic(Options),
    /// The multibody machine with this configuration.
    Multibody(multibody::Config),
}

/// A model name that is not in the catalogue.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown model `{name}`; known: {}", ModelId::names().join(", "))]
pub struct UnknownModel {
    /// The name given.
    pub name: String,
}

/// The suite's symbolic options with toroidal tires and the exact front
/// contact (pitch), loads as in `thin`: the counterpart of
/// `multibody::Config::equivalent_torus`.
pub fn toroidal_static_options(thin: Options) -> Options {
    Options {
        tire_shape: symbolic::TireShape::Toroidal,
        front_contact: symbolic::FrontContact::Exact,
        ..thin
    }
}

/// [`toroidal_static_options`] with the quasi-static load transfer in the
/// tire law (`LoadModel::QuasiStaticTransfer`): the simple model with the
/// richer machine's tire width and load transfer.
pub fn toroidal_options(thin: Options) -> Options {
    Options {
        loads: symbolic::LoadModel::QuasiStaticTransfer,
        ..toroidal_static_options(thin)
    }
}

/// The suite's symbolic options with the paper's width stand-in: qsx2 of
/// each tire derived from its crown radius, R qsx2 = ρ
/// (`symbolic::Overturning::CrownOffset`, docs/overturning-width.md).
pub fn thin_mx_options(thin: Options) -> Options {
    Options {
        overturning: symbolic::Overturning::CrownOffset,
        ..thin
    }
}

fn same(thin: Options) -> Options {
    thin
}

impl ModelId {
    /// Every model, in declaration (family-table) order.
    pub const ALL: &[ModelId] = &[
        ModelId::Symbolic,
        ModelId::MultibodyEquivalent,
        ModelId::SymbolicThinMx,
        ModelId::SymbolicToroidalStatic,
        ModelId::MultibodyTorusEquivalent,
        ModelId::SymbolicToroidal,
        ModelId::Multibody,
        #[cfg(test)]
        ModelId::Throwaway,
    ];

    /// The catalogue entry: **the one place a model is defined**.
    pub const fn spec(self) -> Spec {
        match self {
            ModelId::Symbolic => Spec {
                name: "symbolic",
                physics: "thin discs, 7 DOF (the paper's model)",
                setup: Setup::Symbolic(same),
            },
            ModelId::MultibodyEquivalent => Spec {
                name: "multibody_equivalent",
                physics: "thin stiff tires, suspension locked, paper's law",
                setup: Setup::Multibody(multibody::Config::equivalent),
            },
            ModelId::SymbolicThinMx => Spec {
                name: "symbolic_thin_mx",
                physics: "thin discs + the paper's width stand-in Mx = -R Z qsx2 phi, qsx2 = rho/R (eq. 22), 7 DOF",
                setup: Setup::Symbolic(thin_mx_options),
            },
            ModelId::SymbolicToroidalStatic => Spec {
                name: "symbolic_toroidal_static",
                physics: "toroidal tires, exact front contact (pitch), static loads, 7 DOF",
                setup: Setup::Symbolic(toroidal_static_options),
            },
            ModelId::MultibodyTorusEquivalent => Spec {
                name: "multibody_torus_equivalent",
                physics: "toroidal stiff tires, suspension locked, paper's law, drag at its centre of pressure",
                setup: Setup::Multibody(multibody::Config::equivalent_torus),
            },
            ModelId::SymbolicToroidal => Spec {
                name: "symbolic_toroidal",
                physics: "toroidal tires, exact front contact, quasi-static load transfer, 7 DOF",
                setup: Setup::Symbolic(toroidal_options),
            },
            ModelId::Multibody => Spec {
                name: "multibody",
                physics: "toroidal tires, suspensions, PAC-MC, relaxation, dynamic loads",
                setup: Setup::Multibody(multibody::Config::default),
            },
            #[cfg(test)]
            ModelId::Throwaway => Spec {
                name: "throwaway",
                physics: "thin discs with the quasi-static load transfer, 7 DOF",
                setup: Setup::Symbolic(|thin| Options {
                    loads: symbolic::LoadModel::QuasiStaticTransfer,
                    ..thin
                }),
            },
        }
    }

    /// The model's name in files, reports, the CLI and Python.
    pub const fn name(self) -> &'static str {
        self.spec().name
    }

    /// What differs from the paper's model, in a few words.
    pub const fn physics(self) -> &'static str {
        self.spec().physics
    }

    /// Whether the model runs on the rapier machine.
    pub const fn is_multibody(self) -> bool {
        matches!(self.spec().setup, Setup::Multibody(_))
    }

    /// The model of a name.
    pub fn from_name(name: &str) -> Result<Self, UnknownModel> {
        Self::ALL
            .iter()
            .copied()
            .find(|m| m.name() == name)
            .ok_or_else(|| UnknownModel {
                name: name.to_string(),
            })
    }

    /// Every model's name, in [`ALL`](Self::ALL) order.
    pub fn names() -> Vec<&'static str> {
        Self::ALL.iter().map(|m| m.name()).collect()
    }

    /// The engine, with the symbolic options derived from `thin` (the
    /// suite's options of the paper's model).
    pub fn engine(self, thin: Options) -> Engine {
        match self.spec().setup {
            Setup::Symbolic(f) => Engine::Symbolic(f(thin)),
            Setup::Multibody(f) => Engine::Multibody(f()),
        }
    }

    /// The symbolic options derived from `thin`; `None` for a multibody model.
    pub fn symbolic_options(self, thin: Options) -> Option<Options> {
        match self.engine(thin) {
            Engine::Symbolic(o) => Some(o),
            Engine::Multibody(_) => None,
        }
    }

    /// The multibody configuration; `None` for a symbolic model.
    pub fn multibody_config(self) -> Option<multibody::Config> {
        match self.engine(Options::default()) {
            Engine::Multibody(c) => Some(c),
            Engine::Symbolic(_) => None,
        }
    }
}

impl std::fmt::Display for ModelId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for ModelId {
    type Err = UnknownModel;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::from_name(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: the enum's declaration. Bug caught: a variant missing from
    /// `ALL` (every list derives from it) or two models sharing a name.
    #[test]
    fn all_lists_every_variant_once_by_a_unique_name() {
        assert_eq!(ModelId::ALL.len(), ModelId::Throwaway as usize + 1);
        for (i, m) in ModelId::ALL.iter().enumerate() {
            assert_eq!(*m as usize, i, "{m} out of declaration order");
            assert_eq!(ModelId::from_name(m.name()), Ok(*m));
        }
        let mut names = ModelId::names();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), ModelId::ALL.len());
        assert!(ModelId::from_name("bicycle").is_err());
    }

    /// Reference: the options each symbolic model is documented with. Bug
    /// caught: the toroidal model of the report running with static loads
    /// (the README's old `--tire-shape toroidal`) or a thin model with width.
    #[test]
    fn symbolic_models_carry_their_documented_options() {
        let thin = Options::default();
        let t = ModelId::SymbolicToroidal.symbolic_options(thin).unwrap();
        assert_eq!(t.loads, symbolic::LoadModel::QuasiStaticTransfer);
        assert_eq!(t.tire_shape, symbolic::TireShape::Toroidal);
        let s = ModelId::SymbolicToroidalStatic
            .symbolic_options(thin)
            .unwrap();
        assert_eq!(s.loads, thin.loads);
        assert_eq!(s, Options::toroidal());
        assert_eq!(ModelId::Symbolic.symbolic_options(thin), Some(thin));
        let mx = ModelId::SymbolicThinMx.symbolic_options(thin).unwrap();
        assert_eq!(mx.overturning, symbolic::Overturning::CrownOffset);
        assert_eq!(
            Options {
                overturning: thin.overturning,
                ..mx
            },
            thin
        );
        assert!(ModelId::Multibody.symbolic_options(thin).is_none());
        assert!(ModelId::Symbolic.multibody_config().is_none());
        assert!(ModelId::MultibodyEquivalent.is_multibody());
    }
}
