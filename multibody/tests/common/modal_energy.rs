//! A reference labelling of the planar model's modes by where their energy
//! sits, written without the machine's naming rules
//! (`multibody::modes::naming`).
//!
//! For an eigenvector y of the planar model's A (state: z, θ, u_f, u_r; the
//! rates of x, z, θ, u_f, u_r, φ_r, φ_f; the relaxed slips s_r, s_f), the
//! kinetic energy T = ½ q̇ᴴ M q̇ is split over the coordinates by the
//! co-energy of each, T_k = ½ Re(q̇_k* (M q̇)_k), which sums to T exactly: a
//! coordinate's share is its rate times the momentum conjugate to it. The
//! tread of each tire stores C_κ σ |s|² / 2 ([`super::planar::Linear`]'s
//! `tread`). The springs' potential energy is left out on purpose: a
//! suspension spring joins the sprung body to an unsprung one, so its
//! energy names neither (in bounce it is the suspension that deflects while
//! the sprung body moves); the kinetic energy says which mass moves, and the
//! tread energy is the only store of the first-order slip states.
//!
//! Groups: surge (x), heave (z), pitch (θ), front travel (u_f), rear travel
//! (u_r), wheel spin (φ_r, φ_f) and tread (s_r, s_f). The mode is named by
//! the group holding the largest share:
//! heave → bounce, pitch → pitch, a travel → wheel hop (oscillatory) or
//! suspension (real), surge → longitudinal, spin or tread → relaxation when
//! oscillatory with the treads holding at least [`TREAD_LAG`] of it (the
//! wheels' spin inertia against the treads' longitudinal compliance exists
//! only with the tire lag) and, otherwise, wheel spin if the spin holds
//! more than the tread, relaxation if not.

use multibody::modes::Mode;
use rapier3d_f64::na::{Complex, DMatrix, DVector};

use super::planar::{Linear, RATES, SLIPS, STATES};

/// Imaginary parts above this make a mode oscillatory [rad/s] (the planar
/// model's real eigenvalues come out with |Im λ| ≈ 1e-13).
pub const OSCILLATORY_IM: f64 = 1e-6;
/// An oscillation the wheels lead is their spin against the treads' compliance
/// (relaxation) when the treads hold at least this share of its energy (the
/// planar model's two such modes: 0.48 and 0.50) [-].
pub const TREAD_LAG: f64 = 0.1;
/// Inverse-iteration sweeps for an eigenvector (each gains a factor
/// |λ − λ_next| / shift ≈ 1e10).
const SWEEPS: usize = 3;
/// Relative shift off the eigenvalue that keeps A − λI invertible [-].
const SHIFT: f64 = 1e-10;

/// Where a mode's energy sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Group {
    /// Fore-aft motion of the sprung body (and everything on it).
    Surge,
    /// Heave of the sprung body.
    Heave,
    /// Pitch of the sprung body.
    Pitch,
    /// Front suspension travel (sliders and wheel up the steering axis).
    FrontTravel,
    /// Rear suspension travel (swingarm and wheel about the pivot).
    RearTravel,
    /// Absolute spin of the wheels (and the flywheel geared to the rear).
    Spin,
    /// Relaxed longitudinal slips (tread deflection).
    Tread,
}

/// The groups, in the order of [`Shares::of`].
pub const GROUPS: [Group; 7] = [
    Group::Surge,
    Group::Heave,
    Group::Pitch,
    Group::FrontTravel,
    Group::RearTravel,
    Group::Spin,
    Group::Tread,
];

/// A mode's energy fractions, one per [`GROUPS`] entry, summing to one [-].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shares(pub [f64; 7]);

impl Shares {
    /// The shares of eigenvector `y` of `lin`. The sprung body's surge and
    /// heave are those of its mass centre G (König: its kinetic energy is
    /// then M v_G² / 2 plus I_G θ̇² / 2, no cross term), so the rates are
    /// first taken to w = S q̇ (the rows of x and z replaced by G's
    /// velocity); the momenta conjugate to w are S⁻ᵀ M q̇.
    pub fn of(lin: &Linear, y: &DVector<Complex<f64>>) -> Self {
        let n = SLIPS - RATES;
        let mut s = DMatrix::<f64>::identity(n, n);
        s.rows_mut(0, 2).copy_from(&lin.sprung_centre);
        let s_inv_t = s
            .clone()
            .try_inverse()
            .expect("G's velocity independent of the other rates")
            .transpose();
        let cx = |m: &DMatrix<f64>| m.map(|x| Complex::new(x, 0.0));
        let rates = y.rows(RATES, n).clone_owned();
        let w = cx(&s) * &rates;
        let momentum = cx(&s_inv_t) * (cx(&lin.mass) * &rates);
        let co = |k: usize| 0.5 * (w[k].conj() * momentum[k]).re;
        let tread = lin.tread[0] * y[SLIPS].norm_sqr() + lin.tread[1] * y[SLIPS + 1].norm_sqr();
        let e = [co(0), co(1), co(2), co(3), co(4), co(5) + co(6), tread];
        let total: f64 = e.iter().sum();
        Shares(e.map(|x| x / total))
    }

    /// The share of group `g` [-].
    pub fn get(&self, g: Group) -> f64 {
        self.0[GROUPS.iter().position(|&k| k == g).expect("a group")]
    }

    /// The share of the wheels: their spin and their treads together (the
    /// spin inertia oscillates against the tread's compliance) [-].
    pub fn wheels(&self) -> f64 {
        self.get(Group::Spin) + self.get(Group::Tread)
    }

    /// The leading motion: the group with the largest share, the wheels'
    /// spin and tread counted as one ([`Shares::wheels`], reported as
    /// [`Group::Spin`]), and that share [-].
    pub fn leader(&self) -> (Group, f64) {
        let mechanical = [
            Group::Surge,
            Group::Heave,
            Group::Pitch,
            Group::FrontTravel,
            Group::RearTravel,
        ];
        mechanical
            .iter()
            .map(|&g| (g, self.get(g)))
            .chain([(Group::Spin, self.wheels())])
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .expect("groups")
    }
}

/// The reference name of a mode of eigenvalue `lambda` with `shares`.
pub fn label(lambda: Complex<f64>, shares: &Shares) -> Mode {
    let oscillatory = lambda.im.abs() > OSCILLATORY_IM;
    match shares.leader().0 {
        Group::Surge => Mode::Longitudinal,
        Group::Heave => Mode::Bounce,
        Group::Pitch => Mode::Pitch,
        Group::FrontTravel | Group::RearTravel if oscillatory => Mode::WheelHop,
        Group::FrontTravel | Group::RearTravel => Mode::Suspension,
        Group::Spin | Group::Tread if oscillatory && shares.get(Group::Tread) >= TREAD_LAG => {
            Mode::Relaxation
        }
        Group::Spin | Group::Tread => {
            if shares.get(Group::Spin) >= shares.get(Group::Tread) {
                Mode::WheelSpin
            } else {
                Mode::Relaxation
            }
        }
    }
}

/// Eigenvector of `a` at its eigenvalue `lambda`, by inverse iteration.
pub fn eigenvector(a: &DMatrix<f64>, lambda: Complex<f64>) -> DVector<Complex<f64>> {
    let n = a.nrows();
    let shift = lambda + Complex::new(SHIFT * (1.0 + lambda.norm()), 0.0);
    let lu = (a.map(|x| Complex::new(x, 0.0)) - DMatrix::identity(n, n) * shift).lu();
    let mut x = DVector::from_element(n, Complex::new(1.0, 0.0));
    for _ in 0..SWEEPS {
        let y = lu.solve(&x).expect("A − λI regular off the eigenvalue");
        x = &y / Complex::new(y.norm(), 0.0);
    }
    x
}

/// One mode of the planar model with its reference name.
#[derive(Debug, Clone, Copy)]
pub struct Labelled {
    /// Eigenvalue (im ≥ 0) [1/s].
    pub lambda: Complex<f64>,
    /// Where its energy sits.
    pub shares: Shares,
    /// Its reference name.
    pub mode: Mode,
}

/// Every mode of `lin` faster than `slowest` [1/s], named by its energy.
pub fn labelled(lin: &Linear, slowest: f64) -> Vec<Labelled> {
    assert_eq!(lin.a.nrows(), STATES);
    lin.eigenvalues(slowest)
        .into_iter()
        .map(|lambda| {
            let shares = Shares::of(lin, &eigenvector(&lin.a, lambda));
            Labelled {
                lambda,
                shares,
                mode: label(lambda, &shares),
            }
        })
        .collect()
}
