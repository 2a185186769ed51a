//! Names of the modes from their eigenvectors: the lateral (mirror-odd)
//! modes as the symbolic model names them (wobble, weave, capsize, tire lag
//! as relaxation), from their angles; the in-plane ones by where their
//! energy sits ([`crate::modes::energy`]): bounce, pitch, wheel hop,
//! suspension, the wheels' spin against their treads (relaxation, wheel
//! spin), longitudinal. Eigenvalues at the step map's Nyquist frequency
//! are window artefacts, never physical modes. The lateral names come from
//! the one rule both models share ([`interface::modes::name_lateral`]).

use rapier3d_f64::na::{Complex, DMatrix, DVector};

use crate::modes::energy::{Group, Shares};
use crate::modes::state::{Component, StateLayout};
use interface::modes::Mode;

pub use interface::modes::{FAST_REAL, REAL_TOLERANCE, WOBBLE_MIN_HZ};
/// Largest |Im λ| T of a physical mode: above it the eigenvalue sits at
/// (or aliases onto) the window's Nyquist frequency π / T and is named
/// [`Mode::WindowArtefact`] [rad].
pub const ALIAS_LIMIT_RAD: f64 = 0.9 * std::f64::consts::PI;
/// A lateral mode is tire lag when its relaxed slips exceed this many times
/// its mechanical motion (the slips a mechanical mode drives are of the
/// order of its angles) [-].
pub const LAG_DOMINANCE: f64 = 3.0;
/// A mode is lateral when the lateral motion holds at least this share of
/// its energy; straight running is mirror-symmetric, so the share is 0 or 1
/// to round-off [-].
pub const LATERAL_SHARE: f64 = 0.5;
/// An oscillation the wheels lead is their spin against the treads
/// (relaxation) when the treads hold at least this share of its energy;
/// without tread energy (no relaxed slips) it is wheel spin; a stiff mode's
/// flip per window (Im λ = π / horizon) is a window artefact, named before
/// this rule [-].
pub const TREAD_LAG_SHARE: f64 = 0.1;

/// Smallest |λ| a mode's rates are divided by to compare them with its
/// angles [1/s]. A rate is λ times its angle, so for λ → 0 (capsize at
/// its critical speed) the rates carry only the step map's difference
/// noise, and over |λ| that noise outweighs the angles: at 2.3e-8 1/s it
/// made the benchmark's capsize steer-dominated, so nameless. Below this
/// the rates count for what they are, a negligible motion.
pub const RATE_FLOOR_PER_S: f64 = 1e-2;

/// What a lateral mode moves, made comparable across units.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Participation {
    /// Roll angle [rad].
    pub roll: f64,
    /// Steer angle [rad].
    pub steer: f64,
    /// Lateral and yaw motion (v / V, yaw angle) [-].
    pub sideslip: f64,
    /// Lateral tire lag (relaxed tan α) [-].
    pub lateral_lag: f64,
}

impl Participation {
    fn mechanical(&self) -> f64 {
        self.roll.max(self.steer).max(self.sideslip)
    }
}

/// Reference speed of the weighting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Weights {
    /// Speed of the operating point [m/s].
    pub speed: f64,
}

/// Eigenvector of the step-map Jacobian `phi` at its eigenvalue `mu`, by
/// inverse iteration from the components `support` (a block-diagonal `phi`
/// keeps it there, exactly).
pub fn eigenvector(
    phi: &DMatrix<f64>,
    mu: Complex<f64>,
    support: &[bool],
) -> DVector<Complex<f64>> {
    let n = phi.nrows();
    let shift = mu + Complex::new(1e-10 * (1.0 + mu.norm()), 0.0);
    let m = phi.map(|x| Complex::new(x, 0.0)) - DMatrix::<Complex<f64>>::identity(n, n) * shift;
    let lu = m.lu();
    let mut x = DVector::from_fn(n, |i, _| {
        Complex::new(if support[i] { 1.0 } else { 0.0 }, 0.0)
    });
    for _ in 0..3 {
        if let Some(y) = lu.solve(&x) {
            let norm = y.norm();
            if norm > 0.0 && norm.is_finite() {
                x = y / Complex::new(norm, 0.0);
            }
        }
    }
    x
}

/// Lateral participation of an eigenvector `x` of continuous eigenvalue
/// `lambda`: angles, and rates over |λ| (at least [`RATE_FLOOR_PER_S`]) as
/// angles.
pub fn participation(
    layout: &StateLayout,
    x: &DVector<Complex<f64>>,
    lambda: Complex<f64>,
    w: &Weights,
) -> Participation {
    use Component::*;
    let ln = lambda.norm().max(RATE_FLOOR_PER_S);
    let v = w.speed.max(1e-9);
    let mut p = Participation::default();
    for (c, xi) in layout.components.iter().zip(x.iter()) {
        let a = xi.norm();
        let (slot, value) = match c {
            Roll => (&mut p.roll, a),
            RollRate => (&mut p.roll, a / ln),
            Steer => (&mut p.steer, a),
            SteerRate => (&mut p.steer, a / ln),
            V => (&mut p.sideslip, a / v),
            YawRate => (&mut p.sideslip, a / ln),
            RearTanAlpha | FrontTanAlpha => (&mut p.lateral_lag, a),
            _ => continue,
        };
        *slot = slot.max(value);
    }
    p
}

/// One eigenvalue to name: λ [1/s], its lateral participation and where
/// its energy sits.
pub type Raw = (Complex<f64>, Participation, Shares);

/// Name every eigenvalue (one per conjugate pair, im ≥ 0) of the step map
/// over `horizon_s` [s]: window artefacts first (|Im λ| T above
/// [`ALIAS_LIMIT_RAD`]: the sign flip per window of a fast decaying mode,
/// at π / T), then lateral tire lag, the lateral modes by the shared rule,
/// and the in-plane ones by where their energy sits.
pub fn name_modes(raw: &[Raw], horizon_s: f64) -> Vec<Mode> {
    let mut modes = vec![Mode::Other; raw.len()];
    let oscillatory = |l: &Complex<f64>| l.im > REAL_TOLERANCE;
    let lateral = |s: &Shares| s.get(Group::Lateral) >= LATERAL_SHARE;
    for (i, (l, p, s)) in raw.iter().enumerate() {
        if l.im.abs() * horizon_s > ALIAS_LIMIT_RAD {
            modes[i] = Mode::WindowArtefact;
        } else if !lateral(s) {
            modes[i] = in_plane(oscillatory(l), s);
        } else if p.lateral_lag > LAG_DOMINANCE * p.mechanical() {
            // Lateral tire lag: a mode the relaxed lateral slips dominate.
            modes[i] = Mode::Relaxation;
        }
    }
    let candidates: Vec<interface::modes::Lateral> = raw
        .iter()
        .map(|(l, p, s)| interface::modes::Lateral {
            re: l.re,
            im: l.im,
            lateral: lateral(s),
            roll: p.roll,
            steer: p.steer,
        })
        .collect();
    interface::modes::name_lateral(&candidates, &mut modes);
    modes
}

/// The in-plane motions that lead a mode, with their energy shares: the
/// wheels' spin and tread count as one (the spin inertia oscillates against
/// the tread's compliance), reported as [`Group::Spin`].
fn leaders(s: &Shares) -> [(Group, f64); 6] {
    [
        (Group::Surge, s.get(Group::Surge)),
        (Group::Heave, s.get(Group::Heave)),
        (Group::Pitch, s.get(Group::Pitch)),
        (Group::FrontTravel, s.get(Group::FrontTravel)),
        (Group::RearTravel, s.get(Group::RearTravel)),
        (Group::Spin, s.get(Group::Spin) + s.get(Group::Tread)),
    ]
}

/// The name of an in-plane mode from the motion holding the largest share
/// of its energy: surge longitudinal, heave bounce, pitch pitch, a
/// suspension travel wheel hop (oscillatory) or suspension (real); the
/// wheels relaxation when oscillatory with the treads holding at least
/// [`TREAD_LAG_SHARE`] (the spin against the treads exists only with the
/// tire lag) and, otherwise, wheel spin if the spin holds more than the
/// treads, relaxation if not.
fn in_plane(oscillatory: bool, s: &Shares) -> Mode {
    let Some((lead, share)) = leaders(s).into_iter().max_by(|a, b| a.1.total_cmp(&b.1)) else {
        return Mode::Other;
    };
    if share <= 0.0 {
        return Mode::Other;
    }
    match lead {
        Group::Surge => Mode::Longitudinal,
        Group::Heave => Mode::Bounce,
        Group::Pitch => Mode::Pitch,
        Group::FrontTravel | Group::RearTravel if oscillatory => Mode::WheelHop,
        Group::FrontTravel | Group::RearTravel => Mode::Suspension,
        _ if oscillatory && s.get(Group::Tread) >= TREAD_LAG_SHARE => Mode::Relaxation,
        _ if s.get(Group::Spin) >= s.get(Group::Tread) => Mode::WheelSpin,
        _ => Mode::Relaxation,
    }
}
