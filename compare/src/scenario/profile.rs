//! Time profiles: the open-loop inputs and the rider's targets as functions
//! of time, in the unit of the signal they drive.
//!
//! In TOML a profile is a table tagged by `kind`, for instance
//! `{ kind = "ramp", t0_s = 1.0, t1_s = 5.0, from = 0.0, to = 0.075 }`.

use std::f64::consts::TAU;

use serde::{Deserialize, Serialize};

use vehicle::{Range, fmt_value};

use crate::scenario::check::{Checker, ManoeuvreError};
use crate::scenario::ranges;

/// A scalar function of time. Values are in the unit of the signal the
/// profile drives (N m for a torque, m/s for a speed target, rad/s for a
/// yaw-rate target, rad for a roll target); times are in seconds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Profile {
    /// The same value at all times.
    Constant {
        /// The value [signal unit].
        value: f64,
    },
    /// `before` until `t_s`, `after` from `t_s` on (inclusive).
    Step {
        /// Switching time [s].
        t_s: f64,
        /// Value before the step [signal unit].
        before: f64,
        /// Value from the step on [signal unit].
        after: f64,
    },
    /// `from` until `t0_s`, linear to `to` at `t1_s`, then `to`.
    Ramp {
        /// Start of the ramp [s].
        t0_s: f64,
        /// End of the ramp, after `t0_s` [s].
        t1_s: f64,
        /// Value up to `t0_s` [signal unit].
        from: f64,
        /// Value from `t1_s` on [signal unit].
        to: f64,
    },
    /// `base + amplitude` on [t0_s, t0_s + width_s), `base` elsewhere.
    Pulse {
        /// Start of the pulse [s].
        t0_s: f64,
        /// Duration of the pulse, positive [s].
        width_s: f64,
        /// Height of the pulse above the base [signal unit].
        amplitude: f64,
        /// Value outside the pulse [signal unit]; default 0.
        #[serde(default)]
        base: f64,
    },
    /// `offset + amplitude sin(2π frequency_hz (t − t0_s) + phase_rad)` on
    /// [t0_s, t1_s), `offset` elsewhere: time runs from the sine's start, so
    /// a zero phase starts it without a jump.
    Sine {
        /// Amplitude [signal unit].
        amplitude: f64,
        /// Frequency, not negative [Hz].
        frequency_hz: f64,
        /// Phase at `t0_s` [rad]; default 0.
        #[serde(default)]
        phase_rad: f64,
        /// Mean value, and the value outside [t0_s, t1_s) [signal unit]; default 0.
        #[serde(default)]
        offset: f64,
        /// Start of the sine [s]; default 0.
        #[serde(default)]
        t0_s: f64,
        /// End of the sine, after `t0_s` [s]; default: never ends.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        t1_s: Option<f64>,
    },
    /// Linear interpolation through the points (`t_s[i]`, `value[i]`), held
    /// at the first and last value outside the table.
    Table {
        /// Times, strictly increasing, at least one [s].
        t_s: Vec<f64>,
        /// Values, as many as times [signal unit].
        value: Vec<f64>,
    },
    /// The sum of other profiles, e.g. a constant plus a pulse.
    Sum {
        /// The terms, at least one.
        terms: Vec<Profile>,
    },
}

impl Profile {
    /// The time after which the profile no longer changes [s]: 0 for a
    /// constant, the switch, the ramp's or pulse's end, the table's last
    /// time, the latest of a sum's terms; `None` for a sine without end.
    pub fn last_change_s(&self) -> Option<f64> {
        match self {
            Profile::Constant { .. } => Some(0.0),
            Profile::Step { t_s, .. } => Some(*t_s),
            Profile::Ramp { t1_s, .. } => Some(*t1_s),
            Profile::Pulse { t0_s, width_s, .. } => Some(t0_s + width_s),
            Profile::Sine { t1_s, .. } => *t1_s,
            Profile::Table { t_s, .. } => t_s.last().copied(),
            Profile::Sum { terms } => terms
                .iter()
                .map(Profile::last_change_s)
                .try_fold(0.0, |a: f64, t| t.map(|t| a.max(t))),
        }
    }

    /// The value at time `t` [s], in the unit of the signal.
    pub fn value(&self, t: f64) -> f64 {
        match self {
            Profile::Constant { value } => *value,
            Profile::Step { t_s, before, after } => {
                if t < *t_s {
                    *before
                } else {
                    *after
                }
            }
            Profile::Ramp {
                t0_s,
                t1_s,
                from,
                to,
            } => {
                if t <= *t0_s {
                    *from
                } else if t >= *t1_s {
                    *to
                } else {
                    from + (to - from) * ((t - t0_s) / (t1_s - t0_s))
                }
            }
            Profile::Pulse {
                t0_s,
                width_s,
                amplitude,
                base,
            } => {
                if t >= *t0_s && t < t0_s + width_s {
                    base + amplitude
                } else {
                    *base
                }
            }
            Profile::Sine {
                amplitude,
                frequency_hz,
                phase_rad,
                offset,
                t0_s,
                t1_s,
            } => {
                let ended = t1_s.is_some_and(|end| t >= end);
                if t < *t0_s || ended {
                    *offset
                } else {
                    offset + amplitude * (TAU * frequency_hz * (t - t0_s) + phase_rad).sin()
                }
            }
            Profile::Table { t_s, value } => interpolate(t_s, value, t),
            Profile::Sum { terms } => terms.iter().map(|p| p.value(t)).sum(),
        }
    }

    /// Check the profile found at field path `at`, its values in `values`
    /// (the range of the signal it drives; step sizes such as amplitudes in
    /// ± the width of that range), its times in [`ranges::PROFILE_TIME_S`];
    /// the first violation is returned, naming the field below `at`.
    pub(crate) fn check(
        &self,
        at: &str,
        k: &Checker,
        values: &Range,
    ) -> Result<(), ManoeuvreError> {
        let f = |name: &str| format!("{at}.{name}");
        let width = values.max - values.min;
        let steps = Range::new(
            -width,
            width,
            values.unit,
            "a change within the signal's range",
        );
        let time = &ranges::PROFILE_TIME_S;
        match self {
            Profile::Constant { value } => k.within(&f("value"), *value, values),
            Profile::Step { t_s, before, after } => {
                k.within(&f("t_s"), *t_s, time)?;
                k.within(&f("before"), *before, values)?;
                k.within(&f("after"), *after, values)
            }
            Profile::Ramp {
                t0_s,
                t1_s,
                from,
                to,
            } => {
                k.within(&f("t0_s"), *t0_s, time)?;
                k.within(&f("t1_s"), *t1_s, time)?;
                if t1_s <= t0_s {
                    return Err(k.fail(
                        &f("t1_s"),
                        *t1_s,
                        format!("must be after t0_s = {}", fmt_value(*t0_s)),
                    ));
                }
                k.within(&f("from"), *from, values)?;
                k.within(&f("to"), *to, values)
            }
            Profile::Pulse {
                t0_s,
                width_s,
                amplitude,
                base,
            } => {
                k.within(&f("t0_s"), *t0_s, time)?;
                k.positive(&f("width_s"), *width_s)?;
                k.within(&f("width_s"), *width_s, time)?;
                k.within(&f("amplitude"), *amplitude, &steps)?;
                k.within(&f("base"), *base, values)
            }
            Profile::Sine {
                amplitude,
                frequency_hz,
                phase_rad,
                offset,
                t0_s,
                t1_s,
            } => {
                k.within(&f("amplitude"), *amplitude, &steps)?;
                k.within(&f("frequency_hz"), *frequency_hz, &ranges::FREQUENCY_HZ)?;
                k.within(&f("phase_rad"), *phase_rad, &ranges::PHASE_RAD)?;
                k.within(&f("offset"), *offset, values)?;
                k.within(&f("t0_s"), *t0_s, time)?;
                if let Some(end) = t1_s {
                    k.within(&f("t1_s"), *end, time)?;
                    if end <= t0_s {
                        return Err(k.fail(
                            &f("t1_s"),
                            *end,
                            format!("must be after t0_s = {}", fmt_value(*t0_s)),
                        ));
                    }
                }
                Ok(())
            }
            Profile::Table { t_s, value } => {
                if t_s.is_empty() {
                    return Err(k.fail_text(&f("t_s"), "[]", "must hold at least one point"));
                }
                if value.len() != t_s.len() {
                    return Err(k.fail_text(
                        &f("value"),
                        format!("{} entries", value.len()),
                        format!("must have as many entries as t_s ({})", t_s.len()),
                    ));
                }
                for (i, t) in t_s.iter().enumerate() {
                    k.within(&format!("{at}.t_s[{i}]"), *t, time)?;
                    if i > 0 && *t <= t_s[i - 1] {
                        return Err(k.fail_text(
                            &format!("{at}.t_s[{i}]"),
                            fmt_value(*t),
                            format!(
                                "must be after t_s[{}] = {} (times strictly increasing)",
                                i - 1,
                                fmt_value(t_s[i - 1])
                            ),
                        ));
                    }
                }
                for (i, v) in value.iter().enumerate() {
                    k.within(&format!("{at}.value[{i}]"), *v, values)?;
                }
                Ok(())
            }
            Profile::Sum { terms } => {
                if terms.is_empty() {
                    return Err(k.fail_text(&f("terms"), "[]", "must hold at least one profile"));
                }
                // Each term may step anywhere within the signal's range.
                for (i, p) in terms.iter().enumerate() {
                    p.check(&format!("{at}.terms[{i}]"), k, &steps)?;
                }
                Ok(())
            }
        }
    }
}

/// Linear interpolation in a table with strictly increasing `ts`, held
/// constant outside; 0 for an empty table (refused by validation).
fn interpolate(ts: &[f64], vs: &[f64], t: f64) -> f64 {
    let n = ts.len().min(vs.len());
    if n == 0 {
        return 0.0;
    }
    let i = ts[..n].partition_point(|&x| x <= t);
    if i == 0 {
        vs[0]
    } else if i == n {
        vs[n - 1]
    } else {
        let (t0, t1, v0, v1) = (ts[i - 1], ts[i], vs[i - 1], vs[i]);
        v0 + (v1 - v0) * ((t - t0) / (t1 - t0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_step_ramp_pulse() {
        assert_eq!(Profile::Constant { value: 2.5 }.value(-7.0), 2.5);
        let step = Profile::Step {
            t_s: 1.0,
            before: -1.0,
            after: 3.0,
        };
        assert_eq!(step.value(0.999), -1.0);
        assert_eq!(step.value(1.0), 3.0);
        let ramp = Profile::Ramp {
            t0_s: 1.0,
            t1_s: 5.0,
            from: 0.0,
            to: 0.075,
        };
        assert_eq!(ramp.value(0.0), 0.0);
        assert_eq!(ramp.value(1.0), 0.0);
        assert_eq!(ramp.value(3.0), 0.0375);
        assert_eq!(ramp.value(5.0), 0.075);
        assert_eq!(ramp.value(30.0), 0.075);
        let pulse = Profile::Pulse {
            t0_s: 2.0,
            width_s: 0.5,
            amplitude: 4.0,
            base: 1.0,
        };
        assert_eq!(pulse.value(1.999), 1.0);
        assert_eq!(pulse.value(2.0), 5.0);
        assert_eq!(pulse.value(2.25), 5.0);
        assert_eq!(pulse.value(2.5), 1.0);
    }

    #[test]
    fn sine_window_and_phase() {
        let s = Profile::Sine {
            amplitude: 2.0,
            frequency_hz: 0.25,
            phase_rad: 0.0,
            offset: 1.0,
            t0_s: 1.0,
            t1_s: Some(9.0),
        };
        assert_eq!(s.value(0.5), 1.0);
        assert_eq!(s.value(1.0), 1.0);
        // A quarter period after the start: sin(π/2) = 1 exactly.
        assert_eq!(s.value(2.0), 3.0);
        assert_eq!(s.value(9.0), 1.0);
        let c = Profile::Sine {
            amplitude: 2.0,
            frequency_hz: 1.0,
            phase_rad: std::f64::consts::FRAC_PI_2,
            offset: 0.0,
            t0_s: 0.0,
            t1_s: None,
        };
        assert_eq!(c.value(0.0), 2.0);
        assert!((c.value(0.5) + 2.0).abs() < 1e-12);
    }

    #[test]
    fn table_interpolates_and_holds() {
        let t = Profile::Table {
            t_s: vec![0.0, 1.0, 3.0],
            value: vec![0.0, 2.0, -2.0],
        };
        assert_eq!(t.value(-1.0), 0.0);
        assert_eq!(t.value(0.5), 1.0);
        assert_eq!(t.value(1.0), 2.0);
        assert_eq!(t.value(2.0), 0.0);
        assert_eq!(t.value(3.0), -2.0);
        assert_eq!(t.value(100.0), -2.0);
        let one = Profile::Table {
            t_s: vec![4.0],
            value: vec![7.0],
        };
        assert_eq!(one.value(0.0), 7.0);
        assert_eq!(one.value(9.0), 7.0);
    }

    #[test]
    fn sum_adds_terms() {
        let s = Profile::Sum {
            terms: vec![
                Profile::Constant { value: 1.5 },
                Profile::Pulse {
                    t0_s: 1.0,
                    width_s: 1.0,
                    amplitude: 2.0,
                    base: 0.0,
                },
            ],
        };
        assert_eq!(s.value(0.0), 1.5);
        assert_eq!(s.value(1.5), 3.5);
    }

    /// Reference: each kind's definition (the value is constant after the
    /// ramp's t1, the pulse's t0 + width, the step, the table's last time;
    /// a sum after its latest term). Bug caught: a ramp's start taken for
    /// its end, a sum's earliest term, an endless sine given an end.
    #[test]
    fn last_change_of_each_kind() {
        let ramp = Profile::Ramp {
            t0_s: 1.0,
            t1_s: 5.0,
            from: 0.0,
            to: 1.0,
        };
        assert_eq!(ramp.last_change_s(), Some(5.0));
        assert_eq!(Profile::Constant { value: 2.0 }.last_change_s(), Some(0.0));
        let pulse = Profile::Pulse {
            t0_s: 2.0,
            width_s: 0.5,
            amplitude: 1.0,
            base: 0.0,
        };
        assert_eq!(pulse.last_change_s(), Some(2.5));
        let sum = Profile::Sum {
            terms: vec![ramp.clone(), pulse],
        };
        assert_eq!(sum.last_change_s(), Some(5.0));
        let sine = Profile::Sine {
            amplitude: 1.0,
            frequency_hz: 1.0,
            phase_rad: 0.0,
            offset: 0.0,
            t0_s: 0.0,
            t1_s: None,
        };
        let endless = Profile::Sum {
            terms: vec![ramp, sine],
        };
        assert_eq!(endless.last_change_s(), None);
    }
}
