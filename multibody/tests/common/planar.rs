//! An independent planar model of the machine on its springs (issue 8,
//! items 3 and 5), written from the vehicle file's parts.
//!
//! The sprung body (main frame, rider, steering head, flywheel) in fore-aft
//! x, heave z and pitch θ; the fork sliders and front wheel sliding up the
//! steering axis (compression u_f); the swingarm and rear wheel turning
//! about the pivot (wheel travel u_r = L β); both wheels' absolute spins φ_r,
//! φ_f, the flywheel geared to the rear wheel's spin relative to the
//! swingarm. Its exact planar kinematics give the mass matrix (velocity
//! Jacobians at the equilibrium), its potential (gravity, suspension springs
//! with preload, radial tire springs) gives the stiffness as a Hessian at
//! the equilibrium it solves for itself, so gravity's geometric stiffness is
//! in; dampers and radial tire dampers give C. The tires' longitudinal
//! force is the law's slip stiffness C_κ on a relaxed slip s,
//! σ ṡ + V s = −v_sx, at the undeformed tire's lowest point R below the hub:
//! the wheels do not roll without slip (at the hop frequencies the spin lags
//! the hub). Nothing of rapier or of the machine's force code is used: only
//! the split's parts, the static layout's positions and the file's rates.

use multibody::Machine;
use rapier3d_f64::na::{Complex, DMatrix, DVector};
use vehicle::WheelId;
use vehicle::tire::Slip;

/// Generalized coordinates: x, z, θ, u_f, u_r, φ_r, φ_f.
const NQ: usize = 7;
/// The positional coordinates that carry stiffness: z, θ, u_f, u_r.
const POSITIONS: [usize; 4] = [1, 2, 3, 4];
/// State of the linear model: z, θ, u_f, u_r; the seven rates; the two relaxed slips.
pub const STATES: usize = POSITIONS.len() + NQ + 2;
/// Central-difference step of the Jacobians and the Hessian [m or rad].
const DIFF: f64 = 1e-5;
/// Slip step of the law's slip stiffness, central difference [-].
const SLIP_DIFF: f64 = 1e-6;
/// Newton iterations for the planar model's equilibrium (budget).
const NEWTON: usize = 20;

type Q = [f64; NQ];

/// A body placed by the coordinates: mass, pitch inertia, centre (forward,
/// up) [m] and pitch angle (nose up) [rad].
pub struct Placed {
    mass: f64,
    rear_frame: bool,
    pitch_inertia: f64,
    at: [f64; 2],
    angle: f64,
}

/// A part at its static place: mass [kg], pitch inertia [kg m²], centre (forward, up) [m].
#[derive(Clone, Copy)]
pub struct Piece {
    mass: f64,
    /// Part of the paper's rear frame (main frame, rider, swingarm, rear wheel, flywheel).
    rear_frame: bool,
    pitch_inertia: f64,
    at: [f64; 2],
}

/// The planar model's data, from the vehicle file and the static layout.
pub struct Planar {
    sprung: Vec<Piece>,
    sliders: Piece,
    front_wheel: Piece,
    swingarm: Piece,
    rear_wheel: Piece,
    flywheel: Option<(Piece, f64)>,
    /// Unit vector up the steering axis (forward, up) [-].
    axis_up: [f64; 2],
    /// Pivot (forward, up) [m].
    pivot: [f64; 2],
    /// Rear axle from the pivot, static (forward, up) [m].
    arm: [f64; 2],
    /// Swingarm mass centre's fraction of the arm [-].
    fraction: f64,
    /// Horizontal pivot-to-axle lever L [m].
    lever: f64,
    /// Front axle, static (forward, up) [m].
    front_axle: [f64; 2],
    /// Fork and swingarm: (stiffness [N/m], damping [N s/m], preload [N], sag [m]).
    fork: [f64; 4],
    swing: [f64; 4],
    /// Radial tire stiffness, damping, radius (rear, front) [N/m, N s/m, m].
    tire: [[f64; 3]; 2],
    gravity: f64,
}

fn planar(p: [f64; 3]) -> [f64; 2] {
    [p[0], -p[2]]
}

fn piece(p: &multibody::bodies::Part, rear_frame: bool) -> Piece {
    Piece {
        mass: p.mass,
        rear_frame,
        pitch_inertia: p.inertia[1][1],
        at: planar(p.centre),
    }
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

impl Planar {
    fn of(m: &Machine, v: &vehicle::Vehicle) -> Self {
        let s = m.split();
        let l = m.layout();
        let susp = m.suspensions();
        let spec = v.multibody.as_ref().expect("multibody section");
        let mut sprung = vec![piece(&s.main_frame, true), piece(&s.steering_head, false)];
        if let Some(r) = &s.rider {
            sprung.push(piece(r, true));
        }
        let (se, ce) = l.caster.sin_cos();
        let law = |x: &multibody::suspension::Law| [x.stiffness, x.damping, x.preload, x.sag];
        let tire = |w: WheelId| {
            let t = spec.tires.get(w);
            [t.radial_stiffness, t.radial_damping, v.radius(w)]
        };
        let pivot = planar(l.pivot);
        Planar {
            sprung,
            sliders: piece(&s.sliders, false),
            front_wheel: piece(&s.front_wheel, false),
            swingarm: piece(&s.swingarm, true),
            rear_wheel: piece(&s.rear_wheel, true),
            flywheel: s
                .flywheel
                .as_ref()
                .map(|f| (piece(f, true), v.flywheels.rear.ratio)),
            axis_up: [-se, ce],
            pivot,
            arm: sub(planar(l.rear_axle), pivot),
            fraction: spec.swingarm.mass_centre_fraction,
            lever: susp.lever,
            front_axle: planar(l.front_axle),
            fork: law(&susp.fork),
            swing: law(&susp.swingarm),
            tire: [tire(WheelId::Rear), tire(WheelId::Front)],
            gravity: v.gravity,
        }
    }

    /// Every body placed at `q`, and the hubs (rear, front).
    fn pose(&self, q: &Q) -> (Vec<Placed>, [[f64; 2]; 2]) {
        let [x, z, th, uf, ur, phr, phf] = *q;
        let (s, c) = th.sin_cos();
        let body = |p: [f64; 2]| [x + p[0] * c - p[1] * s, z + p[0] * s + p[1] * c];
        let beta = ur / self.lever;
        let (sb, cb) = beta.sin_cos();
        // Axle up by β: the arm turned clockwise (nose down) about the pivot.
        let arm = [
            self.arm[0] * cb + self.arm[1] * sb,
            -self.arm[0] * sb + self.arm[1] * cb,
        ];
        let up = |p: [f64; 2]| [p[0] + uf * self.axis_up[0], p[1] + uf * self.axis_up[1]];
        let along = |k: f64| [self.pivot[0] + k * arm[0], self.pivot[1] + k * arm[1]];
        let rear_hub = body(along(1.0));
        let front_hub = body(up(self.front_axle));
        let place = |p: &Piece, at: [f64; 2], angle: f64| Placed {
            mass: p.mass,
            rear_frame: p.rear_frame,
            pitch_inertia: p.pitch_inertia,
            at,
            angle,
        };
        let mut out: Vec<Placed> = self
            .sprung
            .iter()
            .map(|p| place(p, body(p.at), th))
            .collect();
        out.push(place(&self.sliders, body(up(self.sliders.at)), th));
        out.push(place(&self.front_wheel, front_hub, phf));
        out.push(place(&self.swingarm, body(along(self.fraction)), th - beta));
        out.push(place(&self.rear_wheel, rear_hub, phr));
        if let Some((f, n)) = &self.flywheel {
            // Geared to the rear wheel's spin relative to the swingarm.
            out.push(place(f, body(f.at), th + n * (phr - (th - beta))));
        }
        (out, [rear_hub, front_hub])
    }

    /// Potential energy: gravity, suspension springs, radial tire springs [J].
    fn potential(&self, q: &Q) -> f64 {
        let (bodies, hubs) = self.pose(q);
        let gravity: f64 = bodies.iter().map(|b| b.mass * self.gravity * b.at[1]).sum();
        let spring = |law: &[f64; 4], u: f64| {
            let x = law[3] + u;
            law[2] * x + 0.5 * law[0] * x * x
        };
        let tires: f64 = (0..2)
            .map(|i| {
                let pen = (self.tire[i][2] - hubs[i][1]).max(0.0);
                0.5 * self.tire[i][0] * pen * pen
            })
            .sum();
        gravity + spring(&self.fork, q[3]) + spring(&self.swing, q[4]) + tires
    }
}

/// Positions and angles of every body, then the hubs, as one vector.
fn features(p: &Planar, q: &Q) -> Vec<f64> {
    let (bodies, hubs) = p.pose(q);
    let mut f: Vec<f64> = bodies
        .iter()
        .flat_map(|b| [b.at[0], b.at[1], b.angle])
        .collect();
    f.extend(hubs.iter().flatten());
    f
}

/// ∂features/∂q by central differences.
fn jacobian_at(p: &Planar, q: &Q) -> DMatrix<f64> {
    let n = features(p, q).len();
    let mut j = DMatrix::zeros(n, NQ);
    for k in 0..NQ {
        let (mut a, mut b) = (*q, *q);
        a[k] += DIFF;
        b[k] -= DIFF;
        let (fa, fb) = (features(p, &a), features(p, &b));
        for i in 0..n {
            j[(i, k)] = (fa[i] - fb[i]) / (2.0 * DIFF);
        }
    }
    j
}

/// ∂V/∂q and ∂²V/∂q² over the positional coordinates, central differences.
fn gradient_hessian(p: &Planar, q: &Q) -> (Vec<f64>, DMatrix<f64>) {
    let n = POSITIONS.len();
    let shifted = |d: &[(usize, f64)]| {
        let mut x = *q;
        for &(k, h) in d {
            x[POSITIONS[k]] += h;
        }
        p.potential(&x)
    };
    let g = (0..n)
        .map(|i| (shifted(&[(i, DIFF)]) - shifted(&[(i, -DIFF)])) / (2.0 * DIFF))
        .collect();
    let mut h = DMatrix::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            let e = |a: f64, b: f64| shifted(&[(i, a * DIFF), (j, b * DIFF)]);
            h[(i, j)] =
                (e(1.0, 1.0) - e(1.0, -1.0) - e(-1.0, 1.0) + e(-1.0, -1.0)) / (4.0 * DIFF * DIFF);
        }
    }
    (g, h)
}

/// The planar model's own static equilibrium, by Newton on ∇V = 0.
fn equilibrium(p: &Planar) -> Q {
    let mut q = [0.0; NQ];
    for _ in 0..NEWTON {
        let (g, h) = gradient_hessian(p, &q);
        let step = h
            .lu()
            .solve(&rapier3d_f64::na::DVector::from_vec(g))
            .expect("stiffness regular");
        for (k, d) in step.iter().enumerate() {
            q[POSITIONS[k]] -= d;
        }
        if step.norm() < 1e-12 {
            return q;
        }
    }
    panic!("planar equilibrium: no convergence in {NEWTON} Newton steps");
}

/// The law's longitudinal slip stiffness ∂X/∂λ at zero slip and `load` [N].
fn slip_stiffness(v: &vehicle::Vehicle, w: WheelId, load: f64) -> f64 {
    let cs = &v
        .multibody
        .as_ref()
        .expect("multibody")
        .tires
        .get(w)
        .combined;
    let x = |lambda: f64| {
        let slip = Slip {
            lambda,
            alpha: 0.0,
            camber: 0.0,
        };
        vehicle::pacmc::pacmc(v.tires.get(w), cs, v.radius(w), load, &slip).x
    };
    (x(SLIP_DIFF) - x(-SLIP_DIFF)) / (2.0 * SLIP_DIFF)
}

/// The mass matrix Σ m (J_xᵀ J_x + J_hᵀ J_h) + I J_θᵀ J_θ over the bodies.
fn mass_matrix(bodies: &[Placed], j: &DMatrix<f64>) -> DMatrix<f64> {
    let row = |i: usize| j.row(i).clone_owned();
    let mut mass = DMatrix::zeros(NQ, NQ);
    for (b, body) in bodies.iter().enumerate() {
        let (jx, jh, ja) = (row(3 * b), row(3 * b + 1), row(3 * b + 2));
        mass += (jx.transpose() * &jx + jh.transpose() * &jh) * body.mass
            + ja.transpose() * &ja * body.pitch_inertia;
    }
    mass
}

/// The damping matrix: fork and swingarm dampers, radial tire dampers on
/// the hubs' vertical velocities (`n_bodies` rows of three precede the hubs).
fn damping(p: &Planar, j: &DMatrix<f64>, n_bodies: usize) -> DMatrix<f64> {
    let mut damp = DMatrix::zeros(NQ, NQ);
    damp[(3, 3)] += p.fork[1];
    damp[(4, 4)] += p.swing[1];
    for w in 0..2 {
        let jz = j.row(3 * n_bodies + 2 * w + 1).clone_owned();
        damp += jz.transpose() * &jz * p.tire[w][1];
    }
    damp
}

/// The planar model linearized at its own equilibrium: the data, the
/// Hessian of the potential over [`POSITIONS`], the Jacobian of the
/// features, the placed bodies and hubs, M and C.
struct AtRest {
    p: Planar,
    hess: DMatrix<f64>,
    j: DMatrix<f64>,
    bodies: Vec<Placed>,
    hubs: [[f64; 2]; 2],
    mass: DMatrix<f64>,
    damp: DMatrix<f64>,
}

impl AtRest {
    fn of(m: &Machine, v: &vehicle::Vehicle) -> Self {
        let p = Planar::of(m, v);
        let q = equilibrium(&p);
        let (_, hess) = gradient_hessian(&p, &q);
        let j = jacobian_at(&p, &q);
        let (bodies, hubs) = p.pose(&q);
        let mass = mass_matrix(&bodies, &j);
        let damp = damping(&p, &j, bodies.len());
        AtRest {
            p,
            hess,
            j,
            bodies,
            hubs,
            mass,
            damp,
        }
    }
}

/// Quarter cars of the planar model: the sprung body held, the tires'
/// longitudinal force off, the spins free (the Schur complement of their
/// block of M); eigenvalues (im ≥ 0) of the (u_f, u_r) system.
pub fn held_hops(m: &Machine, v: &vehicle::Vehicle) -> Vec<Complex<f64>> {
    let AtRest {
        hess, mass, damp, ..
    } = AtRest::of(m, v);
    let (held, spins) = ([3, 4], [5, 6]);
    let block = |x: &DMatrix<f64>, r: [usize; 2], c: [usize; 2]| {
        DMatrix::from_fn(2, 2, |i, j| x[(r[i], c[j])])
    };
    let pick = |x: &DMatrix<f64>| block(x, held, held);
    let spin_inv = block(&mass, spins, spins)
        .try_inverse()
        .expect("spin inertias");
    let reduced = pick(&mass) - block(&mass, held, spins) * spin_inv * block(&mass, spins, held);
    let stiff = DMatrix::from_fn(2, 2, |r, c| hess[(held[r] - 1, held[c] - 1)]);
    let minv = reduced.try_inverse().expect("unsprung masses");
    let mut a = DMatrix::zeros(4, 4);
    a[(0, 2)] = 1.0;
    a[(1, 3)] = 1.0;
    a.view_mut((2, 0), (2, 2)).copy_from(&(-&minv * stiff));
    a.view_mut((2, 2), (2, 2))
        .copy_from(&(-&minv * pick(&damp)));
    a.complex_eigenvalues()
        .iter()
        .filter(|s| s.im >= 0.0)
        .copied()
        .collect()
}

/// The analytic quarter cars (front, rear): mass, stiffness and damping in
/// the suspension coordinate. Front: the sliders and wheel m_u moving up the
/// axis at caster ε, k_f + k_t cos²ε, c_f + c_t cos²ε. Rear: the axle on its
/// arc (rise r over lever L), m = (m_w + f² m_s)(1 + r²/L²) + I_s/L² plus
/// the flywheel J geared n:1 to the free wheel spin I_w (its rate n(φ̇ + β̇)):
/// I_w J n² / ((I_w + J n²) L²); k_s + k_t less the arc's geometric
/// stiffness (the axle's height curves by r/L² in u, under the static tire
/// load less the unsprung weight, F_t − (m_w + f m_s) g); c_s + c_t.
/// Returned as (m, k, c) [kg, N/m, N s/m].
pub fn quarter_cars(m: &Machine, v: &vehicle::Vehicle) -> [[f64; 3]; 2] {
    let AtRest { p, hubs, .. } = AtRest::of(m, v);
    let ce = p.axis_up[1];
    let front = [
        p.sliders.mass + p.front_wheel.mass,
        p.fork[0] + p.tire[1][0] * ce * ce,
        p.fork[1] + p.tire[1][1] * ce * ce,
    ];
    let slope = p.arm[1] / p.lever;
    let f = p.fraction;
    let tire_load = p.tire[0][0] * (p.tire[0][2] - hubs[0][1]);
    let unsprung_weight = (p.rear_wheel.mass + f * p.swingarm.mass) * p.gravity;
    let rise = -p.arm[1];
    let rear = [
        (p.rear_wheel.mass + f * f * p.swingarm.mass) * (1.0 + slope * slope)
            + p.swingarm.pitch_inertia / (p.lever * p.lever)
            + p.flywheel.as_ref().map_or(0.0, |(fw, n)| {
                let (iw, jn) = (p.rear_wheel.pitch_inertia, fw.pitch_inertia * n * n);
                iw * jn / ((iw + jn) * p.lever * p.lever)
            }),
        p.swing[0] + p.tire[0][0] - (tire_load - unsprung_weight) * rise / (p.lever * p.lever),
        p.swing[1] + p.tire[0][1],
    ];
    [front, rear]
}

/// The linear model about straight running: ẏ = A y + B r, y the
/// [`STATES`] (deviations from the equilibrium), r the road under each tire
/// (rear, then front: height [m], its rate [m/s], its slope [-]). The slope
/// tilts the road normal, so the static radial force gains a horizontal
/// component −F_z r′ through the hub: first order in the bump, like the rest.
pub struct Linear {
    /// State matrix A.
    pub a: DMatrix<f64>,
    /// Road input matrix B (columns r_r, ṙ_r, r′_r, r_f, ṙ_f, r′_f).
    pub b: DMatrix<f64>,
    /// Rear-to-front contact distance, the road's delay × speed [m].
    pub wheelbase: f64,
    /// Output row: height of the rear frame's mass centre Gr, as the
    /// machine's `Observation::height` (main frame, rider, swingarm, rear
    /// wheel, flywheel) [m per state unit].
    pub heave: DVector<f64>,
    /// Mass matrix over the coordinates x, z, θ, u_f, u_r, φ_r, φ_f
    /// (rows [`RATES`]..[`SLIPS`] of the state are their rates) [kg, kg m, kg m²].
    pub mass: DMatrix<f64>,
    /// Each tire's tread energy per squared relaxed slip, C_κ σ / 2: the
    /// tread deflection σ s under the force C_κ s stores C_κ σ s² / 2
    /// (rear, front) [J].
    pub tread: [f64; 2],
    /// Velocity of the sprung body's mass centre (main frame, rider,
    /// steering head and flywheel), forward and up, per coordinate rate
    /// (2 × 7, over x, z, θ, u_f, u_r, φ_r, φ_f) [m/s per unit rate].
    pub sprung_centre: DMatrix<f64>,
}

/// First state row of the rates (after the positions z, θ, u_f, u_r).
pub const RATES: usize = POSITIONS.len();
/// First state row of the relaxed slips (rear, front).
pub const SLIPS: usize = RATES + NQ;

impl Linear {
    /// The model of machine `m` (vehicle `v`) at `speed` [m/s].
    pub fn of(m: &Machine, v: &vehicle::Vehicle, speed: f64) -> Self {
        let AtRest {
            p,
            hess,
            j,
            bodies,
            hubs,
            mass,
            damp,
        } = AtRest::of(m, v);
        let row = |i: usize| j.row(i).clone_owned();
        let hub = |w: usize, axis: usize| row(3 * bodies.len() + 2 * w + axis);
        let spec = v.multibody.as_ref().expect("multibody");
        let minv = mass.clone().try_inverse().expect("mass matrix regular");
        let np = POSITIONS.len();
        let (rates, slips) = (np, np + NQ);
        let mut a = DMatrix::zeros(STATES, STATES);
        let mut b = DMatrix::zeros(STATES, 3 * 2);
        let mut tread = [0.0; 2];
        for (w, id) in [(0, WheelId::Rear), (1, WheelId::Front)] {
            let [k, c, radius] = p.tire[w];
            let jz = hub(w, 1);
            let load = k * (radius - hubs[w][1]);
            // The road lifts the tire spring's lower end and tilts its force.
            let jx = hub(w, 0);
            for (col, j, gain) in [
                (3 * w, &jz, k),
                (3 * w + 1, &jz, c),
                (3 * w + 2, &jx, -load),
            ] {
                let f = &minv * j.transpose() * gain;
                b.view_mut((rates, col), (NQ, 1)).copy_from(&f);
            }
            // Tread forward velocity v_sx = J_P q̇ and its relaxed slip.
            let mut jp = jx;
            jp[(0, 5 + w)] += radius;
            let sigma = spec.tires.get(id).relaxation_length_longitudinal;
            let c_kappa = slip_stiffness(v, id, load);
            tread[w] = 0.5 * c_kappa * sigma;
            let f = &minv * jp.transpose() * c_kappa;
            a.view_mut((rates, slips + w), (NQ, 1)).copy_from(&f);
            a[(slips + w, slips + w)] = -speed / sigma;
            for c in 0..NQ {
                a[(slips + w, rates + c)] = -jp[(0, c)] / sigma;
            }
        }
        for (k, &c) in POSITIONS.iter().enumerate() {
            a[(k, rates + c)] = 1.0;
        }
        let mut stiff = DMatrix::zeros(NQ, np);
        for (k, &c) in POSITIONS.iter().enumerate() {
            for l in 0..np {
                stiff[(c, l)] = hess[(k, l)];
            }
        }
        a.view_mut((rates, 0), (NQ, np))
            .copy_from(&(-&minv * stiff));
        a.view_mut((rates, rates), (NQ, NQ))
            .copy_from(&(-&minv * damp));
        let wheelbase = hubs[1][0] - hubs[0][0];
        let mut heave = DVector::zeros(STATES);
        let rear_mass: f64 = bodies.iter().filter(|b| b.rear_frame).map(|b| b.mass).sum();
        for (i, body) in bodies.iter().enumerate().filter(|(_, b)| b.rear_frame) {
            for (k, &c) in POSITIONS.iter().enumerate() {
                heave[k] += body.mass / rear_mass * j[(3 * i + 1, c)];
            }
        }
        // The sprung pieces come first in `bodies`, the flywheel (if any) last.
        let mut sprung: Vec<usize> = (0..p.sprung.len()).collect();
        if p.flywheel.is_some() {
            sprung.push(bodies.len() - 1);
        }
        let sprung_mass: f64 = sprung.iter().map(|&i| bodies[i].mass).sum();
        let sprung_centre = DMatrix::from_fn(2, NQ, |axis, c| {
            sprung
                .iter()
                .map(|&i| bodies[i].mass * j[(3 * i + axis, c)])
                .sum::<f64>()
                / sprung_mass
        });
        Linear {
            a,
            b,
            wheelbase,
            heave,
            mass,
            tread,
            sprung_centre,
        }
    }

    /// Continuous-time eigenvalues (im ≥ 0) faster than `slowest` [1/s].
    pub fn eigenvalues(&self, slowest: f64) -> Vec<Complex<f64>> {
        self.a
            .complex_eigenvalues()
            .iter()
            .filter(|s| s.im >= 0.0 && s.norm() > slowest)
            .copied()
            .collect()
    }

    /// ẏ at state `y` and road input `r`.
    pub fn rate(&self, y: &DVector<f64>, r: &DVector<f64>) -> DVector<f64> {
        &self.a * y + &self.b * r
    }
}
