//! The multibody's bodies recombine into the vehicle file's two frames.

mod common;

use multibody::bodies::{Part, combine, front_frame, rear_frame, split};
use multibody::layout::Layout;
use multibody::linalg::{madd, max_abs_diff};

fn check(p: &Part, want: &Part, excess: [[f64; 3]; 3], what: &str) {
    assert!(
        (p.mass - want.mass).abs() < 1e-9,
        "{what} mass {} vs {}",
        p.mass,
        want.mass
    );
    assert!(common::dist(p.centre, want.centre) < 1e-9, "{what} centre");
    let d = max_abs_diff(p.inertia, madd(want.inertia, excess));
    assert!(d < 1e-9, "{what} inertia off by {d:e}");
}

#[test]
fn bodies_recombine_into_the_vehicle_frames() {
    let v = common::vehicle();
    let spec = v.multibody.clone().unwrap();
    for own in [false, true] {
        let mut spec = spec.clone();
        spec.rider.own_body = own;
        let layout = Layout::new(&v, &spec, [170e3, 150e3]);
        let s = split(&v, &spec, &layout).unwrap();
        let rear = combine(&s.rear_parts());
        let front = combine(&s.front_parts());
        check(&rear, &rear_frame(&v, &layout), s.rear_excess, "rear frame");
        check(
            &front,
            &front_frame(&v, &layout),
            s.front_excess,
            "front frame",
        );
        // Totals: mass and the whole machine's mass centre.
        let all: Vec<Part> = s.rear_parts().into_iter().chain(s.front_parts()).collect();
        let total = combine(&all);
        assert!((total.mass - v.total_mass()).abs() < 1e-9);
        assert!((-total.centre[2] - v.mass_centre_height()).abs() < 1e-9);
        // The default machine's frames need no correction: the split is exact.
        assert_eq!(max_abs_diff(s.rear_excess, [[0.0; 3]; 3]), 0.0);
        assert_eq!(max_abs_diff(s.front_excess, [[0.0; 3]; 3]), 0.0);
    }
}

#[test]
fn a_consistent_front_frame_is_split_exactly() {
    // With a front frame inertia large enough for its parts, the split is
    // exact: no correction at all.
    let mut v = common::vehicle();
    v.front_frame.inertia.xx = 3.5;
    v.front_frame.inertia.yy = 3.8;
    v.front_frame.inertia.zz = 0.6;
    let spec = v.multibody.clone().unwrap();
    let layout = Layout::new(&v, &spec, [170e3, 150e3]);
    let s = split(&v, &spec, &layout).unwrap();
    assert_eq!(max_abs_diff(s.front_excess, [[0.0; 3]; 3]), 0.0);
    let front = combine(&s.front_parts());
    check(
        &front,
        &front_frame(&v, &layout),
        [[0.0; 3]; 3],
        "front frame",
    );
}

#[test]
fn the_engine_bodies_carry_the_split() {
    // rapier's own mass properties reproduce the split to 1e-9.
    let m = common::machine(&multibody::Config::default());
    for (mass_err, inertia_err) in m.engine_mass_errors() {
        assert!(
            mass_err < 1e-9 && inertia_err < 1e-9,
            "{mass_err:e} {inertia_err:e}"
        );
    }
}
