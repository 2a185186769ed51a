//! The mass split against bodies known by hand: the vehicle's two frames are
//! built in the test from known bodies (point masses, a tilted rod, a rod
//! along the steering axis, the wheels and sliders of the file), their tensors
//! written out with a hand-coded parallel-axis formula and the front one
//! expressed in Σ4 by projecting on the caster-rotated axes; `split()` must
//! hand back the known main frame and steering head. Nothing here calls
//! `combine()` or nalgebra.

mod common;

use multibody::bodies::{split, split_welded};
use multibody::layout::Layout;
use vehicle::{Inertia, Vehicle};

type M3 = [[f64; 3]; 3];
type V3 = [f64; 3];

/// Tolerance on inertia entries [kg m²], masses [kg] and positions [m]:
/// round-off of sums of O(10) kg m² terms is ~1e-14.
const TOL: f64 = 1e-9;

/// Tensor of a point mass `m` at offset `d` from the reference point, entry by
/// entry: Ixx = m (dy² + dz²), Ixz = −m dx dz, … (Steiner).
fn point(m: f64, d: V3) -> M3 {
    let [x, y, z] = d;
    [
        [m * (y * y + z * z), -m * x * y, -m * x * z],
        [-m * x * y, m * (x * x + z * z), -m * y * z],
        [-m * x * z, -m * y * z, m * (x * x + y * y)],
    ]
}

/// Solid cylinder of mass `m`, length `len`, radius `r`, axis the unit `u`,
/// about its centre: m r²/2 along u, m (3 r² + len²)/12 across it.
fn rod(m: f64, len: f64, r: f64, u: V3) -> M3 {
    let axial = m * r * r / 2.0;
    let across = m * (3.0 * r * r + len * len) / 12.0;
    let mut t = [[0.0; 3]; 3];
    for (i, row) in t.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            let e = if i == j { across } else { 0.0 };
            *x = e + (axial - across) * u[i] * u[j];
        }
    }
    t
}

fn plus(a: M3, b: M3) -> M3 {
    let mut r = a;
    for (row, brow) in r.iter_mut().zip(b) {
        for (x, y) in row.iter_mut().zip(brow) {
            *x += y;
        }
    }
    r
}

fn minus(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Components of the Σ2 tensor `t` in axes (e0, e1, e2): Tij = eiᵀ t ej.
fn in_axes(t: M3, e: [V3; 3]) -> M3 {
    let mut r = [[0.0; 3]; 3];
    for (row, ei) in r.iter_mut().zip(e) {
        for (x, ej) in row.iter_mut().zip(e) {
            let tj = [dot(t[0], ej), dot(t[1], ej), dot(t[2], ej)];
            *x = dot(ei, tj);
        }
    }
    r
}

/// The Σ4 axes in Σ2 components: Σ2 turned by the caster ε about y, so z4
/// runs down the steering axis (sin ε, 0, cos ε) and x4 is (cos ε, 0, −sin ε).
fn sigma4(caster: f64) -> [V3; 3] {
    let (s, c) = caster.sin_cos();
    [[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]]
}

fn inertia(t: M3) -> Inertia {
    assert!(
        t[0][1].abs() < 1e-15 && t[1][2].abs() < 1e-15,
        "plane bodies"
    );
    Inertia {
        xx: t[0][0],
        yy: t[1][1],
        zz: t[2][2],
        xy: 0.0,
        xz: t[0][2],
        yz: 0.0,
    }
}

fn max_diff(a: M3, b: M3) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// A body: mass [kg], centre relative to A in Σ2 [m], inertia about it in Σ2 [kg m²].
struct Body {
    mass: f64,
    centre: V3,
    inertia: M3,
}

/// The sum of `bodies` about the point `about`, components in `axes`.
fn about(bodies: &[&Body], about: V3, axes: [V3; 3]) -> M3 {
    let mut t = [[0.0; 3]; 3];
    for b in bodies {
        let d = minus(b.centre, about);
        let d_axes = [dot(d, axes[0]), dot(d, axes[1]), dot(d, axes[2])];
        t = plus(t, plus(in_axes(b.inertia, axes), point(b.mass, d_axes)));
    }
    t
}

/// The main frame built by hand: a rod tilted 0.4 rad nose-down in the x–z
/// plane and two point masses placed symmetrically about its centre, which is
/// put where the rear frame's mass centre requires.
fn main_frame(mass: f64, centre: V3) -> Body {
    let q = [0.25, 0.0, -0.1];
    let m_point = 0.2 * mass;
    let tilt: f64 = 0.4;
    let u = [tilt.cos(), 0.0, tilt.sin()];
    let mut t = rod(mass - 2.0 * m_point, 0.8, 0.1, u);
    t = plus(t, point(m_point, q));
    t = plus(t, point(m_point, [-q[0], -q[1], -q[2]]));
    Body {
        mass,
        centre,
        inertia: t,
    }
}

/// The centre that puts the mass centre of `mass` together with `parts` at `target`.
fn centre_for(target: V3, total: f64, parts: &[&Body]) -> (f64, V3) {
    let mass = total - parts.iter().map(|p| p.mass).sum::<f64>();
    let mut c = [0.0; 3];
    for (k, ck) in c.iter_mut().enumerate() {
        let taken: f64 = parts.iter().map(|p| p.mass * p.centre[k]).sum();
        *ck = (total * target[k] - taken) / mass;
    }
    (mass, c)
}

fn assert_body(what: &str, got: &multibody::bodies::Part, want: &Body) {
    assert!((got.mass - want.mass).abs() < TOL, "{what} mass");
    let d = minus(got.centre, want.centre);
    assert!(dot(d, d).sqrt() < TOL, "{what} centre {:?}", got.centre);
    let e = max_diff(got.inertia, want.inertia);
    println!("{what}: inertia off by {e:.2e} kg m²");
    assert!(e < TOL, "{what} inertia off by {e:e}: {:?}", got.inertia);
}

/// Reference: a rear frame and a front frame assembled in the test from known
/// bodies (Steiner's theorem written out entry by entry, the front tensor
/// projected on the Σ4 axes of the caster). `split()` must recover the known
/// main frame (alone, and with the rider welded in) and the known steering
/// head, with no correction. Catches a wrong sign or offset in the
/// parallel-axis term (the remainders' inertias change by m d² ~ 1 kg m²), a
/// missing or reversed rotation of the front tensor or of the sliders' tensor
/// (the steering-axis rod's 0.3 kg m² anisotropy turns the wrong way), and a
/// wrong remainder mass centre.
#[test]
fn split_recovers_bodies_known_by_hand() {
    let mut v: Vehicle = common::vehicle();
    let spec0 = v.multibody.clone().unwrap();
    for own in [true, false] {
        let mut spec = spec0.clone();
        spec.rider.own_body = own;
        let layout = Layout::new(&v, &spec, [170e3, 150e3]);
        let caster = v.geometry.caster;

        // Front: steering head = a rod along the steering axis.
        let wf = &v.wheels.front;
        let front_wheel = Body {
            mass: wf.mass,
            centre: layout.front_axle,
            inertia: [
                [wf.diametral_inertia, 0.0, 0.0],
                [0.0, wf.spin_inertia, 0.0],
                [0.0, 0.0, wf.diametral_inertia],
            ],
        };
        let s4 = sigma4(caster);
        // The sliders' tensor is given in Σ4: back to Σ2 as Σ e_i S_ij e_jᵀ.
        let sl = spec.fork.slider_inertia.matrix();
        let mut sl2 = [[0.0; 3]; 3];
        for (ei, sl_row) in s4.iter().zip(sl) {
            for (ej, sij) in s4.iter().zip(sl_row) {
                for (row, eia) in sl2.iter_mut().zip(ei) {
                    for (x, ejb) in row.iter_mut().zip(ej) {
                        *x += eia * sij * ejb;
                    }
                }
            }
        }
        let sliders = Body {
            mass: spec.fork.slider_mass,
            centre: layout.slider_centre,
            inertia: sl2,
        };
        let (m_head, c_head) = centre_for(layout.gf, v.front_frame.mass, &[&front_wheel, &sliders]);
        let head = Body {
            mass: m_head,
            centre: c_head,
            inertia: rod(m_head, 0.9, 0.05, s4[2]),
        };
        let front_s4 = about(&[&head, &sliders, &front_wheel], layout.gf, s4);
        v.front_frame.inertia = inertia(front_s4);

        // Rear: main frame by hand, plus the file's rider, swingarm, wheel, flywheel.
        let wr = &v.wheels.rear;
        let rear_wheel = Body {
            mass: wr.mass,
            centre: layout.rear_axle,
            inertia: [
                [wr.diametral_inertia, 0.0, 0.0],
                [0.0, wr.spin_inertia, 0.0],
                [0.0, 0.0, wr.diametral_inertia],
            ],
        };
        let swingarm = Body {
            mass: spec.swingarm.mass,
            centre: layout.swingarm_centre,
            inertia: spec.swingarm.inertia.matrix(),
        };
        let rider = Body {
            mass: spec.rider.mass,
            centre: layout.rider_centre,
            inertia: spec.rider.inertia.matrix(),
        };
        let j = v.flywheels.rear.inertia;
        let flywheel = Body {
            mass: 0.0,
            centre: layout.gr,
            inertia: [[j / 2.0, 0.0, 0.0], [0.0, j, 0.0], [0.0, 0.0, j / 2.0]],
        };
        let (m_main, c_main) = centre_for(
            layout.gr,
            v.rear_frame.mass,
            &[&rider, &swingarm, &rear_wheel],
        );
        let main = main_frame(m_main, c_main);
        let e2 = sigma4(0.0);
        let rear = about(
            &[&main, &rider, &swingarm, &rear_wheel, &flywheel],
            layout.gr,
            e2,
        );
        v.rear_frame.inertia = inertia(rear);

        let s = split(&v, &spec, &layout).expect("split");
        assert_body("steering head", &s.steering_head, &head);
        if own {
            assert_body("main frame", &s.main_frame, &main);
        } else {
            // Main frame with the rider welded in, about their joint centre.
            let mass = main.mass + rider.mass;
            let mut centre = [0.0; 3];
            for (k, c) in centre.iter_mut().enumerate() {
                *c = (main.mass * main.centre[k] + rider.mass * rider.centre[k]) / mass;
            }
            let welded = Body {
                mass,
                centre,
                inertia: about(&[&main, &rider], centre, e2),
            };
            assert_body("main frame with rider", &s.main_frame, &welded);
        }
        let zero = [[0.0; 3]; 3];
        assert!(max_diff(s.front_excess, zero) == 0.0, "front corrected");
        assert!(max_diff(s.rear_excess, zero) == 0.0, "rear corrected");

        // Welded (suspension locked): the sliders inside the steering head,
        // the swingarm inside the main frame (and the rider unless its own).
        let w = split_welded(&v, &spec, &layout).expect("welded split");
        assert!(w.welded && !s.welded);
        assert_body(
            "welded steering head",
            &w.steering_head,
            &weld(&[&head, &sliders]),
        );
        let main_welded = if own {
            weld(&[&main, &swingarm])
        } else {
            weld(&[&main, &rider, &swingarm])
        };
        assert_body("welded main frame", &w.main_frame, &main_welded);
        assert!(
            max_diff(w.front_excess, zero) == 0.0,
            "welded front corrected"
        );
        assert!(
            max_diff(w.rear_excess, zero) == 0.0,
            "welded rear corrected"
        );
        assert_eq!(w.front_parts().len(), 2, "steering head and wheel");
        assert_eq!(w.rear_parts().len(), s.rear_parts().len() - 1);
    }
}

/// The rigid union of `bodies`: total mass, mass centre, inertia about it (Σ2).
fn weld(bodies: &[&Body]) -> Body {
    let mass: f64 = bodies.iter().map(|b| b.mass).sum();
    let mut centre = [0.0; 3];
    for (k, c) in centre.iter_mut().enumerate() {
        *c = bodies.iter().map(|b| b.mass * b.centre[k]).sum::<f64>() / mass;
    }
    Body {
        mass,
        centre,
        inertia: about(bodies, centre, sigma4(0.0)),
    }
}

/// Reference: the bodies of the rigid union, counted. With the locked parts
/// welded (`Config::weld_locked_parts`) the swingarm and the sliders are no
/// links of their own (issue 23: two links fewer per step), and every
/// engine body still carries its part. Bug caught: welded parts left as
/// links (the same count as the free machine), or a weld asked of a free
/// suspension taken silently.
#[test]
fn the_welded_machine_has_two_bodies_fewer() {
    let free = common::machine(&multibody::Config::default());
    let locked = common::machine(&multibody::Config {
        weld_locked_parts: true,
        ..multibody::Config::equivalent()
    });
    let unwelded = common::machine(&multibody::Config::equivalent());
    assert_eq!(
        unwelded.engine_mass_errors().len(),
        free.engine_mass_errors().len(),
        "the equivalent machine keeps its 7 links unless asked"
    );
    let refused = multibody::Machine::new(
        &common::vehicle(),
        &multibody::Config {
            weld_locked_parts: true,
            ..multibody::Config::default()
        },
    );
    assert!(
        matches!(&refused, Err(multibody::BuildError::Config { field, .. }) if field == "weld_locked_parts"),
        "a weld of a free suspension is refused by name"
    );
    let (nf, nl) = (
        free.engine_mass_errors().len(),
        locked.engine_mass_errors().len(),
    );
    assert_eq!(nl + 2, nf, "free {nf} bodies, locked {nl}");
    for (mass_err, inertia_err) in locked.engine_mass_errors() {
        assert!(
            mass_err < 1e-9 && inertia_err < 1e-9,
            "{mass_err:e} {inertia_err:e}"
        );
    }
    let mass = |m: &multibody::Machine| {
        m.split()
            .rear_parts()
            .iter()
            .chain(&m.split().front_parts())
            .map(|p| p.mass)
            .sum::<f64>()
    };
    assert!(
        (mass(&free) - mass(&locked)).abs() < TOL,
        "the same total mass"
    );
}

/// Reference: rapier's own mass properties of the built bodies. Catches the
/// engine bodies not carrying the split (wrong collider density, lost
/// inertia) to 1e-9.
#[test]
fn the_engine_bodies_carry_the_split() {
    let m = common::machine(&multibody::Config::default());
    for (mass_err, inertia_err) in m.engine_mass_errors() {
        assert!(
            mass_err < 1e-9 && inertia_err < 1e-9,
            "{mass_err:e} {inertia_err:e}"
        );
    }
}
