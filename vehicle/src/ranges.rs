//! The documented physical range of every vehicle-file field, and the one
//! helper that checks a value against a range and formats numbers for users.
//!
//! The ranges are plausibility bounds, not tuning: wide enough for a bicycle
//! (benchmark of Meijaard et al. 2007: 2–3 kg wheels, a 4 kg fork, an 85 kg
//! rear frame with the rider) up to a heavy touring machine with two riders
//! (≈ 600 kg), and for the stiff-tire limit (slip stiffness B·C·D up to
//! [`MAX_SLIP_STIFFNESS_N`], radial and suspension stiffnesses up to 1e8 N/m),
//! yet narrow enough that a typo of several orders of magnitude (1e30, 1e-30)
//! is refused before a model turns it into a hang or a silent nonsense
//! result. `docs/input-ranges.md` lists them all; a test keeps that table
//! equal to [`vehicle_ranges`].

/// A closed physical range [min, max] of one field, its unit and why.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Smallest accepted value [unit].
    pub min: f64,
    /// Largest accepted value [unit].
    pub max: f64,
    /// SI unit of the field ("-" when dimensionless).
    pub unit: &'static str,
    /// Why the bounds are where they are, in a few words.
    pub why: &'static str,
}

impl Range {
    /// A range [min, max] in `unit`, with its reason.
    pub const fn new(min: f64, max: f64, unit: &'static str, why: &'static str) -> Self {
        Self {
            min,
            max,
            unit,
            why,
        }
    }

    /// "[min, max] unit", numbers as [`fmt_value`] writes them.
    pub fn describe(&self) -> String {
        let unit = if self.unit == "-" {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        format!("[{}, {}]{unit}", fmt_value(self.min), fmt_value(self.max))
    }

    /// `Ok` when `v` is finite and inside the range; else the rule it breaks,
    /// naming the range and the reason (the caller adds file, field, value).
    pub fn check(&self, v: f64) -> Result<(), String> {
        if !v.is_finite() {
            return Err(format!(
                "must be a finite number in {} ({})",
                self.describe(),
                self.why
            ));
        }
        if v < self.min || v > self.max {
            return Err(format!("must lie in {} ({})", self.describe(), self.why));
        }
        Ok(())
    }
}

/// Significant digits of numbers shown to users [-].
pub const SIGNIFICANT_DIGITS: usize = 6;
/// Below this magnitude a number is written in scientific notation [-].
const SCIENTIFIC_BELOW: f64 = 1e-4;
/// From this magnitude on a number is written in scientific notation [-].
const SCIENTIFIC_FROM: f64 = 1e6;

/// A number as users read it: at most [`SIGNIFICANT_DIGITS`] significant
/// digits, trailing zeros dropped, scientific notation for very large or
/// small magnitudes (`0.116`, `217.45`, `1e30`, `-1.23457e-30`, `NaN`, `inf`).
pub fn fmt_value(x: f64) -> String {
    if x.is_nan() {
        return "NaN".to_string();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf" } else { "-inf" }.to_string();
    }
    if x == 0.0 {
        return "0".to_string();
    }
    let mag = x.abs();
    if !(SCIENTIFIC_BELOW..SCIENTIFIC_FROM).contains(&mag) {
        let s = format!("{:.*e}", SIGNIFICANT_DIGITS - 1, x);
        let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
        return format!("{}e{exp}", trim_zeros(mantissa));
    }
    let exponent = mag.log10().floor() as i64;
    let decimals = (SIGNIFICANT_DIGITS as i64 - 1 - exponent).max(0) as usize;
    trim_zeros(&format!("{x:.decimals$}")).to_string()
}

/// A number exactly as parsed: the shortest text that reads back to the
/// same `f64` (`1.5708`, `1.5707963267948966`, `15`, `1e-7`, `1e12`, `NaN`),
/// scientific where [`fmt_value`] is. For
/// a user's value in a refusal, where six digits could make a value just
/// past a bound print as the bound itself.
pub fn fmt_exact(x: f64) -> String {
    let mag = x.abs();
    if x.is_finite() && x != 0.0 && !(SCIENTIFIC_BELOW..SCIENTIFIC_FROM).contains(&mag) {
        // Scientific as `fmt_value` writes it (`1e12`), every digit kept.
        return format!("{x:e}");
    }
    let s = format!("{x:?}");
    match s.strip_suffix(".0") {
        Some(whole) => whole.to_string(),
        None => s,
    }
}

/// "1.500" → "1.5", "2.000" → "2"; text without a point is left as is.
fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// Largest slip stiffness B·C·D of a Magic Formula curve [N]: the stiff-tire
/// (rolling without slip) limit a user reaches for against a benchmark;
/// the default tires have ≈ 2e4 N.
pub const MAX_SLIP_STIFFNESS_N: f64 = 1e8;

/// Gravitational acceleration: the Moon (1.6) to beyond Jupiter (24.8).
pub const GRAVITY: Range = Range::new(1.0, 30.0, "m/s²", "Moon to beyond Jupiter");
/// Caster angle ε: vertical steering axis to a chopper's rake.
pub const CASTER: Range = Range::new(
    0.0,
    std::f64::consts::FRAC_PI_4,
    "rad",
    "0° (vertical axis) to 45°",
);
/// Mechanical trail t.
pub const TRAIL: Range = Range::new(1e-3, 0.4, "m", "1 mm to a long chopper trail");
/// Longitudinal positions b, l and a.
pub const LONGITUDINAL: Range = Range::new(0.02, 2.5, "m", "a child's bicycle to a long tourer");
/// Height h of the rear-frame mass centre.
pub const MASS_CENTRE_HEIGHT: Range = Range::new(
    0.05,
    2.5,
    "m",
    "a recumbent to a tall rider on a tall machine",
);
/// Front-frame mass-centre offsets e and f (either sign).
pub const FRONT_OFFSET: Range = Range::new(-1.5, 1.5, "m", "within the front frame's size");
/// Wheel radii Rr, Rf.
pub const WHEEL_RADIUS: Range = Range::new(0.05, 1.0, "m", "a scooter wheel to a penny-farthing");
/// Tire crown radii ρr, ρf (also below the wheel radius).
pub const CROWN_RADIUS: Range = Range::new(
    1e-3,
    0.3,
    "m",
    "a knife-edge bicycle tire (≥ 1 mm) to a wide car-like tire",
);
/// Rear frame mass Mr (main frame, rider and rear wheel).
pub const REAR_FRAME_MASS: Range = Range::new(
    2.0,
    1500.0,
    "kg",
    "a riderless bicycle to a tourer with two riders",
);
/// Front frame mass Mf (fork, handlebar and front wheel).
pub const FRONT_FRAME_MASS: Range = Range::new(
    0.5,
    300.0,
    "kg",
    "a bicycle fork and wheel to a heavy front end",
);
/// Diagonal entries of a frame inertia tensor.
pub const FRAME_INERTIA: Range = Range::new(
    1e-4,
    2000.0,
    "kg m²",
    "a bicycle fork to a loaded tourer with riders",
);
/// Products of inertia of a frame tensor (either sign).
pub const FRAME_PRODUCT: Range = Range::new(-2000.0, 2000.0, "kg m²", "as the diagonal entries");
/// Wheel mass.
pub const WHEEL_MASS: Range = Range::new(
    0.1,
    100.0,
    "kg",
    "a light bicycle wheel to a car-like wheel",
);
/// Wheel spin and diametral inertias (also bounded by mass × outer radius²).
pub const WHEEL_INERTIA: Range = Range::new(
    1e-4,
    20.0,
    "kg m²",
    "a bicycle wheel (≈ 0.1) to a heavy wheel (≈ 2)",
);
/// Flywheel spin inertia (0: none).
pub const FLYWHEEL_INERTIA: Range = Range::new(0.0, 10.0, "kg m²", "none to a heavy engine rotor");
/// Flywheel gear ratio (either sign).
pub const FLYWHEEL_RATIO: Range = Range::new(-30.0, 30.0, "-", "engine to wheel speed ratios");
/// Steering damper K.
pub const STEERING_DAMPER: Range =
    Range::new(0.0, 500.0, "N m s/rad", "none to a locked-stiff damper");
/// Air density ρ (0: no drag).
pub const AIR_DENSITY: Range = Range::new(0.0, 2.0, "kg/m³", "vacuum to cold sea-level air");
/// Drag area Cd·A.
pub const DRAG_AREA: Range = Range::new(0.0, 5.0, "m²", "none to a tourer with a trailer");
/// Centre-of-pressure position ahead of the rear contact.
pub const CP_AHEAD: Range = Range::new(-2.0, 4.0, "m", "within a few lengths of the machine");
/// Centre-of-pressure height.
pub const CP_HEIGHT: Range = Range::new(0.0, 3.0, "m", "ground to above a standing rider");
/// Front drive share ξ.
pub const FRONT_SPLIT: Range = Range::new(0.0, 1.0, "-", "a share of the total torque");
/// Road friction scale μ over the tire's own (dry) data, Pacejka's λμ
/// (`friction::TireParams::on_friction`): peak road friction runs from
/// ≈ 0.05–0.15 on ice to 0.9–1.2 on dry asphalt (docs/sources.md, slip-regime notes); the
/// bounds leave wet ice below and a race surface above the data's own road.
pub const FRICTION_SCALE: Range = Range::new(
    0.02,
    1.5,
    "-",
    "wet ice (≈ 0.02–0.05) to half again the tire data's own road",
);

/// Tire nominal load Zo.
pub const NOMINAL_LOAD: Range = Range::new(50.0, 50_000.0, "N", "a bicycle wheel to a heavy axle");
/// Magic Formula stiffness factors Bx, By (B·C·D is checked separately):
/// motorcycle tires have 7–16 (SEL 2004, docs/input-ranges.md), the range
/// reaches the stiff-tire limit of the Whipple benchmark.
pub const MF_STIFFNESS_FACTOR: Range = Range::new(
    0.01,
    1e5,
    "-",
    "soft tire to the stiff-tire limit (B·C·D ≤ 1e8 N)",
);
/// Pneumatic-trail stiffness factor Bt (eq. 25): SEL 2004 10.0–10.5, a car
/// tire's 12 (docs/input-ranges.md).
pub const TRAIL_FACTOR: Range = Range::new(
    0.5,
    60.0,
    "-",
    "motorcycle tires 10.0–10.5 (SEL 2004), with a wide margin",
);
/// Magic Formula shape factors Cx, Cy (also < 2): SEL 2004 Cx 1.61,
/// Cy 0.83–0.90; a car tire's 1.34–1.58.
pub const MF_SHAPE: Range = Range::new(
    0.5,
    2.0,
    "-",
    "tires 0.83–1.61 (SEL 2004); C < 2 keeps the force's sign",
);
/// Magic Formula shape factors Cφ, Ct (0: term off).
pub const MF_SHAPE_OPTIONAL: Range = Range::new(0.0, 2.0, "-", "0 (term off) to 2");
/// Magic Formula peaks Dx, Dy at the nominal load.
pub const MF_PEAK: Range = Range::new(1.0, 2e5, "N", "friction up to ≈ 4 times the nominal load");
/// Magic Formula curvatures Ex, Et (also ≤ 1): SEL 2004 Ex ≈ 0, Et −0.92
/// to −0.20; a car tire's 0.11, −1.79.
pub const MF_CURVATURE: Range = Range::new(
    -5.0,
    1.0,
    "-",
    "tires −1.8 to 0.1 (SEL 2004, a car tire); E > 1 folds the curve back",
);
/// Lateral curvature Ey (also ≤ 1): SEL 2004 −1.26 and −2.22 at zero
/// camber (≈ −6.7 at 46° of camber, a term the paper's form has not).
pub const LATERAL_CURVATURE: Range = Range::new(
    -10.0,
    1.0,
    "-",
    "tires −2.2 to −0.8 (SEL 2004, a car tire); E > 1 folds the curve back",
);
/// Camber curvature Eφ (also ≤ 1): SEL 2004 −15.8 (front), −20.0 (rear).
pub const CAMBER_CURVATURE: Range = Range::new(
    -25.0,
    1.0,
    "-",
    "motorcycle tires −15.8 and −20.0 (SEL 2004); E > 1 folds the curve back",
);
/// Camber stiffness factor Bφ: SEL 2004 0.57–0.62 (this fixture's
/// calibrated 0.98).
pub const CAMBER_FACTOR: Range = Range::new(
    0.0,
    5.0,
    "1/rad",
    "motorcycle tires 0.57–0.62 (SEL 2004); none to 8 times that",
);
/// Overturning camber coefficient qsx2 of eq. (22): a round crown gives
/// ρ/R, 0.18–0.32 for motorcycle tires (SEL 2004's and Sharp 1994's
/// geometry); below 0 the moment would push the load out of the turn.
pub const OVERTURNING_CAMBER: Range = Range::new(
    0.0,
    1.0,
    "1/rad",
    "the crown offset ρ/R: 0.18–0.32 for motorcycle tires",
);
/// Aligning camber coupling ssz3 of eq. (23), the Fx arm ρ sin φ over R:
/// |ssz3| ≈ ρ/R < 1.
pub const ALIGNING_CAMBER: Range = Range::new(
    -1.0,
    1.0,
    "1/rad",
    "the crown offset ρ/R (< 1), either sign",
);
/// Camber twisting coefficient qdz8 of the residual torque: SEL 2004 0.08
/// (front), 0.16 (rear) on the paper's Z R scale; a car tire's −0.14.
pub const CAMBER_TWIST: Range = Range::new(
    -1.0,
    1.0,
    "1/rad",
    "tires −0.14 to 0.33 (SEL 2004, a car tire), either sign",
);
/// Lateral-force couplings qsx3, ssz2 (either sign).
pub const FORCE_COUPLING: Range =
    Range::new(-10.0, 10.0, "-", "order-1 coefficients of eqs. 22–23");
/// Pneumatic trail peak Dt: SEL 2004 0.012–0.025 m (crown-scaled), 0.03 m
/// in Pacejka-derived sets.
pub const PNEUMATIC_TRAIL: Range = Range::new(
    0.0,
    0.1,
    "m",
    "none to 3 times the tires' 0.012–0.03 m (SEL 2004)",
);
/// Slip beyond which the tire is lost: up to above a locked wheel's
/// σ ≥ 1/`slip::LOCK_ROLLING_SHARE` (docs/slip-regime.md).
pub const SLIP_LIMIT: Range = Range::new(1e-3, 1e4, "-", "a small slip to a locked wheel");

/// Rider mass.
pub const RIDER_MASS: Range = Range::new(1.0, 400.0, "kg", "a dummy load to two heavy riders");
/// Positions of multibody parts (either sign).
pub const PART_POSITION: Range = Range::new(-3.0, 3.0, "m", "within the machine's size");
/// Heights of multibody parts above the ground.
pub const PART_HEIGHT: Range = Range::new(0.01, 3.0, "m", "above the ground, below 3 m");
/// Rider inertia diagonal entries.
pub const RIDER_INERTIA: Range = Range::new(1e-3, 500.0, "kg m²", "a dummy load to two riders");
/// Products of inertia of the multibody parts (either sign).
pub const PART_PRODUCT: Range = Range::new(-500.0, 500.0, "kg m²", "as the diagonal entries");
/// Masses of the swingarm and the fork sliders.
pub const PART_MASS: Range = Range::new(
    0.01,
    200.0,
    "kg",
    "a bicycle chainstay to a shaft-drive arm",
);
/// Inertia diagonal entries of the swingarm and the sliders.
pub const PART_INERTIA: Range = Range::new(1e-6, 100.0, "kg m²", "a bicycle part to a heavy arm");
/// Swingarm length.
pub const SWINGARM_LENGTH: Range = Range::new(0.05, 2.0, "m", "a bicycle chainstay to a long arm");
/// Fraction of a length (0 to 1).
pub const FRACTION: Range = Range::new(0.0, 1.0, "-", "a share of the length");
/// Suspension and tire radial stiffnesses.
pub const STIFFNESS: Range = Range::new(100.0, 1e8, "N/m", "a very soft spring to the rigid limit");
/// Suspension and tire damping (0: none).
pub const DAMPING: Range = Range::new(0.0, 1e6, "N s/m", "none to the rigid limit");
/// Suspension preloads.
pub const PRELOAD: Range = Range::new(0.0, 1e5, "N", "none to the whole machine's weight");
/// Suspension travels.
pub const TRAVEL: Range = Range::new(1e-3, 1.0, "m", "a rigid fork (1 mm) to a long-travel one");
/// Longitudinal tire relaxation length (no published motorcycle value).
pub const RELAXATION_LENGTH: Range =
    Range::new(1e-3, 5.0, "m", "a very stiff to a very soft carcass");
/// Lateral tire relaxation length: SEL 2004 0.16–0.34 m over 0–60 m/s,
/// Sharp 1994 0.19–0.23 m; a car tire's ≈ 0.56 m.
pub const LATERAL_RELAXATION_LENGTH: Range = Range::new(
    0.01,
    1.0,
    "m",
    "motorcycle tires 0.16–0.34 m (SEL 2004, Sharp 1994)",
);
/// PAC-MC combined-slip weighting stiffnesses rBx1, rBx2, rBy1, rBy2: SEL
/// 2004 7.8–13.5, a car tire's 7.8–13.0.
pub const COMBINED_STIFFNESS: Range = Range::new(
    0.0,
    50.0,
    "-",
    "tires 7.8–13.5 (SEL 2004, a car tire); none to 4 times that",
);
/// PAC-MC weighting shape factors rCx1, rCy1: SEL 2004 1.12 and 1.05, a car
/// tire's 1.00 and 1.06; past 1 the weight is held at 0 beyond its first
/// zero (`pacmc::weight_x`).
pub const COMBINED_SHAPE: Range = Range::new(
    1e-3,
    1.5,
    "-",
    "tires 1.00–1.12 (SEL 2004, a car tire); the weight stays in [0, 1]",
);
/// PAC-MC weighting curvatures rEx1, rEy1: SEL 2004 has none (0), a car
/// tire −0.44 and 0.31.
pub const COMBINED_CURVATURE: Range = Range::new(
    -2.0,
    1.0,
    "-",
    "tires −0.44 to 0.31 (SEL 2004, a car tire); E > 1 folds the curve back",
);

/// Every field of the vehicle file with its range, in file order; `*`
/// stands for `rear` and `front`. `docs/input-ranges.md` lists exactly these.
pub fn vehicle_ranges() -> Vec<(&'static str, Range)> {
    vec![
        ("gravity", GRAVITY),
        ("geometry.caster", CASTER),
        ("geometry.trail", TRAIL),
        ("geometry.b", LONGITUDINAL),
        ("geometry.l", LONGITUDINAL),
        ("geometry.h", MASS_CENTRE_HEIGHT),
        ("geometry.a", LONGITUDINAL),
        ("geometry.e", FRONT_OFFSET),
        ("geometry.f", FRONT_OFFSET),
        ("geometry.*_radius", WHEEL_RADIUS),
        ("geometry.*_crown_radius", CROWN_RADIUS),
        ("rear_frame.mass", REAR_FRAME_MASS),
        ("front_frame.mass", FRONT_FRAME_MASS),
        ("*_frame.inertia.{xx,yy,zz}", FRAME_INERTIA),
        ("*_frame.inertia.{xy,xz,yz}", FRAME_PRODUCT),
        ("wheels.*.mass", WHEEL_MASS),
        ("wheels.*.spin_inertia", WHEEL_INERTIA),
        ("wheels.*.diametral_inertia", WHEEL_INERTIA),
        ("flywheels.*.inertia", FLYWHEEL_INERTIA),
        ("flywheels.*.ratio", FLYWHEEL_RATIO),
        ("steering.damper", STEERING_DAMPER),
        ("aero.air_density", AIR_DENSITY),
        ("aero.drag_area", DRAG_AREA),
        ("aero.cp_ahead_of_rear_contact", CP_AHEAD),
        ("aero.cp_height", CP_HEIGHT),
        ("drive.front_split", FRONT_SPLIT),
        ("tires.*.nominal_load", NOMINAL_LOAD),
        ("tires.*.{bx,by}", MF_STIFFNESS_FACTOR),
        ("tires.*.bt", TRAIL_FACTOR),
        ("tires.*.{cx,cy}", MF_SHAPE),
        ("tires.*.{c_phi,ct}", MF_SHAPE_OPTIONAL),
        ("tires.*.{dx,dy}", MF_PEAK),
        ("tires.*.{ex,et}", MF_CURVATURE),
        ("tires.*.ey", LATERAL_CURVATURE),
        ("tires.*.e_phi", CAMBER_CURVATURE),
        ("tires.*.b_phi", CAMBER_FACTOR),
        ("tires.*.qsx2", OVERTURNING_CAMBER),
        ("tires.*.ssz3", ALIGNING_CAMBER),
        ("tires.*.qdz8", CAMBER_TWIST),
        ("tires.*.{qsx3,ssz2}", FORCE_COUPLING),
        ("tires.*.dt", PNEUMATIC_TRAIL),
        ("tires.*.slip_limit", SLIP_LIMIT),
        ("multibody.rider.mass", RIDER_MASS),
        ("multibody.rider.ahead_of_a", PART_POSITION),
        ("multibody.rider.height", PART_HEIGHT),
        ("multibody.rider.inertia.{xx,yy,zz}", RIDER_INERTIA),
        ("multibody.*.inertia.{xy,xz,yz}", PART_PRODUCT),
        ("multibody.swingarm.mass", PART_MASS),
        ("multibody.swingarm.length", SWINGARM_LENGTH),
        ("multibody.swingarm.pivot_height", PART_HEIGHT),
        ("multibody.swingarm.mass_centre_fraction", FRACTION),
        ("multibody.swingarm.inertia.{xx,yy,zz}", PART_INERTIA),
        ("multibody.{swingarm,fork}.stiffness", STIFFNESS),
        ("multibody.{swingarm,fork}.damping", DAMPING),
        ("multibody.{swingarm,fork}.preload", PRELOAD),
        ("multibody.{swingarm,fork}.travel", TRAVEL),
        ("multibody.fork.slider_mass", PART_MASS),
        (
            "multibody.fork.slider_mass_centre_above_axle",
            PART_POSITION,
        ),
        ("multibody.fork.slider_inertia.{xx,yy,zz}", PART_INERTIA),
        ("multibody.tires.*.radial_stiffness", STIFFNESS),
        ("multibody.tires.*.radial_damping", DAMPING),
        (
            "multibody.tires.*.relaxation_length_longitudinal",
            RELAXATION_LENGTH,
        ),
        (
            "multibody.tires.*.relaxation_length_lateral",
            LATERAL_RELAXATION_LENGTH,
        ),
        (
            "multibody.tires.*.combined.{rbx1,rbx2,rby1,rby2}",
            COMBINED_STIFFNESS,
        ),
        ("multibody.tires.*.combined.{rcx1,rcy1}", COMBINED_SHAPE),
        ("multibody.tires.*.combined.{rex1,rey1}", COMBINED_CURVATURE),
    ]
}

/// The rows of the Markdown table of `ranges`: field, min, max, unit, why.
pub fn markdown_rows(ranges: &[(&str, Range)]) -> Vec<String> {
    ranges
        .iter()
        .map(|(f, r)| {
            format!(
                "| `{f}` | {} | {} | {} | {} |",
                fmt_value(r.min),
                fmt_value(r.max),
                r.unit,
                r.why
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: the 4–6 significant digits rule of issue 9; catches a
    /// raw `{}` print (80 digits, `9.587000000000126`) coming back.
    #[test]
    fn values_have_at_most_six_significant_digits() {
        assert_eq!(fmt_value(9.587000000000126), "9.587");
        assert_eq!(fmt_value(0.116), "0.116");
        assert_eq!(fmt_value(217.45), "217.45");
        assert_eq!(fmt_value(-3.0), "-3");
        assert_eq!(fmt_value(1e30), "1e30");
        assert_eq!(fmt_value(-1e-30), "-1e-30");
        assert_eq!(fmt_value(1402826810222719700000000000.0), "1.40283e27");
        assert_eq!(fmt_value(123456.7), "123457");
        assert_eq!(fmt_value(0.000123456789), "0.000123457");
        assert_eq!(fmt_value(f64::NAN), "NaN");
        assert_eq!(fmt_value(f64::NEG_INFINITY), "-inf");
        assert_eq!(fmt_value(0.0), "0");
    }

    /// Reference: f64's round trip (the text parses back to the same bits).
    /// Bug caught: a refused value printed as the bound it passes
    /// (`1.5708` shown as `±1.5708` when the bound is π/2, issue 24).
    #[test]
    fn exact_values_read_back_to_the_same_number() {
        assert_eq!(fmt_exact(1.25), "1.25");
        assert_eq!(fmt_exact(std::f64::consts::FRAC_PI_2), "1.5707963267948966");
        assert_eq!(fmt_exact(15.0), "15");
        assert_eq!(fmt_exact(-5.0), "-5");
        assert_eq!(fmt_exact(1e12), "1e12");
        assert_eq!(fmt_exact(1e-7), "1e-7");
        assert_eq!(fmt_exact(f64::NAN), "NaN");
        assert_eq!(fmt_exact(0.0), "0");
        for x in [
            9.587000000000126,
            1402826810222719700000000000.0,
            -0.000123456789,
            0.1 + 0.2,
        ] {
            assert_eq!(
                fmt_exact(x).parse::<f64>().unwrap().to_bits(),
                x.to_bits(),
                "{x}"
            );
        }
    }

    /// Reference: the range's own bounds; catches an open/closed bound mix-up
    /// or a NaN slipping through a comparison.
    #[test]
    fn range_check_is_closed_and_refuses_non_finite() {
        let r = Range::new(1.0, 2.0, "m", "why");
        assert!(r.check(1.0).is_ok() && r.check(2.0).is_ok());
        assert!(r.check(0.999).unwrap_err().contains("[1, 2] m (why)"));
        assert!(r.check(f64::NAN).unwrap_err().contains("finite"));
        assert!(r.check(f64::INFINITY).is_err());
    }
}
