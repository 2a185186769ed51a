//! Issue 11's question, measured: the same rigid-body kinematics chain (the
//! rotation chain R2 = Rx(φ), R3 = R2 Ry(ε), R4 = R3 Rz(δ), mass-centre
//! positions, angular velocities in body axes, v = v_A + ω ∧ r, and the
//! kinetic-energy dot products) over dual numbers, written with the crate's
//! `vec3` arrays and with nalgebra's `Matrix3`/`Vector3`.
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{Matrix3, Vector3};
use num_dual::{Dual64, DualNum};
use std::hint::black_box;
use symbolic::vec3::{self, add, cross, dot, lift, mul, mul_t, scale, sub};

/// Geometry of the chain: caster ε [rad], a, h, f, e [m] (values of the
/// paper's machine's order; the cost does not depend on them).
const CASTER: f64 = 0.4;
const A: f64 = 0.9;
const H: f64 = 0.55;
const F: f64 = 0.3;
const E: f64 = 0.05;
const MASS_R: f64 = 200.0;
const MASS_F: f64 = 20.0;

fn with_arrays(phi: Dual64, delta: Dual64, qd: [Dual64; 4]) -> Dual64 {
    let (sp, cp) = phi.sin_cos();
    let (sd, cd) = delta.sin_cos();
    let (se, ce) = CASTER.sin_cos();
    let r2 = vec3::rot_x(sp, cp);
    let r3 = vec3::matmul(&r2, &vec3::rot_y(Dual64::from(se), Dual64::from(ce)));
    let r4 = vec3::matmul(&r3, &vec3::rot_z(sd, cd));
    let gr = mul(&r2, lift([0.0, 0.0, -H]));
    let h = mul(&r3, lift([A, 0.0, 0.0]));
    let gf = add(
        h,
        add(
            mul(&r3, lift([0.0, 0.0, -F])),
            mul(&r4, lift([E, 0.0, 0.0])),
        ),
    );
    let z = Dual64::from(0.0);
    let v_a = [qd[0], z, z];
    let omega_r = [qd[1], z, qd[2]];
    let omega_f = add(omega_r, scale(vec3::col(&r3, 2), qd[3]));
    let wr = mul_t(&r2, omega_r);
    let wf = mul_t(&r4, omega_f);
    let v_gr = add(v_a, cross(omega_r, gr));
    let v_gf = add(add(v_a, cross(omega_r, h)), cross(omega_f, sub(gf, h)));
    dot(v_gr, v_gr) * MASS_R + dot(v_gf, v_gf) * MASS_F + dot(wr, wr) + dot(wf, wf)
}

fn rx(s: Dual64, c: Dual64) -> Matrix3<Dual64> {
    let (o, z) = (Dual64::from(1.0), Dual64::from(0.0));
    Matrix3::new(o, z, z, z, c, -s, z, s, c)
}
fn ry(s: Dual64, c: Dual64) -> Matrix3<Dual64> {
    let (o, z) = (Dual64::from(1.0), Dual64::from(0.0));
    Matrix3::new(c, z, s, z, o, z, -s, z, c)
}
fn rz(s: Dual64, c: Dual64) -> Matrix3<Dual64> {
    let (o, z) = (Dual64::from(1.0), Dual64::from(0.0));
    Matrix3::new(c, -s, z, s, c, z, z, z, o)
}
fn v(x: f64, y: f64, z: f64) -> Vector3<Dual64> {
    Vector3::new(Dual64::from(x), Dual64::from(y), Dual64::from(z))
}

fn with_nalgebra(phi: Dual64, delta: Dual64, qd: [Dual64; 4]) -> Dual64 {
    let (sp, cp) = phi.sin_cos();
    let (sd, cd) = delta.sin_cos();
    let (se, ce) = CASTER.sin_cos();
    let r2 = rx(sp, cp);
    let r3 = r2 * ry(Dual64::from(se), Dual64::from(ce));
    let r4 = r3 * rz(sd, cd);
    let gr = r2 * v(0.0, 0.0, -H);
    let h = r3 * v(A, 0.0, 0.0);
    let gf = h + r3 * v(0.0, 0.0, -F) + r4 * v(E, 0.0, 0.0);
    let z = Dual64::from(0.0);
    let v_a = Vector3::new(qd[0], z, z);
    let omega_r = Vector3::new(qd[1], z, qd[2]);
    let omega_f = omega_r + r3.column(2) * qd[3];
    let wr = r2.tr_mul(&omega_r);
    let wf = r4.tr_mul(&omega_f);
    let v_gr = v_a + omega_r.cross(&gr);
    let v_gf = v_a + omega_r.cross(&h) + omega_f.cross(&(gf - h));
    v_gr.dot(&v_gr) * MASS_R + v_gf.dot(&v_gf) * MASS_F + wr.dot(&wr) + wf.dot(&wf)
}

fn benches(c: &mut Criterion) {
    let phi = Dual64::new(0.3, 1.0);
    let delta = Dual64::from(0.05);
    let qd = [15.0, 0.1, 0.075, 0.01].map(Dual64::from);
    let (a, n) = (with_arrays(phi, delta, qd), with_nalgebra(phi, delta, qd));
    assert!(
        (a.re - n.re).abs() <= 1e-9 * a.re.abs() && (a.eps - n.eps).abs() <= 1e-9 * a.eps.abs()
    );
    c.bench_function("kinematics_chain/vec3", |b| {
        b.iter(|| with_arrays(black_box(phi), black_box(delta), black_box(qd)))
    });
    c.bench_function("kinematics_chain/nalgebra", |b| {
        b.iter(|| with_nalgebra(black_box(phi), black_box(delta), black_box(qd)))
    });
}
criterion_group!(chain, benches);
criterion_main!(chain);
