//! One FMU instance: the FMI 3.0 co-simulation state machine over the
//! catalogue's [`StepPlant`] (built by `StepPlant::new` from the vehicle and
//! the start parameters, as every entry point builds a model), in safe
//! Rust; `abi` only converts pointers. Every refusal is an [`FmuError`]
//! with the status to return and the message to log.

use std::ffi::CString;
use std::path::Path;

use compare::catalogue::{Setup, StepError, start_manoeuvre};
use compare::plant::Inputs;
use compare::scenario::manoeuvre::Initial;
use compare::signals::SIGNALS;
use compare::{ModelId, StepPlant};
use vehicle::Vehicle;

use crate::log::Status;
use crate::settings::{FmuSettings, check_step};
use crate::variables::{INPUTS, Param, ValueRef, Variable};

/// A call refused or a step failed: the status and the message to log.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuError {
    /// fmi3Error or fmi3Discard.
    pub status: Status,
    /// What happened, naming the variable, value and rule.
    pub message: String,
}

fn error(message: impl Into<String>) -> FmuError {
    FmuError {
        status: Status::Error,
        message: message.into(),
    }
}

/// The instance's state (FMI 3.0 §4.2, co-simulation without event mode).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// After instantiation or reset: parameters may be set.
    Instantiated,
    /// Between enter and exit initialization: parameters and inputs may be set.
    Initialization,
    /// Stepping.
    Step,
    /// After fmi3Terminate.
    Terminated,
}

/// Relative tolerance of a communication point or step size against the
/// FMU's own (an importer's `t + h` loses a few ulps; a step is always
/// exactly the fixed step) [-].
pub const STEP_MATCH_REL: f64 = 1e-6;

/// An FMU instance.
pub struct Instance {
    vehicle: Vehicle,
    settings: FmuSettings,
    model: ModelId,
    model_c: CString,
    initial: Initial,
    step_s: f64,
    inputs: Inputs,
    phase: Phase,
    plant: Option<StepPlant>,
    start_time_s: f64,
    /// Completed steps since the start [-].
    steps: u64,
}

impl Instance {
    /// An instance of the FMU whose resources hold `vehicle_text` and
    /// `settings_text`; `token` must be the model description's.
    pub fn new(vehicle_text: &str, settings_text: &str, token: &str) -> Result<Self, FmuError> {
        let settings = FmuSettings::parse(settings_text, crate::settings::SETTINGS_FILE)
            .map_err(|e| error(e.to_string()))?;
        if settings.instantiation_token != token {
            return Err(error(format!(
                "instantiation token `{token}` is not this FMU's `{}`",
                settings.instantiation_token
            )));
        }
        let vehicle =
            Vehicle::from_toml_str(vehicle_text, Path::new(crate::settings::VEHICLE_FILE))
                .map_err(|e| error(e.to_string()))?;
        let model = settings.model_id().map_err(|e| error(e.to_string()))?;
        let mut inst = Self {
            vehicle,
            model,
            model_c: CString::default(),
            initial: settings.initial,
            step_s: settings.communication_step_s,
            settings,
            inputs: Inputs::default(),
            phase: Phase::Instantiated,
            plant: None,
            start_time_s: 0.0,
            steps: 0,
        };
        inst.reset();
        Ok(inst)
    }

    /// Back to the state after instantiation (start values, no plant).
    pub fn reset(&mut self) {
        self.model = self.settings.model_id().unwrap_or(ModelId::Symbolic);
        self.model_c = CString::new(self.model.name()).unwrap_or_default();
        self.initial = self.settings.initial;
        self.step_s = self.settings.communication_step_s;
        self.inputs = Inputs::default();
        self.phase = Phase::Instantiated;
        self.plant = None;
        self.start_time_s = 0.0;
        self.steps = 0;
    }

    /// The state.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// fmi3EnterInitializationMode at `start_time_s` [s].
    pub fn enter_initialization(&mut self, start_time_s: f64) -> Result<(), FmuError> {
        self.expect(&[Phase::Instantiated], "fmi3EnterInitializationMode")?;
        if !start_time_s.is_finite() {
            return Err(error(format!("startTime = {start_time_s} is not finite")));
        }
        self.start_time_s = start_time_s;
        self.phase = Phase::Initialization;
        Ok(())
    }

    /// fmi3ExitInitializationMode: the plant built; its warnings returned.
    pub fn exit_initialization(&mut self) -> Result<Vec<String>, FmuError> {
        self.expect(&[Phase::Initialization], "fmi3ExitInitializationMode")?;
        self.ensure_plant()?;
        self.phase = Phase::Step;
        Ok(self
            .plant
            .as_ref()
            .map(StepPlant::warnings)
            .unwrap_or_default())
    }

    /// fmi3Terminate.
    pub fn terminate(&mut self) -> Result<(), FmuError> {
        self.expect(&[Phase::Step], "fmi3Terminate")?;
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// The plant of the current parameters, built if not yet.
    fn ensure_plant(&mut self) -> Result<&StepPlant, FmuError> {
        if self.plant.is_none() {
            check_step("<fmu>", self.step_s).map_err(|e| error(e.to_string()))?;
            let start = start_manoeuvre(self.initial, None);
            let plant = StepPlant::new(self.model, &self.vehicle, Setup::default(), start)
                .map_err(|e| error(format!("model {}: {e}", self.model.name())))?;
            self.plant = Some(plant);
        }
        self.plant.as_ref().ok_or_else(|| error("no plant"))
    }

    fn expect(&self, phases: &[Phase], call: &str) -> Result<(), FmuError> {
        if phases.contains(&self.phase) {
            Ok(())
        } else {
            Err(error(format!(
                "{call} is not allowed in state {:?} (allowed in {phases:?})",
                self.phase
            )))
        }
    }

    fn variable(vr: ValueRef) -> Result<Variable, FmuError> {
        Variable::of(vr).ok_or_else(|| {
            error(format!(
                "value reference {vr} names no variable of this FMU (0..={})",
                crate::variables::last_vr()
            ))
        })
    }

    /// fmi3GetFloat64 of one value reference.
    pub fn get_float64(&mut self, vr: ValueRef) -> Result<f64, FmuError> {
        match Self::variable(vr)? {
            Variable::Time => Ok(self.time_s()),
            Variable::Input(i) => Ok(self.inputs_array()[i]),
            Variable::Param(p) => Ok(self.param(p)),
            Variable::Model => Err(error(format!(
                "value reference {vr} is the String `model`: use fmi3GetString"
            ))),
            Variable::Output(i) => {
                if self.phase == Phase::Instantiated {
                    return Err(error(format!(
                        "output {} is available from initialization mode on",
                        SIGNALS[i].name
                    )));
                }
                let obs = self.ensure_plant()?.observe();
                Ok((SIGNALS[i].get)(&obs))
            }
        }
    }

    /// fmi3SetFloat64 of one value reference.
    pub fn set_float64(&mut self, vr: ValueRef, value: f64) -> Result<(), FmuError> {
        match Self::variable(vr)? {
            Variable::Input(i) => {
                self.expect(&[Phase::Initialization, Phase::Step], "setting an input")?;
                if !value.is_finite() {
                    return Err(error(format!(
                        "input {} = {value} is not finite; the input keeps {}",
                        INPUTS[i].name,
                        self.inputs_array()[i]
                    )));
                }
                match i {
                    0 => self.inputs.tau_rear = value,
                    1 => self.inputs.tau_front = value,
                    _ => self.inputs.tau_steer = value,
                }
                Ok(())
            }
            Variable::Param(p) => {
                let (name, unit, _) = p.info();
                self.expect(
                    &[Phase::Instantiated, Phase::Initialization],
                    &format!("setting parameter {name}"),
                )?;
                if !value.is_finite() {
                    return Err(error(format!(
                        "parameter {name} = {value} {unit} is not finite"
                    )));
                }
                match p {
                    Param::SpeedMps => self.initial.speed_mps = value,
                    Param::RollRad => self.initial.roll_rad = value,
                    Param::SteerRad => self.initial.steer_rad = value,
                    Param::YawRateRadps => self.initial.yaw_rate_radps = value,
                    Param::CommunicationStepS => self.step_s = value,
                }
                self.plant = None;
                Ok(())
            }
            Variable::Time => Err(error(format!("value reference {vr} (time) cannot be set"))),
            Variable::Model => Err(error(format!(
                "value reference {vr} is the String `model`: use fmi3SetString"
            ))),
            Variable::Output(i) => Err(error(format!(
                "value reference {vr} is output {}, which cannot be set",
                SIGNALS[i].name
            ))),
        }
    }

    /// fmi3GetString: the model's name (valid until the next call that changes it).
    pub fn get_string(&self, vr: ValueRef) -> Result<&CString, FmuError> {
        match Self::variable(vr)? {
            Variable::Model => Ok(&self.model_c),
            _ => Err(error(format!(
                "value reference {vr} is not a String variable"
            ))),
        }
    }

    /// fmi3SetString: the model, by its catalogue name.
    pub fn set_string(&mut self, vr: ValueRef, value: &str) -> Result<(), FmuError> {
        if Self::variable(vr)? != Variable::Model {
            return Err(error(format!(
                "value reference {vr} is not a String variable"
            )));
        }
        self.expect(
            &[Phase::Instantiated, Phase::Initialization],
            "setting parameter model",
        )?;
        self.model =
            ModelId::from_name(value).map_err(|e| error(format!("parameter model: {e}")))?;
        self.model_c = CString::new(self.model.name()).unwrap_or_default();
        self.plant = None;
        Ok(())
    }

    /// fmi3DoStep from `t_s` over `h_s` [s]: exactly one fixed step.
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<(), FmuError> {
        self.expect(&[Phase::Step], "fmi3DoStep")?;
        let step = self.step_s;
        let tol = STEP_MATCH_REL * step;
        // A NaN is within nothing: refused.
        let step_ok = (h_s - step).abs() <= tol;
        if !step_ok {
            return Err(error(format!(
                "communicationStepSize = {h_s} s is not this FMU's fixed step \
                 communication_step_s = {step} s (within {STEP_MATCH_REL} relative)"
            )));
        }
        let now = self.time_s();
        let point_ok = (t_s - now).abs() <= tol;
        if !point_ok {
            return Err(error(format!(
                "currentCommunicationPoint = {t_s} s is not the FMU's time {now} s"
            )));
        }
        let inputs = self.inputs;
        let plant = self
            .plant
            .as_mut()
            .ok_or_else(|| error("fmi3DoStep before the model was built"))?;
        let was_failed = plant.failure().is_some();
        match plant.advance(&inputs, step) {
            Ok(()) => {
                self.steps += 1;
                Ok(())
            }
            Err(StepError::Input(e)) => Err(error(format!("step refused: {e}"))),
            Err(StepError::Failed(f)) if was_failed => Err(error(format!(
                "fmi3DoStep after the model failed ({}: {}); fmi3Reset to start over",
                f.status.word(),
                f.message
            ))),
            Err(StepError::Failed(f)) => Err(FmuError {
                status: Status::Discard,
                message: format!(
                    "the model failed in the step from t = {now} s: {} ({})",
                    f.status.word(),
                    f.message
                ),
            }),
        }
    }

    /// The FMU's time: the start plus the completed fixed steps [s].
    pub fn time_s(&self) -> f64 {
        self.start_time_s + self.steps as f64 * self.step_s
    }

    fn inputs_array(&self) -> [f64; 3] {
        [
            self.inputs.tau_rear,
            self.inputs.tau_front,
            self.inputs.tau_steer,
        ]
    }

    fn param(&self, p: Param) -> f64 {
        match p {
            Param::SpeedMps => self.initial.speed_mps,
            Param::RollRad => self.initial.roll_rad,
            Param::SteerRad => self.initial.steer_rad,
            Param::YawRateRadps => self.initial.yaw_rate_radps,
            Param::CommunicationStepS => self.step_s,
        }
    }
}
