//! Tire laws as pure functions of slip, camber and load.
//!
//! [`paper`] is the paper's semi-empirical law: Magic Formula curves driven by
//! the brush model's theoretical slips (eqs. 18–25) and the residual aligning
//! moment chosen in docs/sources.md, paper notes. Where the printed formulas are
//! ill-posed the decision taken is named in the doc comment of the function concerned.
//!
//! Sign conventions (tire frame: x along the wheel's heading in the ground
//! plane, y to its right, z down): `lambda > 0` drives (the tread moves
//! backwards over the ground), `alpha > 0` when the contact slides to the
//! left, i.e. the wheel heads to the right of its path; both give positive
//! forces. Positive camber leans the wheel to the right and pushes it right.

use crate::friction_ellipse;
use crate::scalar::{Scalar, c};
use crate::tire_params::TireParams;

/// Regularization of the total theoretical slip σ = √(σx² + σy² + s²) [-].
///
/// The coupling factors σx/σ, σy/σ of eq. (19) are 0/0 at zero slip; with this
/// tiny s they tend to their exact limits and stay differentiable there.
/// It shifts σ by s²/(2σ), below 1e-12 relative for any σ ≥ 1e-6.
pub const SLIP_REGULARIZATION: f64 = 1e-12;

/// Kinematic slips of one tire.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slip<S> {
    /// Practical longitudinal slip λ [-].
    pub lambda: S,
    /// Slip angle α [rad].
    pub alpha: S,
    /// Camber φ* of the wheel plane from the road normal, positive leaning right [rad].
    pub camber: S,
}

/// Forces and moments of the road on one tire, in the tire frame at the contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TireForces<S> {
    /// Longitudinal force X [N].
    pub x: S,
    /// Lateral force Y [N].
    pub y: S,
    /// Overturning moment Mx about the tire x axis [N m].
    pub mx: S,
    /// Aligning moment Mz about the tire z axis (down) [N m].
    pub mz: S,
    /// Pneumatic trail tr (eq. 24) [m].
    pub trail: S,
    /// Total theoretical slip σ (eq. 18) [-].
    pub sigma: S,
}

/// Theoretical slips (eq. 18): (σx, σy, σ), σx = λ/(1 + λ), σy = tan α/(1 + λ).
///
/// Lock (λ → −1) treatment: the denominator is the rolling share
/// max(|1 + λ|, ε) of [`crate::slip::rolling_share`] (ε =
/// [`crate::slip::LOCK_ROLLING_SHARE`]), which is 1 + λ bit for bit for
/// λ > ε − 1. At lock σ is large and finite (every curve at its sliding
/// value); past it (the wheel turning backwards) σx keeps the sign of λ, so
/// the force still opposes the slip velocity.
#[inline]
pub fn theoretical_slip<S: Scalar>(lambda: S, alpha: S) -> (S, S, S) {
    let one_plus = crate::slip::rolling_share(lambda);
    let sx = lambda / one_plus;
    let sy = alpha.tan() / one_plus;
    let s = (sx * sx + sy * sy + c::<S>(SLIP_REGULARIZATION * SLIP_REGULARIZATION)).sqrt();
    (sx, sy, s)
}

/// The Magic Formula's inner angle C·atan(B x − E (B x − atan(B x))).
#[inline]
pub fn mf_angle<S: Scalar>(b: f64, cc: f64, e: f64, x: S) -> S {
    let bx = x * b;
    (bx - (bx - bx.atan()) * e).atan() * cc
}

/// The paper's brush-theoretical-slip tire law (eqs. 18–25), at vertical load
/// `load` Z > 0 [N] for a wheel of radius `radius` R [m].
///
/// - X (eqs. 19–20) as printed: (σx/σ)(Z/Zo) Dx sin(Θx(σ*)), σ* = σ Zo/Z.
/// - Y (eqs. 19, 21), decision T1: Y = (Z/Zo) Dy sin((σy/σ) Θy(σ*) + Θφ(φ*)).
///   Printed, the factor σy/σ multiplies the whole force, camber thrust
///   included, which makes Y jump from +thrust to −thrust as α crosses zero at
///   any camber. Weighting the slip's share of the angle instead equals the
///   printed form in pure lateral slip (σy > 0), mirrors it for σy < 0, keeps
///   the camber thrust continuous, and still shares the grip with σx. Being an
///   angle weighting, the resultant can pass the peak friction in strongly
///   combined slip near the peak (σ ≳ 0.1): this law holds it by the friction
///   ellipse of [`crate::friction_ellipse`] on (Z/Zo) Dx, (Z/Zo) Dy, which
///   never binds in the linear range; [`paper_unlimited`] is T1 without it.
/// - Mx (eq. 22): R Z (qsx3 Y/Zo − qsx2 φ*).
/// - Mz (eq. 23): −tr Yα + X R (ssz2 Y/Zo + ssz3 φ*) + Mres, decision T2: the
///   trail tr = (Z/Zo) Dt cos(Θt(σ*)) cos(σy) (eqs. 24–25) acts on the slip
///   part Yα = Y − Y(σy = 0) only (camber thrust acts at the contact centre),
///   and the printed factor σy/σ of (24), already inside Yα, is not applied
///   twice: applied to Y it would make Mz even in α.
/// - Mres (docs/sources.md, paper notes): Z R qdz8 φ* cos(atan(Bt σ*)), steering toward the lean.
pub fn paper<S: Scalar>(p: &TireParams, radius: f64, load: S, slip: &Slip<S>) -> TireForces<S> {
    paper_law(p, radius, load, slip, true)
}

/// [`paper`] without the friction-ellipse limit: decision T1 as it stands,
/// whose resultant can pass the peak in combined slip near the peak
/// (eqs. 19, 21 printed, X = (σx/σ)(Z/Zo) Dx sin Θx and
/// Y = (σy/σ)(Z/Zo) Dy sin Θy, stay inside the ellipse by themselves, but
/// flip the camber thrust with the sign of α; see T1).
pub fn paper_unlimited<S: Scalar>(
    p: &TireParams,
    radius: f64,
    load: S,
    slip: &Slip<S>,
) -> TireForces<S> {
    paper_law(p, radius, load, slip, false)
}

/// The paper's law, with the friction-ellipse limit when `limited`.
fn paper_law<S: Scalar>(
    p: &TireParams,
    radius: f64,
    load: S,
    slip: &Slip<S>,
    limited: bool,
) -> TireForces<S> {
    let z0 = p.nominal_load;
    let (sx, sy, s) = theoretical_slip(slip.lambda, slip.alpha);
    let load_ratio = load / z0;
    let s_star = s / load_ratio;
    let phi = slip.camber;

    let x = sx / s * load_ratio * mf_angle(p.bx, p.cx, p.ex, s_star).sin() * p.dx;

    let camber_angle = mf_angle(p.b_phi, p.c_phi, p.e_phi, phi);
    let slip_angle = sy / s * mf_angle(p.by, p.cy, p.ey, s_star);
    let y = load_ratio * (slip_angle + camber_angle).sin() * p.dy;
    let y_camber = load_ratio * camber_angle.sin() * p.dy;
    let (x, y, y_slip) = if limited {
        let k = friction_ellipse::scale(x, y, load_ratio * p.dx, load_ratio * p.dy);
        (x * k, y * k, (y - y_camber) * k)
    } else {
        (x, y, y - y_camber)
    };

    let mx = load * radius * (y / z0 * p.qsx3 - phi * p.qsx2);

    let trail = load_ratio * mf_angle(p.bt, p.ct, p.et, s_star).cos() * sy.cos() * p.dt;
    let m_res = load * radius * p.qdz8 * phi * (s_star * p.bt).atan().cos();
    let mz = -trail * y_slip + x * radius * (y / z0 * p.ssz2 + phi * p.ssz3) + m_res;

    TireForces {
        x,
        y,
        mx,
        mz,
        trail,
        sigma: s,
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use num_dual::Dual64;

    /// The representative 120/70 R17 set (docs/sources.md, vehicle data), for
    /// unit tests.
    pub(crate) fn params() -> TireParams {
        TireParams {
            nominal_load: 1200.0,
            bx: 12.0,
            cx: 1.6,
            dx: 1560.0,
            ex: 0.0,
            by: 9.0,
            cy: 1.2,
            dy: 1500.0,
            ey: -0.5,
            b_phi: 0.75,
            c_phi: 1.0,
            e_phi: 0.0,
            qsx2: 0.2,
            qsx3: 0.05,
            ssz2: 0.0,
            ssz3: 0.2,
            dt: 0.03,
            bt: 10.0,
            ct: 1.2,
            et: -0.5,
            qdz8: 0.05,
            slip_limit: 0.5,
        }
    }
    const R: f64 = 0.3048;

    fn f(l: f64, a: f64, g: f64, z: f64) -> TireForces<f64> {
        paper(
            &params(),
            R,
            z,
            &Slip {
                lambda: l,
                alpha: a,
                camber: g,
            },
        )
    }

    #[test]
    fn mirror_symmetry_odd_in_slip_angle_and_camber() {
        for &(l, a, g) in &[
            (0.0, 0.02, 0.1),
            (0.05, -0.1, 0.3),
            (-0.03, 0.2, -0.4),
            (0.1, 0.0, 0.2),
        ] {
            let p = f(l, a, g, 1100.0);
            let m = f(l, -a, -g, 1100.0);
            assert_eq!(p.x, m.x);
            assert!((p.y + m.y).abs() < 1e-12 * p.y.abs().max(1.0));
            assert!((p.mx + m.mx).abs() < 1e-12 * p.mx.abs().max(1.0));
            assert!((p.mz + m.mz).abs() < 1e-12 * p.mz.abs().max(1.0));
        }
        // X is odd in lambda for small slip (sin is odd, sigma even).
        let a = f(0.01, 0.0, 0.0, 1200.0);
        let sx: f64 = 0.01 / 1.01;
        let b = f(-sx / (1.0 + sx), 0.0, 0.0, 1200.0); // sigma_x = -0.01/1.01
        assert!((a.x + b.x).abs() < 1e-9 * a.x.abs());
    }

    /// At zero slip and camber, a law's stiffnesses are the B·C·D products
    /// of the paper's set, scaled by the load for camber, to `tol` relative.
    pub(crate) fn assert_bcd_stiffnesses(
        law: impl Fn(Dual64, &Slip<Dual64>) -> TireForces<Dual64>,
        tol: f64,
    ) {
        let p = params();
        for &z in &[800.0, 1200.0, 1500.0] {
            let d = |lambda, alpha, camber| {
                law(
                    Dual64::from(z),
                    &Slip {
                        lambda,
                        alpha,
                        camber,
                    },
                )
            };
            let zero = Dual64::from(0.0);
            let one = Dual64::from(0.0).derivative();
            let kx = d(one, zero, zero).x.eps;
            let ky = d(zero, one, zero).y.eps;
            let kg = d(zero, zero, one).y.eps;
            assert!((kx - p.bx * p.cx * p.dx).abs() < tol * kx, "{kx}");
            assert!((ky - p.by * p.cy * p.dy).abs() < tol * ky, "{ky}");
            let camber = p.b_phi * p.c_phi * p.dy * z / p.nominal_load;
            assert!((kg - camber).abs() < tol * kg, "{kg} vs {camber}");
        }
    }

    #[test]
    fn linear_stiffnesses_are_bcd_products() {
        let p = params();
        assert_bcd_stiffnesses(|z, s| paper(&p, R, z, s), 1e-6);
    }

    #[test]
    fn similarity_scaling_of_eq_19() {
        // Pure slip: F(sigma, Z) = (Z/Zo) F(sigma Zo/Z, Zo).
        let p = params();
        let z = 900.0;
        for &a in &[0.01f64, 0.05, 0.2] {
            let at = |alpha: f64, load: f64| {
                paper(
                    &p,
                    R,
                    load,
                    &Slip {
                        lambda: 0.0,
                        alpha,
                        camber: 0.0,
                    },
                )
                .y
            };
            let scaled = (a.tan() * p.nominal_load / z).atan();
            assert!(
                (at(a, z) - z / p.nominal_load * at(scaled, p.nominal_load)).abs()
                    < 1e-9 * at(a, z).abs()
            );
        }
    }

    #[test]
    fn peak_lateral_force_is_dy_scaled_by_load() {
        let p = params();
        for &z in &[600.0, 1200.0, 1800.0] {
            let peak = (0..20000)
                .map(|i| f(0.0, i as f64 * 1e-4 * 1.2, 0.0, z).y)
                .fold(0.0, f64::max);
            let expected = p.dy * z / p.nominal_load;
            assert!(peak <= expected * (1.0 + 1e-12));
            assert!(peak > expected * (1.0 - 1e-5), "{peak} vs {expected}");
        }
    }

    /// Slips (λ, α) that give theoretical slips (σx, σy) (inverse of eq. 18).
    fn from_theoretical(sx: f64, sy: f64) -> (f64, f64) {
        let lambda = sx / (1.0 - sx);
        (lambda, (sy * (1.0 + lambda)).atan())
    }

    #[test]
    fn combined_slip_never_exceeds_pure_slip() {
        // At equal theoretical slip components, adding the other component
        // only shares the grip out: |X(σx, σy)| <= |X(σx, 0)|, same for Y.
        for i in 0..40 {
            for j in 1..40 {
                let sx = -0.3 + 0.6 * i as f64 / 39.0;
                let sy = 0.3 * j as f64 / 39.0;
                let (l, a) = from_theoretical(sx, sy);
                let (lx, _) = from_theoretical(sx, 0.0);
                let (_, ay) = from_theoretical(0.0, sy);
                let comb = f(l, a, 0.0, 1200.0);
                let pure_x = f(lx, 0.0, 0.0, 1200.0);
                let pure_y = f(0.0, ay, 0.0, 1200.0);
                assert!(
                    comb.x.abs() <= pure_x.x.abs() * (1.0 + 1e-12),
                    "x {sx} {sy} {} {}",
                    comb.x,
                    pure_x.x
                );
                assert!(
                    comb.y.abs() <= pure_y.y.abs() * (1.0 + 1e-12),
                    "y {sx} {sy} {} {}",
                    comb.y,
                    pure_y.y
                );
                // T1 weights the angle, not the force: unlimited, the resultant
                // stays inside the peak friction only up to sigma = 0.08 (the
                // operating range); the friction ellipse holds it everywhere.
                assert!(comb.x.hypot(comb.y) <= 1560.0, "resultant at {sx} {sy}");
                if sx.hypot(sy) <= 0.08 {
                    let free = paper_unlimited(
                        &params(),
                        R,
                        1200.0,
                        &Slip {
                            lambda: l,
                            alpha: a,
                            camber: 0.0,
                        },
                    );
                    assert!(
                        free.x.hypot(free.y) <= 1560.0,
                        "unlimited resultant at {sx} {sy}"
                    );
                }
            }
        }
    }

    #[test]
    fn zero_slip_is_smooth_and_camber_thrust_continuous() {
        let g = 0.1;
        let left = f(0.0, -1e-9, g, 1200.0).y;
        let right = f(0.0, 1e-9, g, 1200.0).y;
        let at = f(0.0, 0.0, g, 1200.0).y;
        assert!(at > 0.0);
        assert!((left - at).abs() < 1e-3 && (right - at).abs() < 1e-3);
        // derivative at zero slip is finite and equals the cornering stiffness share
        let d = paper(
            &params(),
            R,
            Dual64::from(1200.0),
            &Slip {
                lambda: Dual64::from(0.0),
                alpha: Dual64::from(0.0).derivative(),
                camber: Dual64::from(g),
            },
        );
        assert!(d.y.eps.is_finite() && d.y.eps > 0.0);
        assert!(d.x.re == 0.0 && d.mz.eps.is_finite());
    }

    #[test]
    fn aligning_moment_restores_and_residual_steers_into_lean() {
        let small = f(0.0, 0.02, 0.0, 1200.0);
        assert!(
            small.y > 0.0 && small.mz < 0.0,
            "aligning moment opposes the slip angle"
        );
        let cam = f(0.0, 0.0, 0.2, 1200.0);
        assert!(
            cam.mz > 0.0,
            "camber twisting torque steers toward the lean"
        );
        assert!(
            cam.mx < 0.0,
            "overturning moment of a leaning tire resists the lean"
        );
    }
}
