//! The FMI 3.0 C functions this FMU implements (co-simulation): pointers
//! checked and converted, the call handed to [`Instance`], its error logged
//! and returned as the status. Every entry point catches panics
//! (`catch_unwind`), so no unwinding crosses into the importer: a panic is
//! fmi3Error with a logged message.

use std::any::Any;
use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use crate::instance::{FmuError, Instance};
use crate::log::{LogFn, Logger, Status};
use crate::settings::{SETTINGS_FILE, VEHICLE_FILE};
use crate::variables::ValueRef;

/// `fmi3Instance`.
pub type Fmi3Instance = *mut c_void;

/// `fmi3IntermediateUpdateCallback` (never called: no intermediate update).
pub type IntermediateUpdateFn = unsafe extern "C" fn(
    env: *mut c_void,
    t: f64,
    set_requested: bool,
    get_allowed: bool,
    step_finished: bool,
    can_return_early: bool,
    early_return_requested: *mut bool,
    early_return_time: *mut f64,
);

/// What an `fmi3Instance` points at.
struct Component {
    name: String,
    logger: Logger,
    inner: Instance,
}

fn panic_text(p: &Box<dyn Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string())
}

/// Run `f` on the instance behind `instance`, its error logged and its
/// panic caught; the status to return.
///
/// # Safety
/// `instance` is null or a pointer this library returned and not yet freed.
pub(crate) unsafe fn with(
    instance: Fmi3Instance,
    call: &str,
    f: impl FnOnce(&mut Instance, &Logger) -> Result<Status, FmuError>,
) -> Status {
    if instance.is_null() {
        return Status::Error;
    }
    // SAFETY: the caller's contract (FMI 3.0: an instance from
    // fmi3InstantiateCoSimulation, used from one thread at a time).
    let comp = unsafe { &mut *instance.cast::<Component>() };
    let result = catch_unwind(AssertUnwindSafe(|| f(&mut comp.inner, &comp.logger)));
    let (status, message) = match result {
        Ok(Ok(status)) => return status,
        Ok(Err(e)) => (e.status, e.message),
        Err(p) => (
            Status::Error,
            format!("internal error (please report): {}", panic_text(&p)),
        ),
    };
    comp.logger
        .log(status, &format!("{}: {call}: {message}", comp.name));
    status
}

/// `values[..n]` as a slice; empty when `n` is 0 (the pointer may be null).
///
/// # Safety
/// A non-null `p` points at `n` values.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Result<&'a [T], FmuError> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(FmuError {
            status: Status::Error,
            message: format!("a null array of {n} values"),
        });
    }
    // SAFETY: the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

fn scalars(n_vr: usize, n_values: usize) -> Result<(), FmuError> {
    if n_vr == n_values {
        Ok(())
    } else {
        Err(FmuError {
            status: Status::Error,
            message: format!(
                "{n_vr} value references but {n_values} values (every variable is a scalar)"
            ),
        })
    }
}

/// `fmi3GetVersion`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`: accepted; errors and warnings are always logged.
///
/// # Safety
/// `instance` is null or an instance of this FMU not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: Fmi3Instance,
    _logging_on: bool,
    _n_categories: usize,
    _categories: *const *const c_char,
) -> Status {
    unsafe { with(instance, "fmi3SetDebugLogging", |_, _| Ok(Status::Ok)) }
}

/// A C string as text, or an error naming the argument.
///
/// # Safety
/// A non-null `p` is a NUL-terminated string.
unsafe fn text(p: *const c_char, what: &str) -> Result<String, String> {
    if p.is_null() {
        return Err(format!("{what} is null"));
    }
    // SAFETY: the caller's contract.
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str()
        .map(str::to_string)
        .map_err(|e| format!("{what} is not UTF-8: {e}"))
}

fn read_resource(dir: &str, file: &str) -> Result<String, String> {
    let path = PathBuf::from(dir).join(file);
    std::fs::read_to_string(&path).map_err(|e| format!("resource {}: {e}", path.display()))
}

/// `fmi3InstantiateCoSimulation`: the instance, or null with a logged message.
///
/// # Safety
/// The strings are null or NUL-terminated; `log_message` is null or a
/// valid callback.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    _event_mode_used: bool,
    _early_return_allowed: bool,
    _required_intermediate_variables: *const ValueRef,
    _n_required_intermediate_variables: usize,
    instance_environment: *mut c_void,
    log_message: Option<LogFn>,
    _intermediate_update: Option<IntermediateUpdateFn>,
) -> Fmi3Instance {
    let logger = Logger {
        callback: log_message,
        env: instance_environment,
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller's contract.
        let name = unsafe { text(instance_name, "instanceName") }?;
        let token = unsafe { text(instantiation_token, "instantiationToken") }?;
        let dir = unsafe { text(resource_path, "resourcePath") }?;
        let vehicle = read_resource(&dir, VEHICLE_FILE)?;
        let settings = read_resource(&dir, SETTINGS_FILE)?;
        let inner = Instance::new(&vehicle, &settings, &token).map_err(|e| e.message)?;
        Ok::<_, String>((name, inner))
    }));
    let message = match result {
        Ok(Ok((name, inner))) => {
            let comp = Box::new(Component {
                name,
                logger,
                inner,
            });
            return Box::into_raw(comp).cast::<c_void>();
        }
        Ok(Err(m)) => m,
        Err(p) => format!("internal error (please report): {}", panic_text(&p)),
    };
    logger.log(
        Status::Error,
        &format!("fmi3InstantiateCoSimulation: {message}"),
    );
    std::ptr::null_mut()
}

/// `fmi3FreeInstance`.
///
/// # Safety
/// `instance` is null or an instance of this FMU not yet freed; it is not
/// used again.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: Fmi3Instance) {
    if instance.is_null() {
        return;
    }
    // SAFETY: the caller's contract: a Box this library leaked.
    let comp = unsafe { Box::from_raw(instance.cast::<Component>()) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(comp)));
}

/// `fmi3EnterInitializationMode`.
///
/// # Safety
/// `instance` is null or an instance of this FMU not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: Fmi3Instance,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: bool,
    _stop_time: f64,
) -> Status {
    unsafe {
        with(instance, "fmi3EnterInitializationMode", |i, _| {
            i.enter_initialization(start_time).map(|()| Status::Ok)
        })
    }
}

/// `fmi3ExitInitializationMode`: the model built; its adjustments warned.
///
/// # Safety
/// `instance` is null or an instance of this FMU not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: Fmi3Instance) -> Status {
    unsafe {
        with(instance, "fmi3ExitInitializationMode", |i, log| {
            let warnings = i.exit_initialization()?;
            for w in &warnings {
                log.log(Status::Warning, w);
            }
            Ok(if warnings.is_empty() {
                Status::Ok
            } else {
                Status::Warning
            })
        })
    }
}

/// `fmi3Terminate`.
///
/// # Safety
/// `instance` is null or an instance of this FMU not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: Fmi3Instance) -> Status {
    unsafe {
        with(instance, "fmi3Terminate", |i, _| {
            i.terminate().map(|()| Status::Ok)
        })
    }
}

/// `fmi3Reset`: back to the state after instantiation.
///
/// # Safety
/// `instance` is null or an instance of this FMU not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: Fmi3Instance) -> Status {
    unsafe {
        with(instance, "fmi3Reset", |i, _| {
            i.reset();
            Ok(Status::Ok)
        })
    }
}

/// `fmi3GetFloat64`.
///
/// # Safety
/// `instance` as above; the arrays hold `n_vr` and `n_values` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: Fmi3Instance,
    vrs: *const ValueRef,
    n_vr: usize,
    values: *mut f64,
    n_values: usize,
) -> Status {
    unsafe {
        with(instance, "fmi3GetFloat64", |i, _| {
            scalars(n_vr, n_values)?;
            let vrs = slice(vrs, n_vr)?;
            slice(values.cast_const(), n_values)?;
            for (k, vr) in vrs.iter().enumerate() {
                let v = i.get_float64(*vr)?;
                // SAFETY: `values` holds n_values = n_vr elements (checked non-null).
                *values.add(k) = v;
            }
            Ok(Status::Ok)
        })
    }
}

/// `fmi3SetFloat64`.
///
/// # Safety
/// `instance` as above; the arrays hold `n_vr` and `n_values` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: Fmi3Instance,
    vrs: *const ValueRef,
    n_vr: usize,
    values: *const f64,
    n_values: usize,
) -> Status {
    unsafe {
        with(instance, "fmi3SetFloat64", |i, _| {
            scalars(n_vr, n_values)?;
            let vrs = slice(vrs, n_vr)?;
            let values = slice(values, n_values)?;
            for (vr, v) in vrs.iter().zip(values) {
                i.set_float64(*vr, *v)?;
            }
            Ok(Status::Ok)
        })
    }
}

/// `fmi3GetString`: the strings stay valid until the model is set again.
///
/// # Safety
/// `instance` as above; the arrays hold `n_vr` and `n_values` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetString(
    instance: Fmi3Instance,
    vrs: *const ValueRef,
    n_vr: usize,
    values: *mut *const c_char,
    n_values: usize,
) -> Status {
    unsafe {
        with(instance, "fmi3GetString", |i, _| {
            scalars(n_vr, n_values)?;
            let vrs = slice(vrs, n_vr)?;
            slice(values.cast_const(), n_values)?;
            for (k, vr) in vrs.iter().enumerate() {
                let s = i.get_string(*vr)?.as_ptr();
                // SAFETY: `values` holds n_values = n_vr elements (checked non-null).
                *values.add(k) = s;
            }
            Ok(Status::Ok)
        })
    }
}

/// `fmi3SetString`.
///
/// # Safety
/// `instance` as above; the arrays hold `n_vr` and `n_values` elements,
/// each string null or NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetString(
    instance: Fmi3Instance,
    vrs: *const ValueRef,
    n_vr: usize,
    values: *const *const c_char,
    n_values: usize,
) -> Status {
    unsafe {
        with(instance, "fmi3SetString", |i, _| {
            scalars(n_vr, n_values)?;
            let vrs = slice(vrs, n_vr)?;
            let values = slice(values, n_values)?;
            for (vr, v) in vrs.iter().zip(values) {
                let s = text(*v, "value").map_err(|message| FmuError {
                    status: Status::Error,
                    message,
                })?;
                i.set_string(*vr, &s)?;
            }
            Ok(Status::Ok)
        })
    }
}

/// `fmi3DoStep`: one fixed step; a model failure is fmi3Discard with
/// `terminateSimulation` set, a step after it fmi3Error.
///
/// # Safety
/// `instance` as above; the out-pointers are null or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: Fmi3Instance,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: bool,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> Status {
    unsafe {
        with(instance, "fmi3DoStep", |i, _| {
            let result = i.do_step(current_communication_point, communication_step_size);
            let discard = matches!(&result, Err(e) if e.status == Status::Discard);
            for (p, v) in [
                (event_handling_needed, false),
                (terminate_simulation, discard),
                (early_return, false),
            ] {
                if !p.is_null() {
                    // SAFETY: the caller's contract.
                    *p = v;
                }
            }
            if !last_successful_time.is_null() {
                // SAFETY: the caller's contract.
                *last_successful_time = i.time_s();
            }
            result.map(|()| Status::Ok)
        })
    }
}

/// `fmi3InstantiateModelExchange`: this FMU is co-simulation only (null,
/// with a logged message).
///
/// # Safety
/// `log_message` is null or a valid callback.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instance_name: *const c_char,
    _instantiation_token: *const c_char,
    _resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    instance_environment: *mut c_void,
    log_message: Option<LogFn>,
) -> Fmi3Instance {
    refuse_instantiation(instance_environment, log_message, "model exchange")
}

/// `fmi3InstantiateScheduledExecution`: co-simulation only (null, logged).
///
/// # Safety
/// `log_message` is null or a valid callback.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: *const c_char,
    _instantiation_token: *const c_char,
    _resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    instance_environment: *mut c_void,
    log_message: Option<LogFn>,
    _clock_update: *const c_void,
    _lock_preemption: *const c_void,
    _unlock_preemption: *const c_void,
) -> Fmi3Instance {
    refuse_instantiation(instance_environment, log_message, "scheduled execution")
}

fn refuse_instantiation(env: *mut c_void, log: Option<LogFn>, kind: &str) -> Fmi3Instance {
    let logger = Logger { callback: log, env };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        logger.log(
            Status::Error,
            &format!("this FMU is co-simulation only; {kind} is not supported"),
        );
    }));
    std::ptr::null_mut()
}
