//! The generated closed-form equations: the checked-in files are what the
//! generator writes today, and the generated right-hand side agrees with the
//! dual-number (AD) reference at 1,000 random states.
//!
//! `AWD_REGENERATE=1 cargo test -p symbolic --test generated` rewrites the
//! folders `src/generated/thin/`, `thin_rhs/`, `toroidal/` and
//! `toroidal_rhs/` after a change to the model code; every file they hold is
//! shorter than 600 lines.

mod common;

use common::{Rng, model, vehicle};
use symbolic::codegen::{self, fields};
use symbolic::dynamics::{Evaluation, Rhs, evaluate, rhs, rhs_from_evaluation, state_derivative};
use symbolic::{Evaluator, FrontContact, Inputs, LoadModel, Model, Options, TireShape};

/// Folder of the generated thin-disc evaluation.
const THIN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/src/generated/thin");
/// Command the files' headers name.
const REGENERATE: &str = "`AWD_REGENERATE=1 cargo test -p symbolic --test generated`";
/// Folder of the generated right-hand side.
const THIN_RHS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/src/generated/thin_rhs");
/// What the right-hand-side files hold.
const THIN_RHS_WHAT: &str = "Thin-disc tires, no pitch constraint, default options: \
     dynamics::rhs_with_input_forces (q̈ by Cholesky, the contacts, M, v_A) at x = (q, q̇, Q_inputs).";
/// What the evaluation files hold.
const THIN_WHAT: &str = "Thin-disc tires, no pitch constraint: M(q), the Lagrangian terms, \
     T, V, p and the contact kinematics of dynamics::evaluate_ad.";
/// Folder of the generated toroidal evaluation.
const TOROIDAL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/src/generated/toroidal");
/// What the toroidal evaluation files hold.
const TOROIDAL_WHAT: &str = "Torus tires, pitch constraint (Options::toroidal()): M(q), the \
     Lagrangian terms, T, V, p and the contact kinematics of dynamics::evaluate_ad_from at \
     x = (q, q̇, μ0), μ0 the f64 Newton's pitch (pitch::start) that pitch::refine starts from.";
/// Folder of the generated toroidal right-hand side.
const TOROIDAL_RHS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/src/generated/toroidal_rhs");
/// Folder of the generated toroidal right-hand side with the load transfer.
const TOROIDAL_TRANSFER_RHS: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/src/generated/toroidal_transfer_rhs"
);
/// What its files hold.
const TOROIDAL_TRANSFER_RHS_WHAT: &str = "Torus tires, pitch constraint, quasi-static load \
     transfer (Options::toroidal() with LoadModel::QuasiStaticTransfer, the comparison suite's \
     symbolic_toroidal): dynamics::rhs_with_input_forces (q̈ by Cholesky, the contacts, M, v_A) \
     at x = (q, q̇, Q_inputs, μ0), μ0 the f64 Newton's pitch (pitch::start).";
/// The toroidal options with the quasi-static load transfer.
fn toroidal_transfer() -> Options {
    Options {
        loads: LoadModel::QuasiStaticTransfer,
        ..Options::toroidal()
    }
}
/// What the toroidal right-hand-side files hold.
const TOROIDAL_RHS_WHAT: &str = "Torus tires, pitch constraint (Options::toroidal()): \
     dynamics::rhs_with_input_forces (q̈ by Cholesky, the contacts, M, v_A) at \
     x = (q, q̇, Q_inputs, μ0), μ0 the f64 Newton's pitch (pitch::start).";
/// Longest file the generator may write [lines].
const MAX_FILE_LINES: usize = 600;
/// Random states of the equality test.
const STATES: usize = 1000;
/// Relative agreement required of generated and AD (infinity norm) [-].
const REL_TOL: f64 = 1e-12;
/// Roll and steer bounds of the random states [rad].
const ROLL_RAD: f64 = 0.9;
const STEER_RAD: f64 = 0.6;
/// Bound of the random input torques [N m].
const TORQUE_NM: f64 = 200.0;

fn with(m: &Model, evaluation: Evaluator) -> Model {
    m.with_options(Options {
        evaluation,
        ..*m.options()
    })
}

#[test]
fn checked_in_files_are_what_the_generator_writes() {
    let (evaluation, rhs) = ("crate::types::Evaluation<f64>", "crate::types::Rhs<f64>");
    let (thin, toroidal) = (model(Options::default()), model(Options::toroidal()));
    let transfer = model(toroidal_transfer());
    for (dir, files) in [
        (
            THIN,
            codegen::emit(&codegen::record(&thin), evaluation, THIN_WHAT, REGENERATE),
        ),
        (
            THIN_RHS,
            codegen::emit(&codegen::record_rhs(&thin), rhs, THIN_RHS_WHAT, REGENERATE),
        ),
        (
            TOROIDAL,
            codegen::emit(
                &codegen::record(&toroidal),
                evaluation,
                TOROIDAL_WHAT,
                REGENERATE,
            ),
        ),
        (
            TOROIDAL_RHS,
            codegen::emit(
                &codegen::record_rhs(&toroidal),
                rhs,
                TOROIDAL_RHS_WHAT,
                REGENERATE,
            ),
        ),
        (
            TOROIDAL_TRANSFER_RHS,
            codegen::emit(
                &codegen::record_rhs(&transfer),
                rhs,
                TOROIDAL_TRANSFER_RHS_WHAT,
                REGENERATE,
            ),
        ),
    ] {
        let dir = std::path::Path::new(dir);
        if std::env::var_os("AWD_REGENERATE").is_some() {
            if dir.is_dir() {
                std::fs::remove_dir_all(dir).expect("remove the old folder");
            }
            std::fs::create_dir_all(dir).expect("create the folder");
            for f in &files {
                std::fs::write(dir.join(&f.name), &f.text).expect("write a generated file");
            }
        }
        let mut on_disk: Vec<String> = std::fs::read_dir(dir)
            .expect("read the generated folder")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        on_disk.sort();
        let mut written: Vec<String> = files.iter().map(|f| f.name.clone()).collect();
        written.sort();
        assert_eq!(
            on_disk,
            written,
            "{} holds other files than the generator writes; run {REGENERATE}",
            dir.display()
        );
        for f in &files {
            let path = dir.join(&f.name);
            let text = std::fs::read_to_string(&path).expect("read a generated file");
            assert!(
                text == f.text,
                "{} differs from the generator's output; run {REGENERATE}",
                path.display()
            );
            let lines = text.lines().count();
            assert!(
                lines < MAX_FILE_LINES,
                "{} has {lines} lines",
                path.display()
            );
        }
    }
}

#[test]
fn the_default_and_the_toroidal_models_run_the_generated_code() {
    for options in [Options::default(), Options::toroidal(), toroidal_transfer()] {
        let m = model(options);
        assert!(m.uses_generated_evaluation(), "{options:?}");
        assert!(!with(&m, Evaluator::Ad).uses_generated_evaluation());
    }
}

#[test]
fn uncovered_models_fall_back_to_ad() {
    // Toroidal tires without the pitch constraint, the pitch constraint on
    // thin discs and thin discs with the load transfer (no generated
    // family), gravity off (V = 0: another structure) are not the generated
    // files'; they take the AD path.
    for options in [
        Options {
            tire_shape: TireShape::Toroidal,
            ..Options::default()
        },
        Options {
            front_contact: FrontContact::Exact,
            ..Options::default()
        },
        Options {
            gravity: false,
            ..Options::default()
        },
        Options {
            gravity: false,
            ..Options::toroidal()
        },
        Options {
            loads: LoadModel::QuasiStaticTransfer,
            ..Options::default()
        },
    ] {
        let m = model(options);
        assert!(!m.uses_generated_evaluation(), "{options:?}");
    }
}

#[test]
fn a_vehicle_with_other_numbers_reuses_the_code_with_its_own_parameters() {
    let mut v = vehicle();
    v.rear_frame.mass *= 1.1;
    v.geometry.b *= 0.95;
    let m = Model::new(&v, Options::default());
    assert!(m.uses_generated_evaluation());
    agree(&m, 100, 11);
}

#[test]
fn every_scalar_of_the_evaluation_is_an_output() {
    let ev = Evaluation::<f64>::default();
    let mut n = 0;
    fields::visit(&ev, &mut |_, _| n += 1);
    assert_eq!(n * 8, std::mem::size_of::<Evaluation<f64>>());
    let mut n = 0;
    fields::visit_rhs(&fields::zero_rhs(), &mut |_, _| n += 1);
    assert_eq!(n * 8, std::mem::size_of::<Rhs<f64>>());
}

/// Generated and AD agree on the state derivative and on every scalar of
/// the evaluation.
fn agree(m: &Model, states: usize, seed: u64) {
    let (gen_m, ad_m) = (with(m, Evaluator::Generated), with(m, Evaluator::Ad));
    let mut rng = Rng(seed);
    for n in 0..states {
        let (q, qd) = rng.state(ROLL_RAD, STEER_RAD);
        let u = Inputs {
            tau_rear: rng.range(-TORQUE_NM, TORQUE_NM),
            tau_front: rng.range(-TORQUE_NM, TORQUE_NM),
            tau_steer: rng.range(-TORQUE_NM, TORQUE_NM) * 0.1,
        };
        let x: [f64; 14] = std::array::from_fn(|i| if i < 7 { q[i] } else { qd[i - 7] });
        let (g, a) = (
            state_derivative(&gen_m, &x, &u),
            state_derivative(&ad_m, &x, &u),
        );
        close(&g, &a, &format!("state derivative at state {n}"));
        let (rg, ra) = (rhs(&gen_m, &q, &qd, &u), rhs(&ad_m, &q, &qd, &u));
        let (mut vg, mut va) = (Vec::new(), Vec::new());
        fields::visit_rhs(&rg, &mut |_, x| vg.push(x));
        fields::visit_rhs(&ra, &mut |_, x| va.push(x));
        close(&vg, &va, &format!("right-hand side at state {n}"));
        let (eg, ea) = (evaluate(&gen_m, &q, &qd), evaluate(&ad_m, &q, &qd));
        let (mut vg, mut va) = (Vec::new(), Vec::new());
        fields::visit(&eg, &mut |_, x| vg.push(x));
        fields::visit(&ea, &mut |_, x| va.push(x));
        close(&vg, &va, &format!("evaluation at state {n}"));
    }
}

/// Every element within `REL_TOL` of the AD value, relative to the largest
/// AD value of the vector (a NaN on one side only is a difference).
fn close(g: &[f64], a: &[f64], what: &str) {
    assert_eq!(g.len(), a.len());
    let scale = a.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    assert!(scale.is_finite(), "{what}: the AD reference is not finite");
    for (i, (x, y)) in g.iter().zip(a).enumerate() {
        let d = (x - y).abs();
        assert!(
            d <= REL_TOL * scale,
            "{what}, element {i}: generated {x:e}, AD {y:e} (scale {scale:e})"
        );
    }
}

#[test]
fn generated_and_ad_agree_at_a_thousand_random_states() {
    agree(&model(Options::default()), STATES, 10);
}

#[test]
fn generated_and_ad_agree_at_a_thousand_random_states_with_toroidal_tires() {
    agree(&model(Options::toroidal()), STATES, 10);
}

/// Offset of the generated functions' μ0 input from the converged pitch in
/// [`the_pitch_input_is_where_the_refinement_starts`] [rad] (the refine
/// steps then run from an unconverged start; they still converge to
/// round-off, the gap being nearly linear in μ).
const MU0_OFFSET_RAD: f64 = 0.2;
/// Random states of that test.
const MU0_STATES: usize = 100;

/// The generated toroidal functions start the pitch refinement from their
/// μ0 input, as `evaluate_ad_from` does from its `mu0`: called directly
/// with μ0 off the converged pitch they agree with the AD path started
/// there, and with μ0 = NaN (the f64 Newton failed) they give NaN
/// accelerations and pitch, as the AD path does (so the input is used, and
/// a failed solve is still caught downstream as a non-finite state).
#[test]
fn the_pitch_input_is_where_the_refinement_starts() {
    use symbolic::dynamics::evaluate_ad_from;
    use symbolic::generated::{toroidal, toroidal_rhs};
    use symbolic::pitch;

    let m = with(&model(Options::toroidal()), Evaluator::Ad);
    let k = codegen::params(&m).expect("the toroidal evaluation is generated");
    let k_rhs = codegen::rhs_params(&m).expect("the toroidal RHS is generated");
    let k: &[f64; toroidal::N_PARAMS] = k.as_ref().try_into().expect("parameter count");
    let k_rhs: &[f64; toroidal_rhs::N_PARAMS] = k_rhs.as_ref().try_into().expect("parameter count");
    let generated = |q: &[f64; 7], qd: &[f64; 7], qi: &[f64; 7], mu0: f64| {
        let x = [&q[..], &qd[..], &[mu0]].concat();
        let mut ev = Evaluation::default();
        toroidal::evaluate(k, &x.try_into().expect("inputs"), &mut ev);
        let x = [&q[..], &qd[..], &qi[..], &[mu0]].concat();
        let mut r = fields::zero_rhs();
        toroidal_rhs::evaluate(k_rhs, &x.try_into().expect("inputs"), &mut r);
        (ev, r)
    };
    let mut rng = Rng(12);
    for n in 0..MU0_STATES {
        let (q, qd) = rng.state(ROLL_RAD, STEER_RAD);
        let qi: [f64; 7] = std::array::from_fn(|_| rng.range(-TORQUE_NM, TORQUE_NM));
        let mu0 = pitch::start(&m, q[3], q[4]) + MU0_OFFSET_RAD;
        let (eg, rg) = generated(&q, &qd, &qi, mu0);
        let ea = evaluate_ad_from(&m, &q, &qd, Some(mu0));
        let (mut vg, mut va) = (Vec::new(), Vec::new());
        fields::visit(&eg, &mut |_, x| vg.push(x));
        fields::visit(&ea, &mut |_, x| va.push(x));
        close(&vg, &va, &format!("evaluation from μ0 at state {n}"));
        let ra = rhs_from_evaluation(&m, &q, &ea, &qi);
        let (mut vg, mut va) = (Vec::new(), Vec::new());
        fields::visit_rhs(&rg, &mut |_, x| vg.push(x));
        fields::visit_rhs(&ra, &mut |_, x| va.push(x));
        close(&vg, &va, &format!("right-hand side from μ0 at state {n}"));

        let (eg, rg) = generated(&q, &qd, &qi, f64::NAN);
        let ra = rhs_from_evaluation(&m, &q, &evaluate_ad_from(&m, &q, &qd, Some(f64::NAN)), &qi);
        assert!(
            eg.pose.mu.is_nan() && rg.qdd.iter().all(|x| x.is_nan()),
            "generated from μ0 = NaN at state {n}: pitch {}, q̈ {:?}",
            eg.pose.mu,
            rg.qdd
        );
        assert!(
            ra.qdd.iter().all(|x| x.is_nan()),
            "AD from μ0 = NaN at state {n}"
        );
    }
}

#[test]
fn generated_and_ad_agree_at_a_thousand_random_states_with_toroidal_tires_and_load_transfer() {
    agree(&model(toroidal_transfer()), STATES, 10);
}
