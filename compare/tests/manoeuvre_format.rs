//! The manoeuvre format: parsing, defaults and validation errors that name
//! the file, the field, the value and the rule.

mod common;

use std::path::Path;

use common::fixture;
use compare::Profile;
use compare::scenario::manoeuvre::{DEFAULT_CONTROL_RATE_HZ, Manoeuvre, ManoeuvreError};
use compare::scenario::rider::{
    DEFAULT_YAW_RATE_SIGN, PAPER_SPEED_KI, PAPER_SPEED_KP, PAPER_YAW_RATE_KI, PAPER_YAW_RATE_KP,
};

const FILE: &str = "fixtures/manoeuvres/x.toml";

/// A minimal valid manoeuvre followed by `extra` TOML.
fn with(extra: &str) -> String {
    format!(
        "name = \"t\"\ndescription = \"d\"\nduration_s = 2.0\noutput_rate_hz = 100.0\n\
         [initial]\nspeed_mps = 15.0\n{extra}"
    )
}

/// A minimal valid manoeuvre with `extra` top-level keys.
fn top(extra: &str) -> String {
    format!(
        "name = \"t\"\ndescription = \"d\"\nduration_s = 2.0\noutput_rate_hz = 100.0\n{extra}\n\
         [initial]\nspeed_mps = 15.0\n"
    )
}

fn parse(text: &str) -> Result<Manoeuvre, ManoeuvreError> {
    Manoeuvre::from_toml_str(text, Path::new(FILE))
}

/// The error message, asserting it is an `Invalid` on `field` with `value`.
fn invalid(text: &str, field: &str, value: &str) -> String {
    let e = parse(text).expect_err("must be refused");
    let msg = e.to_string();
    match &e {
        ManoeuvreError::Invalid {
            file,
            field: f,
            value: v,
            rule,
        } => {
            assert_eq!(file, Path::new(FILE), "{msg}");
            assert_eq!(f, field, "{msg}");
            assert_eq!(v, value, "{msg}");
            assert!(!rule.is_empty());
            assert!(
                msg.starts_with(&format!("{FILE}: field `{field}` = {value}: ")),
                "{msg}"
            );
        }
        other => panic!("expected Invalid, got {other:?}"),
    }
    msg
}

/// The error message, asserting it is a `Parse` error located at `field`
/// whose message contains `needle`.
fn parse_failure(text: &str, field: &str, needle: &str) -> String {
    let e = parse(text).expect_err("must be refused");
    let msg = e.to_string();
    match &e {
        ManoeuvreError::Parse {
            file,
            field: f,
            message,
            ..
        } => {
            assert_eq!(file, Path::new(FILE), "{msg}");
            assert_eq!(f.as_deref(), Some(field), "{msg}");
            assert!(message.contains(needle), "{msg}");
            assert!(msg.starts_with(FILE), "{msg}");
            assert!(msg.contains(&format!("field `{field}`")), "{msg}");
        }
        other => panic!("expected Parse, got {other:?}"),
    }
    msg
}

#[test]
fn steady_turn_fixture_parses_with_paper_gains() {
    let m = Manoeuvre::from_file(fixture("manoeuvres/steady_turn.toml")).unwrap();
    assert_eq!(m.name, "steady_turn");
    assert_eq!(m.duration_s, 30.0);
    assert_eq!(m.output_rate_hz, 100.0);
    assert_eq!(m.control_rate_hz, 100.0);
    assert_eq!(m.initial.speed_mps, 15.0);
    assert_eq!(m.initial.roll_rad, 0.0);
    assert_eq!(m.front_split, None);
    let s = m.rider.speed.as_ref().unwrap();
    assert_eq!((s.kp, s.ki), (PAPER_SPEED_KP, PAPER_SPEED_KI));
    assert_eq!(s.target, Profile::Constant { value: 15.0 });
    let y = m.rider.yaw_rate.as_ref().unwrap();
    assert_eq!(
        (y.kp, y.ki, y.sign),
        (PAPER_YAW_RATE_KP, PAPER_YAW_RATE_KI, -1.0)
    );
    assert_eq!(y.target.value(0.0), 0.0);
    assert_eq!(y.target.value(3.0), 0.0375);
    assert_eq!(y.target.value(15.0), 0.075);
    assert!(m.rider.roll.is_none());
    assert_eq!(m.control_steps(), 3_000);
    assert_eq!(m.output_every(), 1);
    assert!(m.description.contains("ramp"));
}

#[test]
fn defaults_apply() {
    let m = parse(&with(
        "[rider.speed]\ntarget = { kind = \"constant\", value = 15.0 }\n\
         [rider.yaw_rate]\ntarget = { kind = \"constant\", value = 0.1 }\n",
    ))
    .unwrap();
    assert_eq!(m.control_rate_hz, DEFAULT_CONTROL_RATE_HZ);
    let s = m.rider.speed.unwrap();
    assert_eq!((s.kp, s.ki), (PAPER_SPEED_KP, PAPER_SPEED_KI));
    let y = m.rider.yaw_rate.unwrap();
    assert_eq!(
        (y.kp, y.ki, y.sign),
        (PAPER_YAW_RATE_KP, PAPER_YAW_RATE_KI, DEFAULT_YAW_RATE_SIGN)
    );
    assert_eq!(DEFAULT_YAW_RATE_SIGN, -1.0);
    assert_eq!(m.inputs, Default::default());
}

#[test]
fn every_profile_kind_and_input_parses() {
    let m = parse(
        &(top(r#"front_split = 0.25"#)
            + r#"
[inputs]
tau_rear = { kind = "step", t_s = 1.0, before = 0.0, after = 5.0 }
tau_front = { kind = "table", t_s = [0.0, 1.0], value = [0.0, 2.0] }
tau_drive = { kind = "sine", amplitude = 1.0, frequency_hz = 0.5, t1_s = 1.5 }
[inputs.tau_steer]
kind = "sum"
terms = [
  { kind = "constant", value = 0.5 },
  { kind = "pulse", t0_s = 0.5, width_s = 0.25, amplitude = 2.0, base = 1.0 },
  { kind = "ramp", t0_s = 1.0, t1_s = 2.0, from = 0.0, to = 4.0 },
]
[rider.roll]
target = { kind = "constant", value = 0.1 }
kp = 30.0
ki = 1.0
kd = 5.0
"#),
    )
    .unwrap();
    assert_eq!(m.front_split, Some(0.25));
    assert_eq!(m.front_split_or(0.0), 0.25);
    let steer = m.inputs.tau_steer.as_ref().unwrap();
    assert_eq!(steer.value(0.0), 1.5);
    assert_eq!(steer.value(0.5), 3.5);
    assert_eq!(steer.value(1.5), 3.5);
    assert_eq!(steer.value(2.0), 5.5);
    assert_eq!(m.inputs.tau_rear.as_ref().unwrap().value(1.0), 5.0);
    assert_eq!(m.inputs.tau_front.as_ref().unwrap().value(0.25), 0.5);
    let sine = m.inputs.tau_drive.as_ref().unwrap();
    assert_eq!(sine.value(0.5), 1.0); // a quarter period: sin(π/2)
    assert_eq!(sine.value(1.5), 0.0); // ended: the offset
    let r = m.rider.roll.as_ref().unwrap();
    assert_eq!((r.kp, r.ki, r.kd), (30.0, 1.0, 5.0));
}

#[test]
fn serialized_manoeuvre_parses_back_equal() {
    let m = Manoeuvre::from_file(fixture("manoeuvres/steady_turn.toml")).unwrap();
    let text = toml::to_string(&m).unwrap();
    assert_eq!(parse(&text).unwrap(), m);
}

#[test]
fn bad_fixtures_name_file_field_value_and_rule() {
    let cases: &[(&str, &str, &str, &str)] = &[
        (
            "negative_duration.toml",
            "duration_s",
            "-1",
            "must be positive",
        ),
        (
            "nan_amplitude.toml",
            "inputs.tau_steer.amplitude",
            "NaN",
            "must be a finite number",
        ),
        (
            "table_not_increasing.toml",
            "inputs.tau_steer.t_s[2]",
            "1",
            "strictly increasing",
        ),
        (
            "negative_pulse_width.toml",
            "inputs.tau_steer.width_s",
            "-1",
            "must be positive",
        ),
        (
            "output_faster_than_control.toml",
            "output_rate_hz",
            "2000",
            "must not exceed control_rate_hz",
        ),
        (
            "bad_yaw_rate_sign.toml",
            "rider.yaw_rate.sign",
            "0.5",
            "must be +1 or -1",
        ),
        (
            "ramp_backwards.toml",
            "rider.speed.target.t1_s",
            "2",
            "must be after t0_s = 3",
        ),
    ];
    for (name, field, value, rule) in cases {
        let path = fixture(&format!("manoeuvres/bad/{name}"));
        let msg = Manoeuvre::from_file(&path).expect_err(name).to_string();
        let expected = format!("{}: field `{field}` = {value}: ", path.display());
        assert!(msg.starts_with(&expected), "{name}: {msg}");
        assert!(msg.contains(rule), "{name}: {msg}");
    }
}

#[test]
fn bad_fixture_unknown_input_is_a_parse_error_naming_it() {
    let path = fixture("manoeuvres/bad/unknown_input.toml");
    let e = Manoeuvre::from_file(&path).unwrap_err();
    let msg = e.to_string();
    assert!(msg.starts_with(&path.display().to_string()), "{msg}");
    assert!(msg.contains("field `inputs.tau_brake`"), "{msg}");
    assert!(msg.contains("unknown field `tau_brake`"), "{msg}");
    assert!(
        msg.contains("tau_steer"),
        "the valid names are listed: {msg}"
    );
    assert!(
        matches!(
            e,
            ManoeuvreError::Parse {
                line: 12,
                column: 1,
                ..
            }
        ),
        "{e:?}"
    );
}

#[test]
fn bad_fixture_unknown_profile_kind() {
    let path = fixture("manoeuvres/bad/unknown_profile_kind.toml");
    let msg = Manoeuvre::from_file(&path).unwrap_err().to_string();
    assert!(msg.contains("field `inputs.tau_steer.kind`"), "{msg}");
    assert!(msg.contains("unknown variant `square`"), "{msg}");
}

#[test]
fn every_bad_fixture_is_refused() {
    let dir = fixture("manoeuvres/bad");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let msg = Manoeuvre::from_file(&path)
                .expect_err("bad fixture accepted")
                .to_string();
            assert!(msg.starts_with(&path.display().to_string()), "{msg}");
            n += 1;
        }
    }
    assert!(n >= 4);
}

#[test]
fn missing_file_names_it() {
    let e = Manoeuvre::from_file("no/such/manoeuvre.toml").unwrap_err();
    assert!(matches!(e, ManoeuvreError::Io { .. }));
    assert!(
        e.to_string()
            .starts_with("no/such/manoeuvre.toml: cannot read"),
        "{e}"
    );
}

#[test]
fn unknown_and_missing_fields_are_parse_errors() {
    parse_failure(
        &with("[inputs]\ntau_brake = { kind = \"constant\", value = 1 }\n"),
        "inputs.tau_brake",
        "unknown field `tau_brake`",
    );
    parse_failure(
        &with("[inputs]\ntau_steer = { kind = \"pulse\", t0_s = 1, widht_s = 1, amplitude = 1 }\n"),
        "inputs.tau_steer.widht_s",
        "unknown field `widht_s`",
    );
    parse_failure(
        &with("[initial.extra]\nx = 1\n"),
        "initial.extra",
        "unknown field `extra`",
    );
    parse_failure(&top("colour = \"red\""), "colour", "unknown field `colour`");
    parse_failure(
        &with("[rider.steer]\nkp = 1\n"),
        "rider.steer",
        "unknown field `steer`",
    );
    parse_failure(
        &with("[rider.speed]\nkp = 1.0\n"),
        "rider.speed.target",
        "missing field `target`",
    );
    parse_failure(
        &with("[inputs]\ntau_steer = { kind = \"constant\", value = \"big\" }\n"),
        "inputs.tau_steer",
        "invalid type",
    );
    let e = parse("name = \"t\"\n").unwrap_err();
    assert!(e.to_string().contains("missing field"), "{e}");
    let e = parse("name = \n").unwrap_err();
    assert!(e.to_string().starts_with(&format!("{FILE}:1:")), "{e}");
}

#[test]
fn timing_rules() {
    let base = |d: &str, out: &str, ctl: &str| {
        format!(
            "name = \"t\"\ndescription = \"d\"\nduration_s = {d}\noutput_rate_hz = {out}\ncontrol_rate_hz = {ctl}\n[initial]\nspeed_mps = 15.0\n"
        )
    };
    invalid(&base("0.0", "100.0", "1000.0"), "duration_s", "0");
    invalid(&base("inf", "100.0", "1000.0"), "duration_s", "inf");
    invalid(&base("1.0", "-5.0", "1000.0"), "output_rate_hz", "-5");
    invalid(&base("1.0", "100.0", "0.0"), "control_rate_hz", "0");
    invalid(&base("1.0", "100.0", "50.0"), "output_rate_hz", "100");
    let m = invalid(&base("1.0", "60.0", "1000.0"), "control_rate_hz", "1000");
    assert!(m.contains("whole multiple of output_rate_hz = 60"), "{m}");
    let m = invalid(&base("1.0005", "100.0", "1000.0"), "duration_s", "1.0005");
    assert!(m.contains("whole number of control periods"), "{m}");
    let m = invalid(&base("1e12", "100.0", "1000.0"), "duration_s", "1e12");
    assert!(m.contains("must lie in [0.001, 3600] s"), "{m}");
    let ok = parse(&base("0.1", "100.0", "1000.0")).unwrap();
    assert_eq!(ok.control_steps(), 100);
    assert_eq!(ok.output_every(), 10);
    assert_eq!(ok.control_period_s(), 1e-3);
}

#[test]
fn initial_and_split_rules() {
    let init = |body: &str| {
        format!(
            "name = \"t\"\ndescription = \"d\"\nduration_s = 1.0\noutput_rate_hz = 100.0\n[initial]\n{body}\n"
        )
    };
    invalid(&init("speed_mps = 0.0"), "initial.speed_mps", "0");
    invalid(
        &init("speed_mps = 15.0\nroll_rad = 2.0"),
        "initial.roll_rad",
        "2",
    );
    invalid(
        &init("speed_mps = 15.0\nsteer_rad = nan"),
        "initial.steer_rad",
        "NaN",
    );
    invalid(
        &init("speed_mps = 15.0\nyaw_rate_radps = -inf"),
        "initial.yaw_rate_radps",
        "-inf",
    );
    invalid(&top("front_split = 1.5"), "front_split", "1.5");
    invalid(&top("front_split = nan"), "front_split", "NaN");
    let m = parse(&init(
        "speed_mps = 15.0\nroll_rad = 0.1\nsteer_rad = -0.01\nyaw_rate_radps = 0.05",
    ))
    .unwrap();
    assert_eq!(
        (
            m.initial.roll_rad,
            m.initial.steer_rad,
            m.initial.yaw_rate_radps
        ),
        (0.1, -0.01, 0.05)
    );
}

#[test]
fn profile_rules() {
    let steer = |p: &str| with(&format!("[inputs]\ntau_steer = {p}\n"));
    invalid(
        &steer("{ kind = \"constant\", value = inf }"),
        "inputs.tau_steer.value",
        "inf",
    );
    invalid(
        &steer("{ kind = \"step\", t_s = nan, before = 0, after = 1 }"),
        "inputs.tau_steer.t_s",
        "NaN",
    );
    invalid(
        &steer("{ kind = \"ramp\", t0_s = 1, t1_s = 1, from = 0, to = 1 }"),
        "inputs.tau_steer.t1_s",
        "1",
    );
    invalid(
        &steer("{ kind = \"pulse\", t0_s = 1, width_s = 0, amplitude = 1 }"),
        "inputs.tau_steer.width_s",
        "0",
    );
    invalid(
        &steer("{ kind = \"sine\", amplitude = 1, frequency_hz = -2 }"),
        "inputs.tau_steer.frequency_hz",
        "-2",
    );
    invalid(
        &steer("{ kind = \"sine\", amplitude = 1, frequency_hz = 2, t0_s = 3, t1_s = 1 }"),
        "inputs.tau_steer.t1_s",
        "1",
    );
    invalid(
        &steer("{ kind = \"table\", t_s = [], value = [] }"),
        "inputs.tau_steer.t_s",
        "[]",
    );
    let m = invalid(
        &steer("{ kind = \"table\", t_s = [0, 1], value = [1] }"),
        "inputs.tau_steer.value",
        "1 entries",
    );
    assert!(m.contains("as many entries as t_s (2)"), "{m}");
    invalid(
        &steer("{ kind = \"table\", t_s = [0, 0], value = [1, 2] }"),
        "inputs.tau_steer.t_s[1]",
        "0",
    );
    invalid(
        &steer("{ kind = \"table\", t_s = [0, 1], value = [1, nan] }"),
        "inputs.tau_steer.value[1]",
        "NaN",
    );
    invalid(
        &steer("{ kind = \"sum\", terms = [] }"),
        "inputs.tau_steer.terms",
        "[]",
    );
    invalid(
        &steer(
            "{ kind = \"sum\", terms = [{ kind = \"constant\", value = 1 }, { kind = \"pulse\", t0_s = 0, width_s = -1, amplitude = 1 }] }",
        ),
        "inputs.tau_steer.terms[1].width_s",
        "-1",
    );
    invalid(
        &with("[inputs]\ntau_drive = { kind = \"constant\", value = nan }\n"),
        "inputs.tau_drive.value",
        "NaN",
    );
}

#[test]
fn gain_rules() {
    invalid(
        &with("[rider.speed]\ntarget = { kind = \"constant\", value = 15 }\nkp = nan\n"),
        "rider.speed.kp",
        "NaN",
    );
    invalid(
        &with("[rider.speed]\ntarget = { kind = \"constant\", value = 15 }\nki = inf\n"),
        "rider.speed.ki",
        "inf",
    );
    invalid(
        &with("[rider.yaw_rate]\ntarget = { kind = \"constant\", value = 0 }\nkp = nan\n"),
        "rider.yaw_rate.kp",
        "NaN",
    );
    invalid(
        &with("[rider.yaw_rate]\ntarget = { kind = \"constant\", value = nan }\n"),
        "rider.yaw_rate.target.value",
        "NaN",
    );
    invalid(
        &with(
            "[rider.roll]\ntarget = { kind = \"constant\", value = 0 }\nkp = 1\nki = 1\nkd = nan\n",
        ),
        "rider.roll.kd",
        "NaN",
    );
    parse_failure(
        &with("[rider.roll]\ntarget = { kind = \"constant\", value = 0 }\nkp = 1\nki = 1\n"),
        "rider.roll.kd",
        "missing field `kd`",
    );
    let m = parse(&with(
        "[rider.yaw_rate]\ntarget = { kind = \"constant\", value = 0 }\nsign = 1\n",
    ))
    .unwrap();
    assert_eq!(m.rider.yaw_rate.unwrap().sign, 1.0);
}

/// Reference: the `[rider.cascade]` documentation (compare::scenario::cascade)
/// and docs/input-ranges.md. Bug caught: the designed gains not the defaults,
/// a cascade beside another steering loop accepted (two loops would fight
/// over the bar), an out-of-range or non-finite gain or sign accepted, or an
/// unknown key (a typo such as `roll.kpp`) silently ignored.
#[test]
fn cascade_defaults_and_rules() {
    use compare::scenario::cascade::{
        CASCADE_ROLL_KD, CASCADE_ROLL_KI, CASCADE_ROLL_KP, CASCADE_YAW_RATE_KI,
        CASCADE_YAW_RATE_KP, DEFAULT_CASCADE_SIGN,
    };
    let target = "[rider.cascade]\ntarget = { kind = \"constant\", value = 0.3 }\n";
    let m = parse(&with(target)).unwrap();
    let c = m.rider.cascade.unwrap();
    assert_eq!(
        (
            c.roll.kp,
            c.roll.ki,
            c.roll.kd,
            c.yaw_rate.kp,
            c.yaw_rate.ki,
            c.sign
        ),
        (
            CASCADE_ROLL_KP,
            CASCADE_ROLL_KI,
            CASCADE_ROLL_KD,
            CASCADE_YAW_RATE_KP,
            CASCADE_YAW_RATE_KI,
            DEFAULT_CASCADE_SIGN
        )
    );
    let partial = parse(&with(&format!("{target}roll = {{ kd = 3.0 }}\n"))).unwrap();
    let c = partial.rider.cascade.unwrap();
    assert_eq!((c.roll.kp, c.roll.kd), (CASCADE_ROLL_KP, 3.0));
    let msg = invalid(
        &with(&format!(
            "{target}[rider.yaw_rate]\ntarget = {{ kind = \"constant\", value = 0.3 }}\n"
        )),
        "rider.cascade.target",
        "0.3",
    );
    assert!(msg.contains("remove rider.yaw_rate"), "{msg}");
    invalid(
        &with(&format!("{target}roll = {{ kp = nan }}\n")),
        "rider.cascade.roll.kp",
        "NaN",
    );
    invalid(
        &with(&format!("{target}yaw_rate = {{ ki = 1000.0 }}\n")),
        "rider.cascade.yaw_rate.ki",
        "1000",
    );
    invalid(
        &with(&format!("{target}sign = 0.5\n")),
        "rider.cascade.sign",
        "0.5",
    );
    invalid(
        &with("[rider.cascade]\ntarget = { kind = \"constant\", value = 20.0 }\n"),
        "rider.cascade.target.value",
        "20",
    );
    parse_failure(
        &with(&format!("{target}roll = {{ kpp = 1.0 }}\n")),
        "rider.cascade.roll.kpp",
        "unknown field `kpp`",
    );
}
