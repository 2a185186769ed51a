//! `modelDescription.xml` (FMI 3.0 co-simulation), written from the variable
//! table ([`crate::variables`]) and so from the signal table: every variable
//! with its unit and description, the units in `<UnitDefinitions>` as SI
//! base-unit exponents, the outputs in `<ModelStructure>`.

use std::collections::BTreeSet;
use std::fmt::Write as _;

use compare::ModelId;

use crate::settings::FmuSettings;
use crate::variables::{INPUTS, Param, TORQUE_UNIT, VR_INPUT0, VR_MODEL, VR_TIME, outputs};

/// The FMU's model identifier: the binary is `binaries/<platform>/awd_fmu.so`.
pub const MODEL_IDENTIFIER: &str = "awd_fmu";
/// The platforms the FMU ships a binary for (FMI 3.0 platform tuples).
pub const PLATFORMS: [&str; 1] = ["x86_64-linux"];

/// A unit of the signal table that has no SI definition here.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "unit `{unit}` of variable `{variable}` has no definition in fmu/src/description.rs (SI_UNITS)"
)]
pub struct UnknownUnit {
    /// The unit as the table writes it.
    pub unit: String,
    /// The variable that has it.
    pub variable: String,
}

/// A unit: the table's spelling, the Modelica spelling the FMU declares
/// (a product is `.`, a ratio `1`), and exponents of kg, m, s, rad.
struct SiUnit {
    table: &'static str,
    modelica: &'static str,
    kg: i32,
    m: i32,
    s: i32,
    rad: i32,
}

const fn si(table: &'static str, modelica: &'static str, e: [i32; 4]) -> SiUnit {
    SiUnit {
        table,
        modelica,
        kg: e[0],
        m: e[1],
        s: e[2],
        rad: e[3],
    }
}

/// Every unit the variables use, exponents of [kg, m, s, rad].
const SI_UNITS: [SiUnit; 9] = [
    si("m", "m", [0, 1, 0, 0]),
    si("s", "s", [0, 0, 1, 0]),
    si("rad", "rad", [0, 0, 0, 1]),
    si("m/s", "m/s", [0, 1, -1, 0]),
    si("rad/s", "rad/s", [0, 0, -1, 1]),
    si("N", "N", [1, 1, -2, 0]),
    si("N m", "N.m", [1, 2, -2, 0]),
    si("W", "W", [1, 2, -3, 0]),
    si("-", "1", [0, 0, 0, 0]),
];

fn unit_of(table: &str, variable: &str) -> Result<&'static SiUnit, UnknownUnit> {
    SI_UNITS
        .iter()
        .find(|u| u.table == table)
        .ok_or_else(|| UnknownUnit {
            unit: table.to_string(),
            variable: variable.to_string(),
        })
}

/// XML text with `&`, `<`, `>`, `"` escaped.
fn esc(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// One Float64 variable: name, unit (the table's), description.
struct Float {
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    /// causality, variability, start (or none).
    kind: (&'static str, &'static str, Option<f64>),
}

/// The model description of an FMU of `settings` for a vehicle named
/// `vehicle_name`, stopping by default at `stop_time_s` [s].
pub fn model_description(
    settings: &FmuSettings,
    vehicle_name: &str,
    stop_time_s: f64,
) -> Result<String, UnknownUnit> {
    let floats = floats(settings);
    let mut used = BTreeSet::new();
    for f in &floats {
        used.insert(unit_of(f.unit, f.name)?.modelica);
    }
    let physics = ModelId::from_name(&settings.model).map_or("", |m| m.physics());
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="3.0" modelName="awd {model}" instantiationToken="{token}" description="{desc}" generationTool="awd fmu {version}" variableNamingConvention="flat">"#,
        model = esc(&settings.model),
        token = esc(&settings.instantiation_token),
        desc = esc(&format!(
            "AWD motorcycle, vehicle {vehicle_name}, model {}: {physics}",
            settings.model
        )),
        version = env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}" canHandleVariableCommunicationStepSize="false" fixedInternalStepSize="{step:?}" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="false" canSerializeFMUState="false" hasEventMode="false" providesIntermediateUpdate="false"/>"#,
        step = settings.communication_step_s
    );
    x.push_str("  <UnitDefinitions>\n");
    for u in SI_UNITS.iter().filter(|u| used.contains(u.modelica)) {
        let mut base = String::new();
        for (name, e) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
            if e != 0 {
                let _ = write!(base, r#" {name}="{e}""#);
            }
        }
        let _ = writeln!(
            x,
            r#"    <Unit name="{}"><BaseUnit{base}/></Unit>"#,
            esc(u.modelica)
        );
    }
    x.push_str("  </UnitDefinitions>\n");
    x.push_str("  <LogCategories>\n");
    for (name, what) in crate::log::CATEGORIES {
        let _ = writeln!(
            x,
            r#"    <Category name="{name}" description="{}"/>"#,
            esc(what)
        );
    }
    x.push_str("  </LogCategories>\n");
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="0.0" stopTime="{stop_time_s:?}" stepSize="{:?}"/>"#,
        settings.communication_step_s
    );
    x.push_str("  <ModelVariables>\n");
    for f in &floats {
        let unit = unit_of(f.unit, f.name)?.modelica;
        let (causality, variability, start) = f.kind;
        let start = start.map_or_else(String::new, |v| format!(r#" start="{v:?}""#));
        let _ = writeln!(
            x,
            r#"    <Float64 name="{}" valueReference="{}" description="{}" causality="{causality}" variability="{variability}" unit="{}"{start}/>"#,
            f.name,
            f.vr,
            esc(f.description),
            esc(unit),
        );
    }
    let _ = writeln!(
        x,
        r#"    <String name="model" valueReference="{VR_MODEL}" description="the catalogue model: {}" causality="parameter" variability="fixed"><Start value="{}"/></String>"#,
        esc(&ModelId::names().join(", ")),
        esc(&settings.model)
    );
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    // Outputs depend on no input directly: an input set now acts over the
    // next step, the outputs change only in fmi3DoStep.
    for (vr, _) in outputs() {
        let _ = writeln!(x, r#"    <Output valueReference="{vr}" dependencies=""/>"#);
    }
    for (vr, _) in outputs() {
        let _ = writeln!(x, r#"    <InitialUnknown valueReference="{vr}"/>"#);
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(x)
}

/// Every Float64 variable in value-reference order.
fn floats(settings: &FmuSettings) -> Vec<Float> {
    let mut v = vec![Float {
        name: "time",
        vr: VR_TIME,
        unit: "s",
        description: "simulation time",
        kind: ("independent", "continuous", None),
    }];
    for (i, input) in INPUTS.iter().enumerate() {
        v.push(Float {
            name: input.name,
            vr: VR_INPUT0 + i as u32,
            unit: TORQUE_UNIT,
            description: input.description,
            kind: ("input", "discrete", Some(0.0)),
        });
    }
    let init = &settings.initial;
    for p in Param::ALL {
        let (name, unit, description) = p.info();
        let start = match p {
            Param::SpeedMps => init.speed_mps,
            Param::RollRad => init.roll_rad,
            Param::SteerRad => init.steer_rad,
            Param::YawRateRadps => init.yaw_rate_radps,
            Param::CommunicationStepS => settings.communication_step_s,
        };
        v.push(Float {
            name,
            vr: p.vr(),
            unit,
            description,
            kind: ("parameter", "fixed", Some(start)),
        });
    }
    for (vr, s) in outputs() {
        v.push(Float {
            name: s.name,
            vr,
            unit: s.unit,
            description: s.description,
            kind: ("output", "continuous", None),
        });
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use compare::scenario::manoeuvre::Initial;
    use compare::signals::SIGNALS;

    fn settings() -> FmuSettings {
        let initial = Initial {
            speed_mps: 15.0,
            roll_rad: 0.0,
            steer_rad: 0.0,
            yaw_rate_radps: 0.0,
        };
        FmuSettings::new(ModelId::Symbolic, initial, 0.01, "")
    }

    /// Reference: the signal table (compare/src/signals.rs), the one list of
    /// the observation. Bug caught: an output missing from the model
    /// description, or its unit or description not the table's.
    #[test]
    fn every_signal_is_an_output_with_its_unit_and_description() {
        let xml = model_description(&settings(), "test", 1.0).unwrap();
        for s in SIGNALS {
            let unit = unit_of(s.unit, s.name).unwrap().modelica;
            let line = xml
                .lines()
                .find(|l| l.contains(&format!(r#"name="{}""#, s.name)))
                .unwrap_or_else(|| panic!("{} missing", s.name));
            assert!(line.contains(&format!(r#"unit="{}""#, esc(unit))), "{line}");
            assert!(line.contains(&esc(s.description)), "{line}");
            assert!(line.contains(r#"causality="output""#), "{line}");
            assert!(xml.contains(&format!(r#"<Unit name="{}">"#, esc(unit))));
        }
    }

    /// Reference: SI, N = kg m s⁻², W = N m s⁻¹. Bug caught: a unit declared
    /// with the wrong base-unit exponents (a tool converting N m as N).
    #[test]
    fn derived_units_have_their_si_exponents() {
        let n = unit_of("N", "").unwrap();
        let nm = unit_of("N m", "").unwrap();
        let w = unit_of("W", "").unwrap();
        assert_eq!((n.kg, n.m, n.s), (1, 1, -2));
        assert_eq!((nm.kg, nm.m - n.m, nm.s), (1, 1, -2));
        assert_eq!((w.kg, w.m, w.s - nm.s), (1, 2, -1));
        assert!(unit_of("furlong", "x").is_err());
    }
}
