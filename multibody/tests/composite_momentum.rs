//! Why a composite rapier body keeps dL/dt = τ worse than the same parts
//! welded by a fixed multibody joint (issue 23, the weld of
//! `Config::weld_locked_parts`): one free, torque-free body with an asymmetric inertia
//! (rotated principal frame), gravity off, built
//!
//! - (a) `composite`: one link with the parts' combined mass properties
//!   (`bodies::combine`, as the weld builds it),
//! - (b) `welded`: the two parts as two links joined by a fixed multibody joint,
//! - (c) `rigid`: the composite as a plain rapier rigid body (no multibody),
//!
//! each optionally carrying a spinning rotor on a revolute joint (the
//! machine's wheels), and measures |L(T) − L(0)| / |L(0)| at dt, dt/2, dt/4
//! with rapier's per-body gyroscopic switch on and off.
//!
//! What rapier 0.36.1 does (src/dynamics/joint/multibody_joint/multibody.rs):
//! per step M(q) Δv = dt f(q, v) with the generalized force f = Σ Jₖᵀ(Fₖ −
//! ωₖ×Iₖωₖ − mₖ J̇ₖv) and, instead of M, the "augmented" matrix M + dt Σ
//! Jₖᵀ(Gₖ + Mₖ Cₖ)Jₖ, with Gₖ = ω̃Iₖ − (Iₖω)~ the exact derivative of the
//! gyroscopic term and Cₖ the link's coriolis matrix (J̇ₖ terms), then
//! q⁺ = q + dt v⁺ (rotations by exp(dt ω⁺)). The gyroscopic term of a
//! multibody link is always on: the per-body switch gates only the rigid-body
//! solver's gyroscopic pass ("false ... for multibody links",
//! src/dynamics/solver/velocity_solver.rs).
//!
//! For one link whose origin is its mass centre (case a) the augmented
//! matrix is the exact Jacobian of f: the step is the linearly implicit
//! (one-Newton) backward Euler of Euler's equations, whose angular momentum
//! error per step is (dt²/2) ω×(ω×L) + O(dt³) (from L⁺ − L = IΔω + (I⁺ − I)ω⁺
//! with I⁺ = e^{dt ω̃⁺} I e^{−dt ω̃⁺}), so after T the error is
//! ΔL ≈ (dt/2) ∫₀ᵀ ω×(ω×L) dt: first order, with a constant set by the
//! tumbling motion alone. The welded pair (case b) gives the same numbers
//! to 1e-9: the linearization is consistent for a rigid weld, and the
//! step does not depend on which point is the root's. What differs is a
//! spinning child. Its `shift02` Coriolis block (the offset of its joint
//! from the parent's mass centre) is built with the child's own angular
//! velocity, spin included, where the J̇ term it linearizes has the
//! parent's. The first-order constant then grows with spin × offset, and
//! merging moves the parent's mass centre away from the axle
//! (docs/multibody-performance.md).

use multibody::bodies::{Part, combine};
use multibody::engine::Engine;
use nalgebra::{Matrix3, Rotation3, Vector3};
use rapier3d_f64::math::{Matrix, Vector};
use rapier3d_f64::prelude::{FixedJointBuilder, RevoluteJointBuilder, RigidBodyHandle};

/// Duration of each run [s].
const DURATION_S: f64 = 2.0;
/// Coarsest step of the ladder [s]: the machine's default.
const STEP_S: f64 = 1e-3;
/// Initial angular velocity, tumbling about no principal axis [rad/s].
const OMEGA0: [f64; 3] = [0.8, 2.5, -1.6];
/// Rotor spin relative to its carrier, about the build y axis [rad/s].
const ROTOR_SPIN: f64 = 60.0;
/// Rotor spins of the scan that separates the spin's share [rad/s].
const SPIN_SCAN: [f64; 3] = [0.0, 15.0, 30.0];
/// Step of the RK4 reference of Euler's equations [s].
const REFERENCE_STEP_S: f64 = 1e-5;

/// Part 1 (the main frame's role) [kg, m, kg m²].
fn part1() -> Part {
    Part {
        mass: 12.0,
        centre: [0.0, 0.0, 0.0],
        inertia: [[0.4, 0.0, 0.0], [0.0, 1.1, 0.0], [0.0, 0.0, 0.9]],
    }
}

/// Part 2 (the swingarm's role), off-centre, with products of inertia [kg, m, kg m²].
fn part2() -> Part {
    Part {
        mass: 5.0,
        centre: [0.5, 0.12, -0.35],
        inertia: [[0.08, 0.01, 0.0], [0.01, 0.3, 0.02], [0.0, 0.02, 0.25]],
    }
}

/// Where the rotor sits in the runs that have one: off both mass centres,
/// as a wheel's axle is [m].
const ROTOR_AT: [f64; 3] = [0.7, 0.0, -0.5];

/// The rotor (a wheel, spin axis y) at `centre` [kg, m, kg m²].
fn rotor(centre: [f64; 3]) -> Part {
    Part {
        mass: 2.0,
        centre,
        inertia: [[0.05, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.05]],
    }
}

/// How the body is built.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Build {
    /// One multibody link with the combined mass properties.
    Composite,
    /// Two multibody links joined by a fixed joint.
    Welded,
    /// The composite, its rotor carried by a massless link welded to it at
    /// the rotor's centre (so the rotor's joint sits at its parent's origin).
    CompositeAxle,
    /// One plain rigid body (no multibody; no rotor possible).
    Rigid,
}

fn v(a: [f64; 3]) -> Vector {
    Vector::new(a[0], a[1], a[2])
}

fn m(a: [[f64; 3]; 3]) -> Matrix {
    Matrix::from_cols(v(a[0]), v(a[1]), v(a[2]))
}

fn add(e: &mut Engine, p: &Part) -> RigidBodyHandle {
    e.add_body(p.mass, v(p.centre), m(p.inertia))
}

/// Velocity (mass centre, angular) of body `h` at its current pose [m/s, rad/s]:
/// of a multibody link, its body Jacobian times the generalized velocity
/// (rapier writes a link's `RigidBody` velocity only at the start of the
/// next step, so after a step it still holds the step's initial velocity,
/// an O(dt) offset from the pose; the machine reads its links the same way,
/// `machine::coords`).
fn velocity(e: &Engine, h: RigidBodyHandle) -> (Vector, Vector) {
    let mbs = &e.sets.multibody_joints;
    match mbs.rigid_body_link(h) {
        Some(link) => {
            let mb = mbs.get_multibody(link.multibody).expect("multibody");
            let v = mb.body_jacobian(link.id) * mb.generalized_velocity();
            (Vector::new(v[0], v[1], v[2]), Vector::new(v[3], v[4], v[5]))
        }
        None => {
            let rb = &e.sets.bodies[h];
            (rb.linvel(), rb.angvel())
        }
    }
}

/// Angular momentum of every body about the common mass centre [N m s].
fn momentum(e: &Engine) -> Vector {
    let (mut mass, mut c, mut p) = (0.0, Vector::ZERO, Vector::ZERO);
    for (h, rb) in e.sets.bodies.iter() {
        mass += rb.mass();
        c += rb.center_of_mass() * rb.mass();
        p += velocity(e, h).0 * rb.mass();
    }
    let (c, vc) = (c / mass, p / mass);
    let mut l = Vector::ZERO;
    for (h, rb) in e.sets.bodies.iter() {
        let (lin, ang) = velocity(e, h);
        let r = Matrix::from_quat(rb.position().rotation);
        let local = rb
            .mass_properties()
            .local_mprops
            .reconstruct_inertia_matrix();
        l += r * local * r.transpose() * ang
            + (rb.center_of_mass() - c).cross((lin - vc) * rb.mass());
    }
    l
}

/// Build, set the initial motion, run `DURATION_S` at `dt`; returns ΔL and L(0).
fn run(build: Build, rotor_at: Option<[f64; 3]>, gyro: bool, dt: f64) -> (Vector, Vector) {
    run_spinning(build, rotor_at, ROTOR_SPIN, gyro, dt)
}

/// [`run`] with the rotor spinning at `spin` [rad/s].
fn run_spinning(
    build: Build,
    rotor_at: Option<[f64; 3]>,
    spin: f64,
    gyro: bool,
    dt: f64,
) -> (Vector, Vector) {
    let mut e = Engine::new(Vector::ZERO, 1);
    let omega = v(OMEGA0);
    let (root, carrier) = match build {
        Build::Composite | Build::Rigid | Build::CompositeAxle => {
            let parts = [part1(), part2()];
            let h = add(&mut e, &combine(&parts));
            (h, h)
        }
        Build::Welded => {
            let (p1, p2) = (part1(), part2());
            let h1 = add(&mut e, &p1);
            let h2 = add(&mut e, &p2);
            let j = FixedJointBuilder::new()
                .local_anchor1(v(p2.centre) - v(p1.centre))
                .local_anchor2(Vector::ZERO);
            e.attach(h1, h2, j).expect("weld");
            (h1, h2)
        }
    };
    let mut rotor_handle = None;
    if let Some(at) = rotor_at {
        assert!(build != Build::Rigid, "a rigid body carries no rotor");
        let r = rotor(at);
        let carrier = if build == Build::CompositeAxle {
            let h = e.add_body(0.0, v(at), Matrix::ZERO);
            let j = FixedJointBuilder::new()
                .local_anchor1(v(at) - e.sets.bodies[root].center_of_mass())
                .local_anchor2(Vector::ZERO);
            e.attach(root, h, j).expect("axle");
            h
        } else {
            carrier
        };
        let h = add(&mut e, &r);
        let anchor = v(r.centre) - e.sets.bodies[carrier].center_of_mass();
        let j = RevoluteJointBuilder::new(Vector::Y)
            .local_anchor1(anchor)
            .local_anchor2(Vector::ZERO);
        e.attach(carrier, h, j).expect("rotor joint");
        rotor_handle = Some(h);
    } else if build == Build::Composite {
        // A lone body is no multibody: a massless, inertialess point welded
        // on makes the composite a one-link multibody root and adds nothing
        // to M, f or the augmented terms (all scale with its mass).
        let h = e.add_body(0.0, Vector::ZERO, Matrix::ZERO);
        e.attach(root, h, FixedJointBuilder::new()).expect("point");
    }
    e.remove_joint_damping();
    for (_, rb) in e.sets.bodies.iter_mut() {
        rb.enable_gyroscopic_forces(gyro);
    }
    if build == Build::Rigid {
        e.sets.bodies[root].set_angvel(omega, true);
    } else {
        let mbs = &mut e.sets.multibody_joints;
        let link = *mbs.rigid_body_link(root).expect("root link");
        let spin_index = rotor_handle.map(|h| {
            let l = mbs.rigid_body_link(h).expect("rotor link").id;
            let mb = mbs.get_multibody(link.multibody).expect("multibody");
            mb.link(l).expect("link").assembly_id()
        });
        let mb = mbs.get_multibody_mut(link.multibody).expect("multibody");
        let mut gv = mb.generalized_velocity_mut();
        // The free root's DOFs: linear (its mass centre), then angular, world axes.
        gv[3] = omega.x;
        gv[4] = omega.y;
        gv[5] = omega.z;
        if let Some(i) = spin_index {
            gv[i] = spin;
        }
    }
    let l0 = initial_momentum(rotor_at, spin);
    let steps = (DURATION_S / dt).round() as usize;
    for _ in 0..steps {
        e.step(dt);
    }
    (momentum(&e) - l0, l0)
}

/// L(0) = I_c ω₀ (+ the rotor's relative spin I_spin s ŷ) [N m s].
fn initial_momentum(rotor_at: Option<[f64; 3]>, spin: f64) -> Vector {
    let mut parts = vec![part1(), part2()];
    parts.extend(rotor_at.map(rotor));
    let c = combine(&parts);
    let mut l = m(c.inertia) * v(OMEGA0);
    if let Some(at) = rotor_at {
        l += Vector::Y * (rotor(at).inertia[1][1] * spin);
    }
    l
}

fn na(a: [[f64; 3]; 3]) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| a[i][j])
}

/// The independent prediction for case (a): (dt/2) ∫₀ᵀ ω×(ω×L) dt per unit
/// dt, with ω(t) from an RK4 integration of Euler's equations in body axes
/// (I ω̇ = −ω×Iω, Ṙ = R ω̃) and L = R I ω (constant) [N m s per s of step].
fn predicted_error_per_step() -> Vector3<f64> {
    let i = na(combine(&[part1(), part2()]).inertia);
    let inv = i.try_inverse().expect("inertia");
    let f = |w: &Vector3<f64>| inv * (-w.cross(&(i * w)));
    let mut w = Vector3::from(OMEGA0);
    let mut r = Rotation3::identity();
    let l = i * w;
    let h = REFERENCE_STEP_S;
    let steps = (DURATION_S / h).round() as usize;
    let integrand = |r: &Rotation3<f64>, w: &Vector3<f64>| {
        let ww = r * w;
        ww.cross(&ww.cross(&l))
    };
    let mut sum = integrand(&r, &w) * 0.5;
    for k in 0..steps {
        let k1 = f(&w);
        let k2 = f(&(w + k1 * (h / 2.0)));
        let k3 = f(&(w + k2 * (h / 2.0)));
        let k4 = f(&(w + k3 * h));
        // Body rates: the rotation advances by the step's mean rate (second
        // order is plenty for a reference 100× finer than the runs).
        let w_mid = w + k1 * (h / 2.0);
        w += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        r *= Rotation3::from_scaled_axis(w_mid * h);
        let weight = if k + 1 == steps { 0.5 } else { 1.0 };
        sum += integrand(&r, &w) * weight;
    }
    sum * (h / 2.0)
}

/// rapier's step for one link written out by hand: (I_w + dt(ω̃I_w − (I_wω)~)) Δω
/// = −dt ω×I_wω (with plain I_w when not `implicit`), then R⁺ = exp(dt ω⁺) R.
/// Returns ΔL after `DURATION_S` [N m s].
fn hand_scheme(implicit: bool, dt: f64) -> Vector3<f64> {
    let i = na(combine(&[part1(), part2()]).inertia);
    let mut w = Vector3::from(OMEGA0);
    let mut r = Rotation3::identity();
    let l0 = i * w;
    let steps = (DURATION_S / dt).round() as usize;
    for _ in 0..steps {
        let iw: Matrix3<f64> = r.matrix() * i * r.matrix().transpose();
        let f = -w.cross(&(iw * w));
        let a = if implicit {
            iw + (w.cross_matrix() * iw - (iw * w).cross_matrix()) * dt
        } else {
            iw
        };
        w += a.lu().solve(&(f * dt)).expect("solve");
        r = Rotation3::from_scaled_axis(w * dt) * r;
    }
    r.matrix() * i * r.matrix().transpose() * w - l0
}

fn to_na(x: Vector) -> Vector3<f64> {
    Vector3::new(x.x, x.y, x.z)
}

/// |ΔL|/|L(0)| at dt, dt/2, dt/4.
fn ladder(build: Build, rotor_at: Option<[f64; 3]>, gyro: bool) -> [f64; 3] {
    [1.0, 2.0, 4.0].map(|k| {
        let (dl, l0) = run(build, rotor_at, gyro, STEP_S / k);
        dl.length() / l0.length()
    })
}

/// The ladder falls at first order: halving dt halves the error.
fn assert_first_order(name: &str, e: [f64; 3]) {
    for w in e.windows(2) {
        let ratio = w[0] / w[1];
        // The O(dt²) remainder is up to 7 % at 1 ms with the 60 rad/s rotor.
        assert!((ratio - 2.0).abs() < 0.2, "{name}: dt/2 ratio {ratio}");
    }
}

/// Reference: the step written out by hand from rapier's source (linearly
/// implicit Euler of Euler's equations with the exact gyroscopic Jacobian,
/// rotation by exp(dt ω⁺)) and, independently, the leading error
/// (dt/2) ∫ ω×(ω×L) dt on an RK4 reference motion. Bug caught: a composite
/// whose principal frame reaches rapier turned (the tensor transposed or
/// rotated the wrong way: a different, non-vanishing error), a change of
/// rapier's scheme, or momentum read from a link's stale `RigidBody` velocity
/// (an O(dt) offset 1.8× the scheme's own error here).
#[test]
fn composite_body_is_rapiers_linearly_implicit_euler() {
    let pred = predicted_error_per_step();
    let mut last = f64::INFINITY;
    for k in [1.0, 2.0, 4.0] {
        let dt = STEP_S / k;
        let (dl, l0) = run(Build::Composite, None, true, dt);
        let hand = hand_scheme(true, dt);
        let explicit = hand_scheme(false, dt);
        let vs_hand = (to_na(dl) - hand).norm() / hand.norm();
        let vs_pred = (to_na(dl) - pred * dt).norm() / (pred * dt).norm();
        println!(
            "dt {dt:.2e} s: |ΔL|/|L| rapier {:.4e}, by hand {:.4e} (explicit gyroscopic term: {:.4e}); \
             rapier vs hand {vs_hand:.1e}, vs (dt/2)∫ω×(ω×L) {vs_pred:.2e}",
            dl.length() / l0.length(),
            hand.norm() / l0.length(),
            explicit.norm() / l0.length(),
        );
        assert!(
            vs_hand < 1e-9,
            "rapier's composite step is not the hand-written scheme: {vs_hand:e}"
        );
        // The prediction is the leading term: the remainder is O(dt) of it.
        assert!(
            vs_pred < 4.0 * dt / STEP_S * 1e-3,
            "vs prediction {vs_pred:e}"
        );
        assert!(vs_pred < last, "the prediction does not close in");
        last = vs_pred;
    }
}

/// Reference: the composite case above (a rigid weld changes no physics,
/// and rapier's augmented matrix is the exact Jacobian for a welded pair
/// too: linearly implicit Euler is invariant under the change of reference
/// point). Bug caught: a combined inertia (`bodies::combine`) that is not
/// the pair's (parallel-axis term wrong): the runs would part at O(1).
/// Also: rapier's per-body gyroscopic switch does nothing to a multibody
/// link (its ω×Iω is always in `Multibody::update_acceleration`), while a
/// plain rigid body without it keeps ω fixed and loses L at O(1).
#[test]
fn welded_pair_without_a_spinning_child_matches_the_composite() {
    let composite = ladder(Build::Composite, None, true);
    let welded = ladder(Build::Welded, None, true);
    println!("no rotor: composite {composite:?}, welded {welded:?}");
    for (c, w) in composite.iter().zip(&welded) {
        assert!((c / w - 1.0).abs() < 1e-6, "composite {c:e} welded {w:e}");
    }
    assert_first_order("composite", composite);
    assert_eq!(ladder(Build::Composite, None, false), composite);
    assert_eq!(ladder(Build::Welded, None, false), welded);
    let rigid_on = ladder(Build::Rigid, None, true);
    let rigid_off = ladder(Build::Rigid, None, false);
    println!("plain rigid body: gyroscopic on {rigid_on:?}, off {rigid_off:?}");
    assert!(
        rigid_off[2] > 10.0 * rigid_on[0],
        "the switch works on rigid bodies"
    );
}

/// The cause of the weld's worse momentum (issue 23). With a spinning child
/// (a wheel) the coriolis block rapier adds to the augmented matrix uses the
/// child's own angular velocity (spin included) crossed with its joint's
/// offset from the parent's mass centre (`shift02`), where the J̇ term it
/// linearizes has the parent's: the linearization is not the force's
/// Jacobian, by an amount ∝ spin × offset, and the first-order constant
/// grows with it. Merging moves the parent's mass centre (the composite's)
/// away from the axle, so the same rotor costs more. Reference: the same
/// rotor carried by a massless link welded at its centre (offset zero, the
/// physics unchanged) and the rotor at the composite's mass centre; both
/// runs must come back to the no-offset error. Checked against rapier
/// patched at that one term (`parent_rb` for `rb` in the `shift02` Coriolis
/// block, multibody.rs:925 of 0.36.1): composite, welded and massless-axle
/// runs then all give 2.1095e-3 at 1 ms, and this test fails, as it must
/// when rapier changes the term. Bug caught: an error that is not this (the
/// massless axle would not remove it), or the weld built with the wrong
/// parent for the wheel.
#[test]
fn a_spinning_childs_offset_from_its_parents_mass_centre_sets_the_constant() {
    let centre = combine(&[part1(), part2()]).centre;
    let composite = ladder(Build::Composite, Some(ROTOR_AT), true);
    let welded = ladder(Build::Welded, Some(ROTOR_AT), true);
    let axle = ladder(Build::CompositeAxle, Some(ROTOR_AT), true);
    let at_centre = ladder(Build::Composite, Some(centre), true);
    let welded_at_centre = ladder(Build::Welded, Some(centre), true);
    let at_part2 = ladder(Build::Composite, Some(part2().centre), true);
    let welded_at_part2 = ladder(Build::Welded, Some(part2().centre), true);
    println!(
        "rotor at {ROTOR_AT:?}: composite {composite:?}, welded {welded:?}, \
         composite + massless axle link {axle:?}\n\
         rotor at the composite's centre: composite {at_centre:?}, welded {welded_at_centre:?}\n\
         rotor at part 2's centre: composite {at_part2:?}, welded {welded_at_part2:?}"
    );
    for e in [
        composite,
        welded,
        axle,
        at_centre,
        at_part2,
        welded_at_part2,
    ] {
        assert_first_order("rotor", e);
    }
    assert_eq!(ladder(Build::Composite, Some(ROTOR_AT), false), composite);
    // The merge costs: the axle is 0.68 m from the composite's centre, 0.28 m from part 2's.
    assert!(
        composite[0] > 1.8 * welded[0],
        "{composite:?} vs {welded:?}"
    );
    // With no offset at the rotor's joint the excess is gone, whichever body carries it.
    for e in [axle, at_centre, welded_at_part2] {
        assert!(
            e[0] < 1.15 * at_centre[0] && e[0] > at_centre[0] / 1.15,
            "{e:?}"
        );
    }
    assert!(composite[0] > 5.0 * axle[0] && at_part2[0] > 3.0 * welded_at_part2[0]);

    // The excess is the spin's: none without it, and it grows with it,
    // in proportion to the axle's offset normal to the spin axis (0.68 m from
    // the composite's centre, 0.25 m from part 2's: 2.7×).
    let offset = |c: [f64; 3]| (ROTOR_AT[0] - c[0]).hypot(ROTOR_AT[2] - c[2]);
    let lever = offset(centre) / offset(part2().centre);
    let mut excess = Vec::new();
    for spin in SPIN_SCAN {
        let abs = |b: Build| {
            run_spinning(b, Some(ROTOR_AT), spin, true, STEP_S)
                .0
                .length()
        };
        let (c, w, a) = (
            abs(Build::Composite),
            abs(Build::Welded),
            abs(Build::CompositeAxle),
        );
        let ratio = (c - a) / (w - a);
        excess.push(c - a);
        println!(
            "spin {spin} rad/s: |ΔL| composite {c:.4e}, welded {w:.4e}, massless axle {a:.4e} N m s; \
             excess ratio {ratio:.3} (offset ratio {lever:.3})"
        );
        if spin == 0.0 {
            assert!(
                (c / a - 1.0).abs() < 0.1 && (w / a - 1.0).abs() < 0.1,
                "{c} {w} {a}"
            );
        } else {
            assert!(
                (ratio / lever - 1.0).abs() < 0.1,
                "excess ratio {ratio} vs {lever}"
            );
        }
    }
    // Linear in the spin over the scan (15 → 30 rad/s doubles it).
    let doubling = excess[2] / excess[1];
    assert!(
        (doubling - 2.0).abs() < 0.2,
        "excess 30/15 rad/s: {doubling}"
    );
}
