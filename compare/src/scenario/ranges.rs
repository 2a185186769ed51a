//! The documented physical range of every manoeuvre-file field (the vehicle
//! file's are in [`vehicle::ranges`]); checked with the same
//! [`vehicle::Range::check`] helper. Wide enough for a bicycle at walking
//! pace to a motorcycle at top speed, and for an hour's run at the fastest
//! useful control rate; narrow enough that a typo (`duration_s = 1e7`,
//! `control_rate_hz = 1e6`) is refused before it grows memory or runs for
//! hours. `docs/input-ranges.md` lists them; a test keeps it equal to
//! [`manoeuvre_ranges`].

use vehicle::Range;

/// Length of a run: one control tick to an hour.
pub const DURATION_S: Range = Range::new(1e-3, 3600.0, "s", "a tick to an hour of riding");
/// Rate of the recorded samples.
pub const OUTPUT_RATE_HZ: Range = Range::new(
    0.1,
    10_000.0,
    "Hz",
    "a slow log to the fastest control rate",
);
/// Rate at which inputs and the rider are updated: a rider acts below 10 Hz,
/// a controller at up to 10 kHz (the multibody steps at 1 kHz).
pub const CONTROL_RATE_HZ: Range = Range::new(
    1.0,
    10_000.0,
    "Hz",
    "a rider (< 10 Hz) to a fast controller",
);
/// Initial forward speed.
pub const INITIAL_SPEED: Range = Range::new(
    0.1,
    100.0,
    "m/s",
    "walking pace to a motorcycle's top speed",
);
/// Yaw rates (initial and targets, either sign).
pub const YAW_RATE: Range = Range::new(-10.0, 10.0, "rad/s", "a tight turn at walking pace");
/// Speed targets of the rider's speed loop.
pub const SPEED_TARGET: Range = Range::new(0.0, 100.0, "m/s", "standstill to top speed");
/// Roll targets of the rider's roll loop (either sign).
pub const ROLL_TARGET: Range = Range::new(
    -std::f64::consts::FRAC_PI_2,
    std::f64::consts::FRAC_PI_2,
    "rad",
    "the machine lies on the ground beyond ±90°",
);
/// Torques of the open-loop inputs (either sign).
pub const TORQUE_NM: Range = Range::new(
    -20_000.0,
    20_000.0,
    "N m",
    "a rider's steering torque (≈ 10) to a wheel's braking torque (≈ 5000)",
);
/// Times of the profiles (either sign: a profile may start before the run).
pub const PROFILE_TIME_S: Range = Range::new(-3600.0, 7200.0, "s", "within the run's hour");
/// Sine frequencies: a slow weave to far beyond any chassis mode.
pub const FREQUENCY_HZ: Range =
    Range::new(0.0, 1000.0, "Hz", "steady to beyond every chassis mode");
/// Sine phases (either sign).
pub const PHASE_RAD: Range = Range::new(
    -std::f64::consts::TAU,
    std::f64::consts::TAU,
    "rad",
    "one turn either way",
);
/// Gains of the rider's loops (either sign: counter-steering gains are
/// negative), in the loop's own unit.
pub const GAIN: Range = Range::new(
    -1e5,
    1e5,
    "N m per error unit",
    "typo guard, far beyond any rider",
);
/// Gains of the cascaded rider's outer loop, yaw-rate error to roll-target
/// trim (either sign, as the loop's sign is its own).
pub const ROLL_TRIM_GAIN: Range = Range::new(
    -100.0,
    100.0,
    "rad per rad/s (kp), rad per rad (ki)",
    "typo guard: 0.01 rad/s of error moves the target by a radian",
);

/// Slip targets of traction control and lock prevention (magnitudes):
/// beyond 1 a driven wheel spins at twice the road speed, a braked one
/// turns backwards.
pub const SLIP_TARGET: Range = Range::new(
    0.001,
    1.0,
    "-",
    "a stiff tire's linear range to a spinning wheel",
);
/// Gains per unit speed of the slip limiters (not negative: a negative
/// gain would add torque to a spinning wheel).
pub const SLIP_GAIN: Range = Range::new(
    0.0,
    1e6,
    "N m s/m (kp), N (ki)",
    "off to far beyond any wheel's bandwidth",
);
/// Speed floor of the slip estimate.
pub const MIN_SLIP_SPEED: Range = Range::new(0.01, 10.0, "m/s", "a crawl to a jogging pace");
/// Declared least peak |λ| of a run (`expected.rear_peak_slip_min`): up to
/// the vehicle's largest `slip_limit` (a locked or spinning wheel).
pub const EXPECTED_PEAK_SLIP: Range =
    Range::new(0.0, 1e4, "-", "rolling to a wheel spinning far past lock");
/// Time constants of the controller's filters.
pub const FILTER_TIME_S: Range = Range::new(0.0, 10.0, "s", "none to far slower than a rider");

/// Every field of the manoeuvre file with its range; `…` is any profile's
/// field of that kind.
pub fn manoeuvre_ranges() -> Vec<(&'static str, Range)> {
    vec![
        ("duration_s", DURATION_S),
        ("output_rate_hz", OUTPUT_RATE_HZ),
        ("control_rate_hz", CONTROL_RATE_HZ),
        ("initial.speed_mps", INITIAL_SPEED),
        ("initial.{roll,steer}_rad", ROLL_TARGET),
        ("initial.yaw_rate_radps", YAW_RATE),
        ("front_split", vehicle::ranges::FRONT_SPLIT),
        (
            "road.friction[i].scale, road.mu_split.{left,right}",
            vehicle::ranges::FRICTION_SCALE,
        ),
        ("inputs.* values", TORQUE_NM),
        ("rider.speed.target values", SPEED_TARGET),
        ("rider.yaw_rate.target values", YAW_RATE),
        ("rider.roll.target values", ROLL_TARGET),
        ("… times (t_s, t0_s, t1_s, width_s)", PROFILE_TIME_S),
        ("… frequency_hz", FREQUENCY_HZ),
        ("… phase_rad", PHASE_RAD),
        ("rider.cascade.target values", YAW_RATE),
        ("rider.*.{kp,ki,kd}", GAIN),
        ("rider.cascade.yaw_rate.{kp,ki}", ROLL_TRIM_GAIN),
        ("rider.traction.*slip_target", SLIP_TARGET),
        ("rider.traction.{kp,ki}", SLIP_GAIN),
        ("rider.traction.min_speed_mps", MIN_SLIP_SPEED),
        ("rider.distribution.acceleration_filter_s", FILTER_TIME_S),
        ("expected.rear_peak_slip_min", EXPECTED_PEAK_SLIP),
        ("expected.target_speed_mps", SPEED_TARGET),
    ]
}
