//! `--model`: any model of the catalogue by name, with its physics as the
//! help text, and the older flags (`--equivalent`, `--torus-equivalent`,
//! `--tire-shape`) resolved to the catalogue model they stand for.

use anyhow::{Result, bail};
use clap::ValueEnum;
use clap::builder::PossibleValue;

use ::compare::ModelId;

/// A catalogue model on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct ModelArg(pub(crate) ModelId);

/// Every catalogue model as a command-line value, in catalogue order.
const VARIANTS: [ModelArg; ModelId::ALL.len()] = {
    let mut out = [ModelArg(ModelId::Symbolic); ModelId::ALL.len()];
    let mut i = 0;
    while i < out.len() {
        out[i] = ModelArg(ModelId::ALL[i]);
        i += 1;
    }
    out
};

impl ValueEnum for ModelArg {
    fn value_variants<'a>() -> &'a [Self] {
        &VARIANTS
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.0.name()).help(self.0.physics()))
    }
}

impl std::fmt::Display for ModelArg {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.0.name())
    }
}

/// The multibody model `--equivalent` / `--torus-equivalent` stand for on
/// `--model multibody`; refused on any other model.
pub(crate) fn multibody_alias(model: ModelId, equivalent: bool, torus: bool) -> Result<ModelId> {
    if !(equivalent || torus) {
        return Ok(model);
    }
    if model != ModelId::Multibody {
        bail!(
            "--equivalent and --torus-equivalent apply to --model multibody only (or name the \
             configuration: --model multibody_equivalent / multibody_torus_equivalent)"
        );
    }
    Ok(if torus {
        ModelId::MultibodyTorusEquivalent
    } else {
        ModelId::MultibodyEquivalent
    })
}

/// The symbolic model a tire shape stands for on `--model symbolic`:
/// toroidal is [`ModelId::SymbolicToroidalStatic`] (static loads; the
/// report's `symbolic_toroidal` adds the load transfer); refused on any other
/// model.
pub(crate) fn tire_shape_alias(
    model: ModelId,
    shape: Option<symbolic::TireShape>,
) -> Result<ModelId> {
    match (shape, model) {
        (None, m) => Ok(m),
        (Some(symbolic::TireShape::Thin), ModelId::Symbolic) => Ok(ModelId::Symbolic),
        (Some(symbolic::TireShape::Toroidal), ModelId::Symbolic) => {
            Ok(ModelId::SymbolicToroidalStatic)
        }
        _ => bail!(
            "--tire-shape applies to --model symbolic only (or name the model: --model \
             symbolic_toroidal_static / symbolic_toroidal)"
        ),
    }
}
