//! T from the generic kinematics against the paper's printed energies
//! (eqs. 37 and 41, the factor ½ on Irz restored per docs/sources.md,
//! paper notes) and the velocities against the derivatives of the positions.

mod common;

use common::{Rng, model};
use num_dual::{Dual64, DualNum};
use symbolic::Options;
use symbolic::energy::kinetic;
use symbolic::kinematics::{pose, rates};

/// The paper's Tr (37) + Tf (41) + Tω (42, 43), typed from the seed.
fn paper_t(v: &vehicle::Vehicle, q: &[f64; 7], qd: &[f64; 7]) -> f64 {
    let g = &v.geometry;
    let (a, e, f, h) = (g.a, g.e, g.f, g.h);
    let (se, ce) = g.caster.sin_cos();
    let (sp, cp) = q[3].sin_cos();
    let (sd, cd) = q[4].sin_cos();
    let (ps, ph, de) = (qd[2], qd[3], qd[4]);
    // quasi-velocities of A in Σ1
    let (spsi, cpsi) = q[2].sin_cos();
    let x1 = qd[0] * cpsi + qd[1] * spsi;
    let y1 = -qd[0] * spsi + qd[1] * cpsi;
    let (mr, mf) = (v.rear_frame.mass, v.front_frame.mass);
    let ir = &v.rear_frame.inertia;
    let crxz = -ir.xz;
    let tr = 0.5
        * mr
        * ((x1 - h * sp * ps).powi(2) + (y1 + h * cp * ph).powi(2) + (h * sp * ph).powi(2))
        + 0.5 * ir.xx * ph * ph
        + 0.5 * ir.yy * (sp * ps).powi(2)
        + 0.5 * ir.zz * (cp * ps).powi(2)
        - crxz * cp * ph * ps;
    let fi = &v.front_frame.inertia;
    let tf = 0.5
        * mf
        * ((x1
            - e * ce * sd * de
            - (a * se * sp + e * sd * cp + e * se * cd * sp + f * ce * sp) * ps)
            .powi(2)
            + (y1 + a * se * cp * ph - e * sd * sp * ph
                + e * cd * cp * de
                + e * se * cd * cp * ph
                - e * se * sd * sp * de
                + f * ce * cp * ph
                + (a * ce + e * cd * ce - f * se) * ps)
                .powi(2)
            + (a * se * sp * ph
                + e * sd * cp * ph
                + e * cd * sp * de
                + e * se * cd * sp * ph
                + e * se * sd * cp * de
                + f * ce * sp * ph)
                .powi(2))
        + 0.5 * fi.xx * (ce * cd * ph + (sd * sp - se * cd * cp) * ps).powi(2)
        + 0.5 * fi.yy * (-ce * sd * ph + (cd * sp + se * sd * cp) * ps).powi(2)
        + 0.5 * fi.zz * (de + se * ph + ce * cp * ps).powi(2);
    // (43): wheel total rate about its axle = frame rate about Y + θ̇.
    let wr_y = sp * ps;
    let wf_y = -ce * sd * ph + (cd * sp + se * sd * cp) * ps;
    let spin = |i: f64, n: f64, wy: f64, th: f64| 0.5 * i * ((wy + n * th).powi(2) - wy * wy);
    let tw = spin(v.wheels.rear.spin_inertia, 1.0, wr_y, qd[5])
        + spin(v.wheels.front.spin_inertia, 1.0, wf_y, qd[6])
        + spin(
            v.flywheels.rear.inertia,
            v.flywheels.rear.ratio,
            wr_y,
            qd[5],
        )
        + spin(
            v.flywheels.front.inertia,
            v.flywheels.front.ratio,
            wf_y,
            qd[6],
        );
    tr + tf + tw
}

#[test]
fn kinetic_energy_equals_the_papers_printed_tr_and_tf() {
    let m = model(Options::default());
    let mut rng = Rng(7);
    for _ in 0..200 {
        let (q, qd) = rng.state(1.2, 0.8);
        let p = pose(&m, &q);
        let t = kinetic(&m, &rates(&m, &p, &qd));
        let tp = paper_t(m.vehicle(), &q, &qd);
        assert!((t - tp).abs() <= 1e-12 * tp.abs(), "T = {t}, paper {tp}");
    }
}

#[test]
fn velocities_are_the_derivatives_of_the_positions() {
    let m = model(Options::default());
    let mut rng = Rng(11);
    for _ in 0..50 {
        let (q, qd) = rng.state(1.0, 0.7);
        // Positions in the inertial frame, differentiated along the motion.
        let qt: [Dual64; 7] = std::array::from_fn(|i| Dual64::new(q[i], qd[i]));
        let pd = pose(&m, &qt);
        let (s, c) = (qt[2].sin(), qt[2].cos());
        let inertial = |v: [Dual64; 3]| {
            [
                qt[0] + c * v[0] - s * v[1],
                qt[1] + s * v[0] + c * v[1],
                v[2],
            ]
        };
        let pr = pose(&m, &q);
        let r = rates(&m, &pr, &qd);
        let (sf, cf) = q[2].sin_cos();
        let to_inertial = |v: [f64; 3]| [cf * v[0] - sf * v[1], sf * v[0] + cf * v[1], v[2]];
        for (name, pos, vel) in [
            ("Gr (34)", pd.gr, r.v_gr),
            ("Gf (38)", pd.gf, r.v_gf),
            ("P", pd.p, r.v_p),
            ("S", pd.s, r.v_s),
            ("cp", pd.cp, r.v_cp),
        ] {
            let dp = inertial(pos.into()).map(|x| x.eps);
            let v = to_inertial(vel.into());
            for k in 0..3 {
                assert!(
                    (dp[k] - v[k]).abs() < 1e-12 * (1.0 + v[k].abs()),
                    "{name}[{k}]: {} vs {}",
                    dp[k],
                    v[k]
                );
            }
        }
    }
}

#[test]
fn contact_points_sit_where_the_paper_puts_them_when_straight() {
    let m = model(Options::default());
    let g = &m.vehicle().geometry;
    for &phi in &[0.0, 0.3, -0.6] {
        let q = [0.0, 0.0, 0.0, phi, 0.0, 0.0, 0.0];
        let p = pose(&m, &q);
        assert!((p.p[0] + g.b).abs() < 1e-15 && p.p[2].abs() < 1e-15);
        // At δ = 0, S is on the ground, a/cos ε − t ahead of A: that is l
        // (eq. 3) to within the file's rounding of a.
        assert!(
            (p.s[0] - (g.a / g.caster.cos() - g.trail)).abs() < 1e-12,
            "{}",
            p.s[0]
        );
        assert!((p.s[0] - g.l).abs() < 1e-6, "{}", p.s[0]);
        assert!(p.s[1].abs() < 1e-12 && p.s[2].abs() < 1e-12);
    }
    // The trail: the steering axis meets the ground t ahead of S.
    let q = [0.0; 7];
    let p = pose(&m, &q);
    let (se, ce) = g.caster.sin_cos();
    let s_axis = -p.h[2] / ce; // along Z3 from H down to the ground
    let ground = p.h[0] + s_axis * se;
    assert!(
        (ground - p.s[0] - g.trail).abs() < 1e-12,
        "trail {}",
        ground - p.s[0]
    );
}
