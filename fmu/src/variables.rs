//! The FMU's variables and their value references, written once: the
//! independent time, the three input torques, the start parameters, the
//! model's name, and every signal of `compare::signals::SIGNALS` as an
//! output (in the table's order). The model description and the instance
//! both read this table, so a value reference cannot mean two things.

use compare::signals::{SIGNALS, Signal};

/// A value reference of FMI 3.0 [-].
pub type ValueRef = u32;

/// The independent variable, time [s].
pub const VR_TIME: ValueRef = 0;
/// The first input torque; the three are consecutive.
pub const VR_INPUT0: ValueRef = 1;
/// The first start parameter; the [`Param`]s are consecutive.
pub const VR_PARAM0: ValueRef = VR_INPUT0 + INPUTS.len() as ValueRef;
/// The model's name (a String parameter).
pub const VR_MODEL: ValueRef = VR_PARAM0 + Param::ALL.len() as ValueRef;
/// The first output: `SIGNALS[i]` has `VR_OUTPUT0 + i`.
pub const VR_OUTPUT0: ValueRef = VR_MODEL + 1;

/// One input torque: its name (the `timeseries.csv` column's), meaning.
#[derive(Debug, Clone, Copy)]
pub struct InputVar {
    /// Name, with its unit as a suffix (the `timeseries.csv` column).
    pub name: &'static str,
    /// What it is.
    pub description: &'static str,
}

/// The three torques, in `interface::Inputs` order (rear, front, steer) [N m].
pub const INPUTS: [InputVar; 3] = [
    InputVar {
        name: "tau_rear_nm",
        description: "rear drive torque τwr, held over each communication step",
    },
    InputVar {
        name: "tau_front_nm",
        description: "front drive torque τwf, held over each communication step",
    },
    InputVar {
        name: "tau_steer_nm",
        description: "steering torque τδ, > 0 steers right, held over each communication step",
    },
];

/// The unit of the input torques.
pub const TORQUE_UNIT: &str = "N m";

/// A Float64 parameter, set before the end of initialization.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    /// Initial forward speed [m/s].
    SpeedMps,
    /// Initial roll φ [rad].
    RollRad,
    /// Initial steer δ [rad].
    SteerRad,
    /// Initial yaw rate ψ̇ [rad/s].
    YawRateRadps,
    /// The fixed communication step [s].
    CommunicationStepS,
}

impl Param {
    /// Every parameter, in value-reference order.
    pub const ALL: [Param; 5] = [
        Param::SpeedMps,
        Param::RollRad,
        Param::SteerRad,
        Param::YawRateRadps,
        Param::CommunicationStepS,
    ];

    /// Its variable name, unit and description.
    pub const fn info(self) -> (&'static str, &'static str, &'static str) {
        match self {
            Param::SpeedMps => (
                "initial_speed_mps",
                "m/s",
                "initial forward speed, wheels rolling without slip",
            ),
            Param::RollRad => (
                "initial_roll_rad",
                "rad",
                "initial roll φ, positive leaning right",
            ),
            Param::SteerRad => (
                "initial_steer_rad",
                "rad",
                "initial steer δ, positive turning right",
            ),
            Param::YawRateRadps => (
                "initial_yaw_rate_radps",
                "rad/s",
                "initial yaw rate ψ̇, positive turning right",
            ),
            Param::CommunicationStepS => (
                "communication_step_s",
                "s",
                "the fixed communication step: every fmi3DoStep advances the model by it",
            ),
        }
    }

    /// Its value reference.
    pub fn vr(self) -> ValueRef {
        let i = Param::ALL.iter().position(|p| *p == self).unwrap_or(0);
        VR_PARAM0 + i as ValueRef
    }
}

/// What a value reference names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variable {
    /// Time [s].
    Time,
    /// Input torque `i` of [`INPUTS`].
    Input(usize),
    /// A start parameter.
    Param(Param),
    /// The model's name (String).
    Model,
    /// Output `i`: `SIGNALS[i]`.
    Output(usize),
}

impl Variable {
    /// The variable of value reference `vr`, if there is one.
    pub fn of(vr: ValueRef) -> Option<Variable> {
        let i = usize::try_from(vr).ok()?;
        let input0 = VR_INPUT0 as usize;
        let param0 = VR_PARAM0 as usize;
        let output0 = VR_OUTPUT0 as usize;
        match vr {
            VR_TIME => Some(Variable::Time),
            VR_MODEL => Some(Variable::Model),
            _ if (input0..param0).contains(&i) => Some(Variable::Input(i - input0)),
            _ if (param0..param0 + Param::ALL.len()).contains(&i) => {
                Some(Variable::Param(Param::ALL[i - param0]))
            }
            _ if (output0..output0 + SIGNALS.len()).contains(&i) => {
                Some(Variable::Output(i - output0))
            }
            _ => None,
        }
    }
}

/// Every output, with its value reference.
pub fn outputs() -> impl Iterator<Item = (ValueRef, &'static Signal)> {
    SIGNALS
        .iter()
        .enumerate()
        .map(|(i, s)| (VR_OUTPUT0 + i as ValueRef, s))
}

/// The highest value reference in use.
pub fn last_vr() -> ValueRef {
    VR_OUTPUT0 + SIGNALS.len() as ValueRef - 1
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: FMI 3.0 §2.4.7 (every value reference names one variable).
    /// Bug caught: two variables given one value reference, or a gap/overlap
    /// between the blocks (inputs, parameters, model, outputs).
    #[test]
    fn every_value_reference_names_exactly_one_variable() {
        let mut seen = Vec::new();
        for vr in 0..=last_vr() + 3 {
            if let Some(v) = Variable::of(vr) {
                assert!(!seen.contains(&v), "vr {vr} names {v:?} twice");
                seen.push(v);
            }
        }
        assert_eq!(
            seen.len(),
            1 + INPUTS.len() + Param::ALL.len() + 1 + SIGNALS.len()
        );
        assert_eq!(Variable::of(last_vr() + 1), None);
        for p in Param::ALL {
            assert_eq!(Variable::of(p.vr()), Some(Variable::Param(p)));
        }
        for (vr, s) in outputs() {
            let Some(Variable::Output(i)) = Variable::of(vr) else {
                panic!("output {} has no output vr", s.name);
            };
            assert_eq!(SIGNALS[i].name, s.name);
        }
    }
}
