//! Strategies for sharing the total drive torque between the wheels
//! (`[rider.distribution]` of a manoeuvre file): the fixed split ξ (the
//! default), the split proportional to the controller's estimate of the
//! vertical loads, and the split that drives the two wheels' slips equal.
//!
//! Load estimate (the rigid-body balance of docs/traction-control.md):
//! F̂zf = m g l_r / w − m â h / w, F̂zr = m g l_f / w + m â h / w, so
//! ξ = F̂zf / (F̂zf + F̂zr) = l_r / w − (h / w) â / g, with â the
//! controller's acceleration estimate (the filtered rate of the measured speed).

use serde::{Deserialize, Serialize};

use crate::observation::Observation;
use crate::scenario::check::{Checker, ManoeuvreError};
use crate::scenario::ranges;
use crate::scenario::traction::{DEFAULT_MIN_SPEED_MPS, SlipEstimator, SlipSignal};

/// Default time constant of the acceleration estimate's first-order
/// filter [s]: passes the longitudinal dynamics (a rider's speed loop,
/// ≈ 1 s) and smooths the wheel-hop and pitch ringing (≈ 10 Hz).
pub const DEFAULT_ACCELERATION_FILTER_S: f64 = 0.05;
/// Default proportional gain of the slip-equalising split: ξ moves by
/// kp per unit of slip difference λ̂r − λ̂f [-]; 0.01 of slip difference
/// moves 5 % of the torque.
pub const DEFAULT_EQUALISING_KP: f64 = 5.0;
/// Default integral gain of the slip-equalising split [1/s per unit slip]:
/// a 0.01 slip difference moves ξ by 0.5 per second.
pub const DEFAULT_EQUALISING_KI: f64 = 50.0;

/// Where the load-proportional split takes the loads from.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LoadSignal {
    /// The controller's own estimate from the static loads and the
    /// measured acceleration (default).
    #[default]
    Estimated,
    /// The plant's true vertical loads (only when the file asks).
    Plant,
}

/// `[rider.distribution]`: how the total drive torque is split.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum DistributionSpec {
    /// The constant ξ of the manoeuvre or the vehicle (the default).
    #[default]
    Fixed,
    /// ξ = F̂zf / (F̂zf + F̂zr).
    LoadProportional {
        /// Load source: `"estimated"` (default) or `"plant"`.
        #[serde(default)]
        loads: LoadSignal,
        /// Time constant of the acceleration estimate [s]; default
        /// [`DEFAULT_ACCELERATION_FILTER_S`].
        #[serde(default = "default_filter")]
        acceleration_filter_s: f64,
    },
    /// ξ = ξ₀ + kp e + ki ∫e, e = s (λ̂r − λ̂f), s the sign of the total
    /// torque, ξ held in [0, 1]; ξ₀ the fixed split.
    SlipEqualising {
        /// Proportional gain [per unit slip]; default [`DEFAULT_EQUALISING_KP`].
        #[serde(default = "default_eq_kp")]
        kp: f64,
        /// Integral gain [1/s per unit slip]; default [`DEFAULT_EQUALISING_KI`].
        #[serde(default = "default_eq_ki")]
        ki: f64,
        /// Slip source: `"estimated"` (default) or `"plant"`.
        #[serde(default)]
        slip: SlipSignal,
    },
}

fn default_filter() -> f64 {
    DEFAULT_ACCELERATION_FILTER_S
}
fn default_eq_kp() -> f64 {
    DEFAULT_EQUALISING_KP
}
fn default_eq_ki() -> f64 {
    DEFAULT_EQUALISING_KI
}

impl DistributionSpec {
    /// Check every field against its documented range; `at` is the
    /// table's path (`rider.distribution`).
    pub(crate) fn check(&self, at: &str, k: &Checker<'_>) -> Result<(), ManoeuvreError> {
        match self {
            Self::Fixed => Ok(()),
            Self::LoadProportional {
                acceleration_filter_s,
                ..
            } => k.within(
                &format!("{at}.acceleration_filter_s"),
                *acceleration_filter_s,
                &ranges::FILTER_TIME_S,
            ),
            Self::SlipEqualising { kp, ki, .. } => {
                k.within(&format!("{at}.kp"), *kp, &ranges::GAIN)?;
                k.within(&format!("{at}.ki"), *ki, &ranges::GAIN)
            }
        }
    }
}

/// The vehicle data a controller is calibrated with: the nominal geometry
/// and mass distribution, not measured signals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Calibration {
    /// Static front share of the weight l_r / w [-].
    pub static_front_share: f64,
    /// Mass-centre height over wheelbase h / w [-].
    pub height_over_wheelbase: f64,
    /// Gravity g [m/s²].
    pub gravity: f64,
}

impl Calibration {
    /// From the vehicle file: l_r / w from the static loads, h of the whole
    /// machine upright.
    pub fn of_vehicle(v: &vehicle::Vehicle) -> Self {
        let loads = v.static_loads();
        Self {
            static_front_share: loads.front / (loads.front + loads.rear),
            height_over_wheelbase: v.mass_centre_height() / v.wheelbase(),
            gravity: v.gravity,
        }
    }

    /// The estimated front share of the loads at forward acceleration `a`
    /// [m/s²]: l_r / w − (h / w) a / g [-] (may leave [0, 1]).
    pub fn front_load_share(&self, a: f64) -> f64 {
        self.static_front_share - self.height_over_wheelbase * a / self.gravity
    }
}

/// A first-order filtered rate of the measured speed: the controller's
/// estimate of the forward acceleration [m/s²].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AccelerationEstimator {
    time_constant: f64,
    last_speed: Option<f64>,
    estimate: f64,
}

impl AccelerationEstimator {
    /// An estimator with filter time constant `time_constant` [s], at zero.
    pub fn new(time_constant: f64) -> Self {
        Self {
            time_constant,
            last_speed: None,
            estimate: 0.0,
        }
    }

    /// Update with the speed `speed` [m/s] measured `dt` [s] after the
    /// last; returns the estimate [m/s²] (zero at the first call).
    pub fn update(&mut self, speed: f64, dt: f64) -> f64 {
        if let Some(last) = self.last_speed {
            let rate = (speed - last) / dt;
            self.estimate += dt / (self.time_constant + dt) * (rate - self.estimate);
        }
        self.last_speed = Some(speed);
        self.estimate
    }
}

/// Where a load-proportional split reads the loads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LoadSource {
    /// The estimate from the calibration and the measured acceleration.
    Estimated(Calibration),
    /// The plant's true loads.
    Plant,
}

/// The state of a distribution strategy.
#[derive(Debug, Clone, PartialEq)]
pub enum Distributor {
    /// Constant ξ [-].
    Fixed(f64),
    /// Load-proportional, with its acceleration estimate and load source.
    LoadProportional {
        /// Acceleration estimate.
        acceleration: AccelerationEstimator,
        /// Where the loads come from.
        source: LoadSource,
    },
    /// Slip equalising around ξ₀ with its integral.
    SlipEqualising {
        /// ξ₀ [-].
        base: f64,
        /// Proportional gain [per unit slip].
        kp: f64,
        /// Integral gain [1/s per unit slip].
        ki: f64,
        /// Integral of the slip difference [s].
        integral: f64,
        /// The slips the split reads.
        slips: SlipEstimator,
    },
}

impl Distributor {
    /// The state of `spec` around the fixed split `xi` [-], with the
    /// vehicle's `calibration`; an estimated load split without one is
    /// refused with the reason.
    pub fn new(
        spec: &DistributionSpec,
        xi: f64,
        calibration: Option<Calibration>,
    ) -> Result<Self, String> {
        Ok(match spec {
            DistributionSpec::Fixed => Self::Fixed(xi),
            DistributionSpec::LoadProportional {
                loads,
                acceleration_filter_s,
            } => Self::LoadProportional {
                acceleration: AccelerationEstimator::new(*acceleration_filter_s),
                source: match (loads, calibration) {
                    (LoadSignal::Plant, _) => LoadSource::Plant,
                    (LoadSignal::Estimated, Some(c)) => LoadSource::Estimated(c),
                    (LoadSignal::Estimated, None) => {
                        return Err("the load-proportional split estimates the loads from the \
                                    vehicle's static loads and mass-centre height, and this \
                                    plant has no vehicle data"
                            .to_string());
                    }
                },
            },
            DistributionSpec::SlipEqualising { kp, ki, slip } => Self::SlipEqualising {
                base: xi,
                kp: *kp,
                ki: *ki,
                integral: 0.0,
                slips: SlipEstimator::new(*slip, DEFAULT_MIN_SPEED_MPS),
            },
        })
    }

    /// The front split ξ ∈ [0, 1] for total torque `total` [N m] at this
    /// observation, advancing the state over `dt` [s].
    pub fn split(&mut self, total: f64, obs: &Observation, dt: f64) -> f64 {
        match self {
            Self::Fixed(xi) => *xi,
            Self::LoadProportional {
                acceleration,
                source,
            } => {
                let a = acceleration.update(obs.speed, dt);
                let share = match source {
                    LoadSource::Estimated(c) => c.front_load_share(a),
                    LoadSource::Plant => {
                        let sum = obs.front.fz + obs.rear.fz;
                        if sum > 0.0 { obs.front.fz / sum } else { 0.0 }
                    }
                };
                share.clamp(0.0, 1.0)
            }
            Self::SlipEqualising {
                base,
                kp,
                ki,
                integral,
                slips,
            } => {
                let (rear, front) = slips.slips(obs);
                let e = total.signum() * (rear - front);
                let xi = *base + *kp * e + *ki * *integral;
                // Integrate only while ξ is inside [0, 1] or the error
                // brings it back (anti-windup).
                if (xi < 1.0 || e < 0.0) && (xi > 0.0 || e > 0.0) && total != 0.0 {
                    *integral += e * dt;
                }
                xi.clamp(0.0, 1.0)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: a first-order filter of a constant rate converges to it
    /// geometrically, with factor τ / (τ + dt) per tick. Bug caught: a
    /// difference quotient with the sign or the period wrong, a filter
    /// that never settles.
    #[test]
    fn acceleration_estimate_settles_on_a_constant_rate() {
        let (a, dt, tau) = (2.5, 1e-3, DEFAULT_ACCELERATION_FILTER_S);
        let mut e = AccelerationEstimator::new(tau);
        assert_eq!(e.update(10.0, dt), 0.0);
        let mut last = 0.0;
        for k in 1..=1000 {
            last = e.update(10.0 + a * dt * k as f64, dt);
        }
        let left = (tau / (tau + dt)).powi(1000);
        assert!((last - a).abs() <= a * left + 1e-9, "{last}");
    }

    /// Reference: the default machine of docs/sources.md, slip-regime notes
    /// (static loads 1434.9 / 999.0 N, h ≈ 0.612 m, w = 1.414 m:
    /// ξ* ≈ (l_r − μ h) / w ≈ 0.28 on μ = 0.3 at a = μ g). Bug caught: the rear share used for the front, h / w
    /// inverted, the transfer's sign wrong.
    #[test]
    fn calibration_of_the_default_machine() {
        let v = vehicle::Vehicle::from_file(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../fixtures/vehicles/paper_awd.toml"
        ))
        .unwrap();
        let c = Calibration::of_vehicle(&v);
        assert!((c.static_front_share - 999.0 / (999.0 + 1434.9)).abs() < 1e-4);
        assert!((c.height_over_wheelbase - 0.612 / 1.414).abs() < 1e-3);
        let xi = c.front_load_share(0.3 * c.gravity);
        assert!((xi - 0.28).abs() < 0.005, "{xi}");
    }
}
