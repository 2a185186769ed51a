//! The observation as one table of named signals ([`SIGNALS`]): name (the
//! `timeseries.csv` column's), unit, meaning and accessor, in the fixed
//! order of the observation vector a controller or Python's `observe()`
//! sees. The CSV, the MCAP channels, Python's columns and the FMU's outputs
//! all read it, so the names cannot drift apart; a plant's own signals are
//! tables of the same [`Signal`] over its own observation. Uses only
//! `observation`.

use crate::observation::Observation;

/// Which part of the machine a signal belongs to: the MCAP log groups the
/// wheels' signals under `rear` and `front`, without the prefix.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// The machine as a whole (motion, attitude, power).
    Machine,
    /// The rear wheel and tire; the name starts with `rear_`.
    Rear,
    /// The front wheel and tire; the name starts with `front_`.
    Front,
}

impl Part {
    /// The name prefix of the part's signals (empty for the machine).
    pub fn prefix(self) -> &'static str {
        match self {
            Part::Machine => "",
            Part::Rear => "rear_",
            Part::Front => "front_",
        }
    }
}

/// One signal of an observation of type `T` (the common [`Observation`]
/// by default, or a plant's own).
#[derive(Debug, Clone, Copy)]
pub struct Signal<T = Observation> {
    /// Name: the `timeseries.csv` column, with its unit as a suffix.
    pub name: &'static str,
    /// SI unit (`"-"` for a ratio).
    pub unit: &'static str,
    /// What it is, in a few words.
    pub description: &'static str,
    /// The part it belongs to, whose prefix starts the name.
    pub part: Part,
    /// Its value in an observation.
    pub get: fn(&T) -> f64,
}

/// A signal's name, unit and meaning, without its accessor: what a run
/// keeps of a plant's own signals beside their values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SignalInfo {
    /// Name, with its unit as a suffix.
    pub name: &'static str,
    /// SI unit (`"-"` for a ratio).
    pub unit: &'static str,
    /// What it is, in a few words.
    pub description: &'static str,
}

impl<T> Signal<T> {
    /// Its name, unit and meaning.
    pub const fn info(&self) -> SignalInfo {
        SignalInfo {
            name: self.name,
            unit: self.unit,
            description: self.description,
        }
    }

    /// Its name without its part's prefix (`fx_n` for `rear_fx_n`).
    pub fn short_name(&self) -> &'static str {
        self.name
            .strip_prefix(self.part.prefix())
            .unwrap_or(self.name)
    }
}

/// The infos of a table of signals, in order.
pub fn infos<T>(table: &[Signal<T>]) -> Vec<SignalInfo> {
    table.iter().map(Signal::info).collect()
}

/// The values of a table of signals in `x`, in order.
pub fn values<T>(table: &[Signal<T>], x: &T) -> Vec<f64> {
    table.iter().map(|s| (s.get)(x)).collect()
}

/// Signals before the three input torques in `timeseries.csv` (after `t_s`) [-].
pub const HEAD_LEN: usize = 9;

/// A signal of the machine as a whole.
pub const fn s<T>(
    name: &'static str,
    unit: &'static str,
    description: &'static str,
    get: fn(&T) -> f64,
) -> Signal<T> {
    w(Part::Machine, name, unit, description, get)
}

/// A signal of `part` (a wheel's: [`Part::Rear`] or [`Part::Front`]).
pub const fn w<T>(
    part: Part,
    name: &'static str,
    unit: &'static str,
    description: &'static str,
    get: fn(&T) -> f64,
) -> Signal<T> {
    Signal {
        name,
        unit,
        description,
        part,
        get,
    }
}

/// Every signal of an [`Observation`], in the observation vector's order
/// (the `timeseries.csv` order without `t_s` and the input torques).
pub const SIGNALS: [Signal; 32] = [
    s("x_m", "m", "position of A, inertial x", |o| o.x),
    s("y_m", "m", "position of A, inertial y", |o| o.y),
    s("yaw_rad", "rad", "yaw ψ", |o| o.yaw),
    s("roll_rad", "rad", "roll φ, positive leaning right", |o| {
        o.roll
    }),
    s(
        "steer_rad",
        "rad",
        "steer δ, positive turning right",
        |o| o.steer,
    ),
    s("speed_mps", "m/s", "horizontal speed of A", |o| o.speed),
    s(
        "yaw_rate_radps",
        "rad/s",
        "yaw rate ψ̇, positive turning right",
        |o| o.yaw_rate,
    ),
    s("roll_rate_radps", "rad/s", "roll rate φ̇", |o| {
        o.roll_rate
    }),
    s("steer_rate_radps", "rad/s", "steer rate δ̇", |o| {
        o.steer_rate
    }),
    w(
        Part::Rear,
        "rear_fx_n",
        "N",
        "rear longitudinal force X",
        |o| o.rear.fx,
    ),
    w(Part::Rear, "rear_fy_n", "N", "rear lateral force Y", |o| {
        o.rear.fy
    }),
    w(Part::Rear, "rear_fz_n", "N", "rear vertical load Z", |o| {
        o.rear.fz
    }),
    w(
        Part::Rear,
        "rear_lambda",
        "-",
        "rear practical longitudinal slip λ",
        |o| o.rear.lambda,
    ),
    w(
        Part::Rear,
        "rear_alpha_rad",
        "rad",
        "rear slip angle α",
        |o| o.rear.alpha,
    ),
    w(
        Part::Front,
        "front_fx_n",
        "N",
        "front longitudinal force X",
        |o| o.front.fx,
    ),
    w(
        Part::Front,
        "front_fy_n",
        "N",
        "front lateral force Y",
        |o| o.front.fy,
    ),
    w(
        Part::Front,
        "front_fz_n",
        "N",
        "front vertical load Z",
        |o| o.front.fz,
    ),
    w(
        Part::Front,
        "front_lambda",
        "-",
        "front practical longitudinal slip λ",
        |o| o.front.lambda,
    ),
    w(
        Part::Front,
        "front_alpha_rad",
        "rad",
        "front slip angle α",
        |o| o.front.alpha,
    ),
    s(
        "drive_power_w",
        "W",
        "power of the two drive torques",
        |o| o.drive_power,
    ),
    s("u_mps", "m/s", "forward velocity of A in Σ1", |o| o.u),
    s("v_mps", "m/s", "lateral velocity of A in Σ1", |o| o.v),
    w(
        Part::Rear,
        "rear_camber_rad",
        "rad",
        "rear camber φ*",
        |o| o.rear.camber,
    ),
    w(
        Part::Rear,
        "rear_sigma",
        "-",
        "rear total theoretical slip σ",
        |o| o.rear.sigma,
    ),
    w(
        Part::Rear,
        "rear_mx_nm",
        "N m",
        "rear overturning moment Mx",
        |o| o.rear.mx,
    ),
    w(
        Part::Rear,
        "rear_mz_nm",
        "N m",
        "rear aligning moment Mz",
        |o| o.rear.mz,
    ),
    w(
        Part::Rear,
        "rear_spin_rate_radps",
        "rad/s",
        "rear wheel spin rate θ̇ (negative rolling forward)",
        |o| o.rear.spin_rate,
    ),
    w(
        Part::Front,
        "front_camber_rad",
        "rad",
        "front camber φ*",
        |o| o.front.camber,
    ),
    w(
        Part::Front,
        "front_sigma",
        "-",
        "front total theoretical slip σ",
        |o| o.front.sigma,
    ),
    w(
        Part::Front,
        "front_mx_nm",
        "N m",
        "front overturning moment Mx",
        |o| o.front.mx,
    ),
    w(
        Part::Front,
        "front_mz_nm",
        "N m",
        "front aligning moment Mz",
        |o| o.front.mz,
    ),
    w(
        Part::Front,
        "front_spin_rate_radps",
        "rad/s",
        "front wheel spin rate θ̇ (negative rolling forward)",
        |o| o.front.spin_rate,
    ),
];

/// The three input torques, in `timeseries.csv` order (after the first
/// [`HEAD_LEN`] signals).
pub const INPUT_SIGNALS: [Signal<interface::Inputs>; 3] = [
    s(
        "tau_steer_nm",
        "N m",
        "steering torque τ, positive steering right",
        |u| u.tau_steer,
    ),
    s("tau_rear_nm", "N m", "rear drive torque τwr", |u| {
        u.tau_rear
    }),
    s("tau_front_nm", "N m", "front drive torque τwf", |u| {
        u.tau_front
    }),
];

/// The names of [`SIGNALS`], in order.
pub fn names() -> Vec<&'static str> {
    SIGNALS.iter().map(|s| s.name).collect()
}

/// The observation as the vector of [`SIGNALS`], in order.
pub fn vector(obs: &Observation) -> [f64; SIGNALS.len()] {
    std::array::from_fn(|i| (SIGNALS[i].get)(obs))
}

/// The signals of `part`, in [`SIGNALS`] order.
pub fn of_part(part: Part) -> impl Iterator<Item = &'static Signal> {
    SIGNALS.iter().filter(move |s| s.part == part)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::observation::WheelSignals;

    /// Reference: the naming rule of the table (a wheel's signal starts with
    /// its part's prefix; the two wheels have the same signals). Bug caught:
    /// a wheel signal filed under the wrong part, which the MCAP log would
    /// show under the other wheel or the machine.
    #[test]
    fn wheel_signals_carry_their_prefix_and_both_wheels_the_same() {
        for s in &SIGNALS {
            assert!(s.name.starts_with(s.part.prefix()), "{}", s.name);
            if s.part == Part::Machine {
                assert!(!s.name.starts_with("rear_") && !s.name.starts_with("front_"));
            }
        }
        let rear: Vec<_> = of_part(Part::Rear).map(Signal::short_name).collect();
        let front: Vec<_> = of_part(Part::Front).map(Signal::short_name).collect();
        assert_eq!(rear, front);
        let mut all = names();
        all.sort_unstable();
        all.dedup();
        assert_eq!(all.len(), SIGNALS.len(), "names are unique");
    }

    /// Reference: each wheel's accessor reads its own wheel. Bug caught: a
    /// front signal reading the rear wheel (a copy-paste slip in the table).
    #[test]
    fn each_wheel_signal_reads_its_own_wheel() {
        let wheel = |k: f64| WheelSignals {
            fx: k,
            fy: k,
            fz: k,
            lambda: k,
            alpha: k,
            camber: k,
            sigma: k,
            mx: k,
            mz: k,
            spin_rate: k,
            ..WheelSignals::default()
        };
        let o = Observation {
            t: 0.0,
            x: 0.0,
            y: 0.0,
            yaw: 0.0,
            roll: 0.0,
            steer: 0.0,
            speed: 0.0,
            u: 0.0,
            v: 0.0,
            yaw_rate: 0.0,
            roll_rate: 0.0,
            steer_rate: 0.0,
            rear: wheel(1.0),
            front: wheel(2.0),
            drive_power: 0.0,
        };
        for s in of_part(Part::Rear) {
            assert_eq!((s.get)(&o), 1.0, "{}", s.name);
        }
        for s in of_part(Part::Front) {
            assert_eq!((s.get)(&o), 2.0, "{}", s.name);
        }
    }
}
