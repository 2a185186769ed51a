//! The scalars of an [`Evaluation`], each with the Rust place expression
//! that names it (`mass[2][1]`, `pose.r2[(0, 1)]`, `unit[3].v_gr[2]`): the
//! outputs of the recording and the left-hand sides of the generated code;
//! the same for a right-hand side [`Rhs`].

use nalgebra::{Matrix3, Vector3};
use vehicle::tire::{Slip, TireForces};

use crate::coords::N_DOF;
use crate::types::{Contact, Evaluation, Pose, Rates, Rhs, TireFrame};

/// Visit every scalar of `ev` with its place name relative to `ev`.
pub fn visit<S: Copy>(ev: &Evaluation<S>, f: &mut dyn FnMut(String, S)) {
    pose(&ev.pose, "pose.", f);
    rates(&ev.rates, "rates.", f);
    for (j, u) in ev.unit.iter().enumerate() {
        rates(u, &format!("unit[{j}]."), f);
    }
    for (i, row) in ev.mass.iter().enumerate() {
        for (j, &x) in row.iter().enumerate() {
            f(format!("mass[{i}][{j}]"), x);
        }
    }
    for (i, &x) in ev.lagrange.iter().enumerate() {
        f(format!("lagrange[{i}]"), x);
    }
    f("kinetic".into(), ev.kinetic);
    f("potential".into(), ev.potential);
    for (i, &x) in ev.momentum.iter().enumerate() {
        f(format!("momentum[{i}]"), x);
    }
}

fn vector<S: Copy>(v: &Vector3<S>, name: String, f: &mut dyn FnMut(String, S)) {
    for (i, &x) in v.iter().enumerate() {
        f(format!("{name}[{i}]"), x);
    }
}

/// Row by row, as the arrays it replaced were visited.
fn matrix<S: Copy>(m: &Matrix3<S>, name: String, f: &mut dyn FnMut(String, S)) {
    for i in 0..3 {
        for j in 0..3 {
            f(format!("{name}[({i}, {j})]"), m[(i, j)]);
        }
    }
}

fn pose<S: Copy>(p: &Pose<S>, pre: &str, f: &mut dyn FnMut(String, S)) {
    f(format!("{pre}cos_psi"), p.cos_psi);
    f(format!("{pre}sin_psi"), p.sin_psi);
    for (name, m) in [("r2", &p.r2), ("r3", &p.r3), ("r4", &p.r4)] {
        matrix(m, format!("{pre}{name}"), f);
    }
    for (name, v) in [
        ("gr", &p.gr),
        ("h", &p.h),
        ("gf", &p.gf),
        ("cr", &p.cr),
        ("cf", &p.cf),
        ("p", &p.p),
        ("s", &p.s),
        ("cp", &p.cp),
        ("n_f", &p.n_f),
        ("u_f", &p.u_f),
        ("o_r", &p.o_r),
        ("pitch_axis", &p.pitch_axis),
    ] {
        vector(v, format!("{pre}{name}"), f);
    }
    f(format!("{pre}w_f"), p.w_f);
    f(format!("{pre}mu"), p.mu);
    f(format!("{pre}mu_phi"), p.mu_phi);
    f(format!("{pre}mu_delta"), p.mu_delta);
}

fn rates<S: Copy>(r: &Rates<S>, pre: &str, f: &mut dyn FnMut(String, S)) {
    for (name, v) in [
        ("v_a", &r.v_a),
        ("omega_r", &r.omega_r),
        ("omega_f", &r.omega_f),
        ("omega_r_body", &r.omega_r_body),
        ("omega_f_body", &r.omega_f_body),
        ("v_gr", &r.v_gr),
        ("v_gf", &r.v_gf),
        ("omega_wr", &r.omega_wr),
        ("omega_wf", &r.omega_wf),
        ("v_p_material", &r.v_p_material),
        ("v_s_material", &r.v_s_material),
        ("v_p", &r.v_p),
        ("v_s", &r.v_s),
        ("v_cp", &r.v_cp),
    ] {
        vector(v, format!("{pre}{name}"), f);
    }
    f(format!("{pre}spin_r"), r.spin_r);
    f(format!("{pre}spin_f"), r.spin_f);
    f(format!("{pre}steer_rate"), r.steer_rate);
}

/// Visit every scalar of a right-hand side with its place name.
pub fn visit_rhs<S: Copy>(r: &Rhs<S>, f: &mut dyn FnMut(String, S)) {
    for (i, &x) in r.qdd.iter().enumerate() {
        f(format!("qdd[{i}]"), x);
    }
    for (k, c) in r.contacts.iter().enumerate() {
        let pre = format!("contacts[{k}].");
        vector(&c.frame.x_t, format!("{pre}frame.x_t"), f);
        vector(&c.frame.y_t, format!("{pre}frame.y_t"), f);
        f(format!("{pre}frame.camber"), c.frame.camber);
        f(format!("{pre}slip.lambda"), c.slip.lambda);
        f(format!("{pre}slip.alpha"), c.slip.alpha);
        f(format!("{pre}slip.camber"), c.slip.camber);
        f(format!("{pre}vx"), c.vx);
        f(format!("{pre}load"), c.load);
        let t = &c.forces;
        for (name, x) in [
            ("x", t.x),
            ("y", t.y),
            ("mx", t.mx),
            ("mz", t.mz),
            ("trail", t.trail),
            ("sigma", t.sigma),
        ] {
            f(format!("{pre}forces.{name}"), x);
        }
    }
    for (i, row) in r.mass.iter().enumerate() {
        for (j, &x) in row.iter().enumerate() {
            f(format!("mass[{i}][{j}]"), x);
        }
    }
    for (i, &x) in r.v_a.iter().enumerate() {
        f(format!("v_a[{i}]"), x);
    }
}

/// A right-hand side of zeros, for the generated code to fill.
pub fn zero_rhs() -> Rhs<f64> {
    let contact = Contact {
        frame: TireFrame {
            x_t: Vector3::zeros(),
            y_t: Vector3::zeros(),
            camber: 0.0,
        },
        slip: Slip {
            lambda: 0.0,
            alpha: 0.0,
            camber: 0.0,
        },
        vx: 0.0,
        load: 0.0,
        forces: TireForces {
            x: 0.0,
            y: 0.0,
            mx: 0.0,
            mz: 0.0,
            trail: 0.0,
            sigma: 0.0,
        },
    };
    Rhs {
        qdd: [0.0; N_DOF],
        contacts: [contact; 2],
        mass: [[0.0; N_DOF]; N_DOF],
        v_a: [0.0; 3],
    }
}
