//! The mass split: the vehicle's two rigid frames cut into the multibody's
//! bodies, with the main frame and the steering head as the remainders so
//! that the totals stay exactly the vehicle's.
//!
//! - Rear frame (Mr, Gr, Ir about Gr in Σ2) = main frame + rider + swingarm +
//!   rear wheel + engine flywheel.
//! - Front frame (Mf, Gf, If about Gf in Σ4) = steering head (with the
//!   stanchions and handlebar) + fork sliders + front wheel.
//!
//! With `Config::weld_locked_parts` (suspension locked) the swingarm and
//! the fork sliders are welded to their frames, and the cut is coarser ([`split_welded`]): the main frame
//! keeps the swingarm and the steering head the sliders, one rigid body
//! each (issue 23), so that a remainder is only what the file's frame does
//! not name, and two links fewer reach rapier.
//!
//! The frames' inertias include their wheel as a rigid body (spin inertia
//! included); the wheels' own inertia is diag(diametral, spin, diametral).
//! The engine flywheel is a massless rotor (inertia diag(J/2, J, J/2), a thin
//! disc) whose rigid part is likewise inside the rear frame's inertia; it is
//! geared to the rear wheel by a joint coupling in [`crate::joints`].
//!
//! A remainder can come out physically impossible when the vehicle's frame
//! inertia is too small for the parts it must contain (the default machine's
//! front frame: an 11 kg wheel 0.31 m below Gf alone exceeds Ifx and Ify).
//! Then the remainder is raised to the nearest valid tensor (principal
//! moments at least [`MIN_PRINCIPAL_INERTIA`], triangle inequality) and the
//! inertia added is reported as that frame's `excess`: the multibody frame
//! is the vehicle's frame plus `excess`, nothing else changes.

use nalgebra::{Matrix3, Vector3};
use vehicle::Vehicle;
use vehicle::multibody_spec::MultibodySpec;

use crate::axes::{M3, V3};
use crate::error::BuildError;
use crate::layout::Layout;

/// The algebra of this module is nalgebra's; the parts keep plain arrays
/// (what the vehicle file and the reports carry). Row-major arrays are the
/// transposes of nalgebra's column arrays.
fn mat(a: M3) -> Matrix3<f64> {
    Matrix3::from(a).transpose()
}

fn rows(m: Matrix3<f64>) -> M3 {
    m.transpose().into()
}

/// Parallel-axis term m (|d|² E − d dᵀ) of a point mass m at offset d [kg m²].
fn parallel_axis(m: f64, d: Vector3<f64>) -> Matrix3<f64> {
    (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * m
}

/// The rotation about y by `angle` (paper Ry, x̂ → (cos, 0, −sin)).
fn rot_y(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// R A Rᵀ: a tensor given in axes whose directions are R's columns, in the reference axes.
fn rotate_tensor(r: Matrix3<f64>, a: M3) -> M3 {
    rows(r * mat(a) * r.transpose())
}

/// diag(x, y, z).
fn diag(x: f64, y: f64, z: f64) -> M3 {
    rows(Matrix3::from_diagonal(&Vector3::new(x, y, z)))
}

/// Smallest principal moment a remainder body is given when the vehicle's
/// frame inertia cannot contain its parts: the smallest a part of the file
/// may have (`vehicle::ranges::PART_INERTIA`), so that a remainder the file
/// could have given as a part (a bicycle's handlebar, 0.006 kg m²) reaches
/// rapier as it is (issue 23: the former 0.01 kg m² raised the benchmark
/// bicycle's steering head by 0.004 kg m²) [kg m²].
pub const MIN_PRINCIPAL_INERTIA: f64 = vehicle::ranges::PART_INERTIA.min;

/// One rigid body's mass properties, paper axes Σ2 at the static configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Part {
    /// Mass [kg].
    pub mass: f64,
    /// Mass centre relative to A, paper axes [m].
    pub centre: V3,
    /// Inertia about the mass centre, paper axes [kg m²].
    pub inertia: M3,
}

/// The multibody's bodies and what was added to make them physical.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Split {
    /// Main frame (remainder of the rear frame; includes the rider unless
    /// the rider is a body of its own, and the swingarm when `welded`).
    pub main_frame: Part,
    /// The rider, when a body of its own.
    pub rider: Option<Part>,
    /// Swingarm.
    pub swingarm: Part,
    /// Rear wheel.
    pub rear_wheel: Part,
    /// Engine flywheel rotor (massless), geared to the rear wheel.
    pub flywheel: Option<Part>,
    /// Steering head with stanchions and handlebar (remainder of the front
    /// frame; includes the sliders when `welded`).
    pub steering_head: Part,
    /// Fork sliders (unsprung).
    pub sliders: Part,
    /// Front wheel.
    pub front_wheel: Part,
    /// Inertia added to the rear frame to make its remainder physical [kg m²].
    pub rear_excess: M3,
    /// Inertia added to the front frame to make its remainder physical [kg m²].
    pub front_excess: M3,
    /// The swingarm is inside `main_frame` and the sliders inside
    /// `steering_head` (`Config::weld_locked_parts`: [`split_welded`]); `swingarm` and
    /// `sliders` are then the file's parts, not bodies of their own.
    pub welded: bool,
}

/// Mass, mass centre and inertia about that centre of a set of parts.
pub fn combine(parts: &[Part]) -> Part {
    let mass: f64 = parts.iter().map(|p| p.mass).sum();
    let mut moment = Vector3::zeros();
    for p in parts {
        moment += Vector3::from(p.centre) * p.mass;
    }
    let centre = moment * (1.0 / mass);
    let mut inertia = Matrix3::zeros();
    for p in parts {
        inertia += mat(p.inertia) + parallel_axis(p.mass, Vector3::from(p.centre) - centre);
    }
    Part {
        mass,
        centre: centre.into(),
        inertia: rows(inertia),
    }
}

/// The remainder of `total` once `parts` are taken out, and the inertia that
/// had to be added to make it a physical body.
fn remainder(total: Part, parts: &[Part], body: &str) -> Result<(Part, M3), BuildError> {
    let taken: f64 = parts.iter().map(|p| p.mass).sum();
    let mass = total.mass - taken;
    if mass <= 0.0 {
        return Err(BuildError::Split {
            body: body.to_string(),
            detail: format!("its parts weigh {taken} kg, the frame {} kg", total.mass),
        });
    }
    let total_centre = Vector3::from(total.centre);
    let mut moment = total_centre * total.mass;
    for p in parts {
        moment -= Vector3::from(p.centre) * p.mass;
    }
    let centre = moment * (1.0 / mass);
    let mut inertia = mat(total.inertia);
    for p in parts {
        inertia -= mat(p.inertia) + parallel_axis(p.mass, Vector3::from(p.centre) - total_centre);
    }
    inertia -= parallel_axis(mass, centre - total_centre);
    let valid = make_physical(inertia);
    let excess = valid - inertia;
    Ok((
        Part {
            mass,
            centre: centre.into(),
            inertia: rows(valid),
        },
        rows(excess),
    ))
}

/// The nearest physical inertia tensor above `m`: principal moments raised to
/// at least [`MIN_PRINCIPAL_INERTIA`] and to the triangle inequality.
fn make_physical(m: Matrix3<f64>) -> Matrix3<f64> {
    use rapier3d_f64::math::{MatExt, Matrix, Vector};
    // glam's columns are the tensor's rows (as the row-major arrays were
    // read before): the same bits reach the eigensolver.
    let row = |i: usize| Vector::new(m[(i, 0)], m[(i, 1)], m[(i, 2)]);
    let eig = Matrix::from_cols(row(0), row(1), row(2)).symmetric_eigen();
    let mut p = eig.eigenvalues.to_array();
    let valid = |p: &[f64; 3]| {
        p.iter().all(|&x| x >= MIN_PRINCIPAL_INERTIA)
            && p[0] + p[1] >= p[2]
            && p[1] + p[2] >= p[0]
            && p[0] + p[2] >= p[1]
    };
    if valid(&p) {
        return m;
    }
    for x in &mut p {
        *x = x.max(MIN_PRINCIPAL_INERTIA);
    }
    // Raise the two smaller moments equally until they sum to the largest.
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]));
    let gap = p[order[2]] - p[order[0]] - p[order[1]];
    if gap > 0.0 {
        p[order[0]] += gap / 2.0;
        p[order[1]] += gap / 2.0;
    }
    let v = eig.eigenvectors;
    let mut r = Matrix3::zeros();
    for (k, col) in [v.x_axis, v.y_axis, v.z_axis].iter().enumerate() {
        let c = Vector3::from(col.to_array());
        r += c * c.transpose() * p[k];
    }
    r
}

/// The rear frame of the vehicle file as a [`Part`] (paper axes).
pub fn rear_frame(v: &Vehicle, layout: &Layout) -> Part {
    Part {
        mass: v.rear_frame.mass,
        centre: layout.gr,
        inertia: v.rear_frame.inertia.matrix(),
    }
}

/// The front frame of the vehicle file as a [`Part`], its Σ4 tensor turned
/// into Σ2 axes (upright, straight: Σ4 = Σ2 rotated by ε about y).
pub fn front_frame(v: &Vehicle, layout: &Layout) -> Part {
    Part {
        mass: v.front_frame.mass,
        centre: layout.gf,
        inertia: rotate_tensor(rot_y(layout.caster), v.front_frame.inertia.matrix()),
    }
}

/// Cut the vehicle's frames into the multibody's bodies (suspension free:
/// the swingarm and the sliders bodies of their own).
pub fn split(v: &Vehicle, spec: &MultibodySpec, layout: &Layout) -> Result<Split, BuildError> {
    split_with(v, spec, layout, false)
}

/// Cut the vehicle's frames for a locked suspension: the swingarm welded
/// into the main frame and the sliders into the steering head, so each
/// remainder is the frame less its wheel (and flywheel, and rider when a
/// body of its own) only.
pub fn split_welded(
    v: &Vehicle,
    spec: &MultibodySpec,
    layout: &Layout,
) -> Result<Split, BuildError> {
    split_with(v, spec, layout, true)
}

fn split_with(
    v: &Vehicle,
    spec: &MultibodySpec,
    layout: &Layout,
    welded: bool,
) -> Result<Split, BuildError> {
    let rider = Part {
        mass: spec.rider.mass,
        centre: layout.rider_centre,
        inertia: spec.rider.inertia.matrix(),
    };
    let swingarm = Part {
        mass: spec.swingarm.mass,
        centre: layout.swingarm_centre,
        inertia: spec.swingarm.inertia.matrix(),
    };
    let wr = &v.wheels.rear;
    let rear_wheel = Part {
        mass: wr.mass,
        centre: layout.rear_axle,
        inertia: diag(wr.diametral_inertia, wr.spin_inertia, wr.diametral_inertia),
    };
    let fw = &v.flywheels.rear;
    let flywheel = (fw.inertia > 0.0 && fw.ratio != 0.0).then_some(Part {
        mass: 0.0,
        centre: layout.gr,
        inertia: diag(fw.inertia / 2.0, fw.inertia, fw.inertia / 2.0),
    });
    let rider_own = spec.rider.own_body;
    // In the order the free cut has always taken them (the same bits).
    let mut taken: Vec<Part> = Vec::new();
    taken.extend(rider_own.then_some(rider));
    taken.extend((!welded).then_some(swingarm));
    taken.push(rear_wheel);
    taken.extend(flywheel);
    let (main_frame, rear_excess) = remainder(rear_frame(v, layout), &taken, "main frame")?;

    let wf = &v.wheels.front;
    let front_wheel = Part {
        mass: wf.mass,
        centre: layout.front_axle,
        inertia: diag(wf.diametral_inertia, wf.spin_inertia, wf.diametral_inertia),
    };
    let sliders = Part {
        mass: spec.fork.slider_mass,
        centre: layout.slider_centre,
        inertia: rotate_tensor(rot_y(layout.caster), spec.fork.slider_inertia.matrix()),
    };
    let front_taken: &[Part] = if welded {
        &[front_wheel]
    } else {
        &[sliders, front_wheel]
    };
    let (steering_head, front_excess) =
        remainder(front_frame(v, layout), front_taken, "steering head")?;
    Ok(Split {
        main_frame,
        rider: rider_own.then_some(rider),
        swingarm,
        rear_wheel,
        flywheel,
        steering_head,
        sliders,
        front_wheel,
        rear_excess,
        front_excess,
        welded,
    })
}

/// Principal moments, ascending, of a symmetric tensor [kg m²].
fn principal(m: &M3) -> [f64; 3] {
    vehicle::Inertia {
        xx: m[0][0],
        yy: m[1][1],
        zz: m[2][2],
        xy: m[0][1],
        xz: m[0][2],
        yz: m[1][2],
    }
    .principal_moments()
}

impl Split {
    /// The adjustments the split made to the user's data, one sentence each
    /// with the amounts: a remainder body's principal moments raised to
    /// [`MIN_PRINCIPAL_INERTIA`] or the triangle inequality. Empty when the
    /// frames contain their parts as given.
    pub fn warnings(&self) -> Vec<String> {
        let f = vehicle::fmt_value;
        [
            ("main frame", "rear_frame", &self.main_frame, &self.rear_excess),
            (
                "steering head",
                "front_frame",
                &self.steering_head,
                &self.front_excess,
            ),
        ]
        .into_iter()
        .filter(|(.., excess)| excess.iter().flatten().any(|&x| x != 0.0))
        .map(|(body, frame, part, excess)| {
            let after = principal(&part.inertia);
            let before = principal(&rows(mat(part.inertia) - mat(*excess)));
            let trace: f64 = (0..3).map(|i| excess[i][i]).sum();
            format!(
                "multibody: the {body}'s principal moments ({}, {}, {}) kg m² were raised to ({}, {}, {}) kg m² \
                 (at least {} kg m², triangle inequality): `{frame}.inertia` is too small for the parts it \
                 contains; the multibody {frame} has {} kg m² more inertia (trace) than the file",
                f(before[0]),
                f(before[1]),
                f(before[2]),
                f(after[0]),
                f(after[1]),
                f(after[2]),
                f(MIN_PRINCIPAL_INERTIA),
                f(trace),
            )
        })
        .collect()
    }

    /// The bodies that make up the rear frame.
    pub fn rear_parts(&self) -> Vec<Part> {
        let mut p = vec![self.main_frame];
        p.extend((!self.welded).then_some(self.swingarm));
        p.push(self.rear_wheel);
        p.extend(self.rider);
        p.extend(self.flywheel);
        p
    }
    /// The bodies that make up the front frame.
    pub fn front_parts(&self) -> Vec<Part> {
        let mut p = vec![self.steering_head];
        p.extend((!self.welded).then_some(self.sliders));
        p.push(self.front_wheel);
        p
    }
}

/// Refuse a split whose body tensors have no principal frame within the
/// solver budgets (a frame mass or `geometry.e` of 1e30 used to hang here).
pub(crate) fn check_principal_frames(split: &Split) -> Result<(), crate::error::BuildError> {
    let named = [
        ("main frame", Some(&split.main_frame)),
        ("rider", split.rider.as_ref()),
        ("swingarm", (!split.welded).then_some(&split.swingarm)),
        ("rear wheel", Some(&split.rear_wheel)),
        ("flywheel", split.flywheel.as_ref()),
        ("steering head", Some(&split.steering_head)),
        ("fork sliders", (!split.welded).then_some(&split.sliders)),
        ("front wheel", Some(&split.front_wheel)),
    ];
    for (body, part) in named {
        let Some(p) = part else { continue };
        crate::engine::principal_frame(p.mass, crate::axes::tensor_to_engine(p.inertia)).map_err(
            |e| crate::error::BuildError::Split {
                body: body.to_string(),
                detail: format!("principal frame: {e}"),
            },
        )?;
    }
    Ok(())
}
