//! The FMI 3.0 functions this FMU does not support (model exchange,
//! scheduled execution, event mode, FMU state, other types, derivatives):
//! exported all the same, as the standard asks and importers that bind
//! every symbol need, each logging that it is unsupported and returning
//! fmi3Error.

use std::ffi::{c_int, c_void};

use crate::abi::{Fmi3Instance, with};
use crate::instance::FmuError;
use crate::log::Status;

type Vr = *const u32;

/// Log that `call` is unsupported and return fmi3Error.
///
/// # Safety
/// `instance` is null or an instance of this FMU not yet freed.
unsafe fn refuse(instance: Fmi3Instance, call: &str) -> Status {
    unsafe {
        with(instance, call, |_, _| {
            Err(FmuError {
                status: Status::Error,
                message: "not supported by this FMU (co-simulation without event mode, \
                          Float64 and String variables, no FMU state or derivatives)"
                    .to_string(),
            })
        })
    }
}

macro_rules! unsupported {
    ($($name:ident ( $($arg:ident : $ty:ty),* );)*) => {
        $(
            /// Unsupported: logs so and returns fmi3Error.
            ///
            /// # Safety
            /// `instance` is null or an instance of this FMU not yet freed.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name(instance: Fmi3Instance, $($arg: $ty),*) -> Status {
                unsafe { refuse(instance, stringify!($name)) }
            }
        )*
    };
}

unsupported! {
    fmi3EnterEventMode();
    fmi3EnterStepMode();
    fmi3EnterConfigurationMode();
    fmi3ExitConfigurationMode();
    fmi3EvaluateDiscreteStates();
    fmi3EnterContinuousTimeMode();
    fmi3GetFloat32(_v: Vr, _n: usize, _x: *mut f32, _m: usize);
    fmi3GetInt8(_v: Vr, _n: usize, _x: *mut i8, _m: usize);
    fmi3GetUInt8(_v: Vr, _n: usize, _x: *mut u8, _m: usize);
    fmi3GetInt16(_v: Vr, _n: usize, _x: *mut i16, _m: usize);
    fmi3GetUInt16(_v: Vr, _n: usize, _x: *mut u16, _m: usize);
    fmi3GetInt32(_v: Vr, _n: usize, _x: *mut i32, _m: usize);
    fmi3GetUInt32(_v: Vr, _n: usize, _x: *mut u32, _m: usize);
    fmi3GetInt64(_v: Vr, _n: usize, _x: *mut i64, _m: usize);
    fmi3GetUInt64(_v: Vr, _n: usize, _x: *mut u64, _m: usize);
    fmi3GetBoolean(_v: Vr, _n: usize, _x: *mut bool, _m: usize);
    fmi3GetBinary(_v: Vr, _n: usize, _s: *mut usize, _x: *mut *const u8, _m: usize);
    fmi3GetClock(_v: Vr, _n: usize, _x: *mut bool);
    fmi3SetFloat32(_v: Vr, _n: usize, _x: *const f32, _m: usize);
    fmi3SetInt8(_v: Vr, _n: usize, _x: *const i8, _m: usize);
    fmi3SetUInt8(_v: Vr, _n: usize, _x: *const u8, _m: usize);
    fmi3SetInt16(_v: Vr, _n: usize, _x: *const i16, _m: usize);
    fmi3SetUInt16(_v: Vr, _n: usize, _x: *const u16, _m: usize);
    fmi3SetInt32(_v: Vr, _n: usize, _x: *const i32, _m: usize);
    fmi3SetUInt32(_v: Vr, _n: usize, _x: *const u32, _m: usize);
    fmi3SetInt64(_v: Vr, _n: usize, _x: *const i64, _m: usize);
    fmi3SetUInt64(_v: Vr, _n: usize, _x: *const u64, _m: usize);
    fmi3SetBoolean(_v: Vr, _n: usize, _x: *const bool, _m: usize);
    fmi3SetBinary(_v: Vr, _n: usize, _s: *const usize, _x: *const *const u8, _m: usize);
    fmi3SetClock(_v: Vr, _n: usize, _x: *const bool);
    fmi3GetNumberOfVariableDependencies(_v: u32, _n: *mut usize);
    fmi3GetVariableDependencies(
        _d: u32, _ed: *mut usize, _i: *mut u32, _ei: *mut usize, _k: *mut c_int, _n: usize
    );
    fmi3GetFMUState(_s: *mut *mut c_void);
    fmi3SetFMUState(_s: *mut c_void);
    fmi3FreeFMUState(_s: *mut *mut c_void);
    fmi3SerializedFMUStateSize(_s: *mut c_void, _n: *mut usize);
    fmi3SerializeFMUState(_s: *mut c_void, _b: *mut u8, _n: usize);
    fmi3DeserializeFMUState(_b: *const u8, _n: usize, _s: *mut *mut c_void);
    fmi3GetDirectionalDerivative(
        _u: Vr, _nu: usize, _k: Vr, _nk: usize, _s: *const f64, _ns: usize, _x: *mut f64, _nx: usize
    );
    fmi3GetAdjointDerivative(
        _u: Vr, _nu: usize, _k: Vr, _nk: usize, _s: *const f64, _ns: usize, _x: *mut f64, _nx: usize
    );
    fmi3GetIntervalDecimal(_v: Vr, _n: usize, _x: *mut f64, _q: *mut c_int);
    fmi3GetIntervalFraction(_v: Vr, _n: usize, _c: *mut u64, _r: *mut u64, _q: *mut c_int);
    fmi3GetShiftDecimal(_v: Vr, _n: usize, _x: *mut f64);
    fmi3GetShiftFraction(_v: Vr, _n: usize, _c: *mut u64, _r: *mut u64);
    fmi3SetIntervalDecimal(_v: Vr, _n: usize, _x: *const f64);
    fmi3SetIntervalFraction(_v: Vr, _n: usize, _c: *const u64, _r: *const u64);
    fmi3SetShiftDecimal(_v: Vr, _n: usize, _x: *const f64);
    fmi3SetShiftFraction(_v: Vr, _n: usize, _c: *const u64, _r: *const u64);
    fmi3UpdateDiscreteStates(
        _a: *mut bool, _b: *mut bool, _c: *mut bool, _d: *mut bool, _e: *mut bool, _t: *mut f64
    );
    fmi3CompletedIntegratorStep(_a: bool, _b: *mut bool, _c: *mut bool);
    fmi3SetTime(_t: f64);
    fmi3SetContinuousStates(_x: *const f64, _n: usize);
    fmi3GetContinuousStateDerivatives(_x: *mut f64, _n: usize);
    fmi3GetEventIndicators(_x: *mut f64, _n: usize);
    fmi3GetContinuousStates(_x: *mut f64, _n: usize);
    fmi3GetNominalsOfContinuousStates(_x: *mut f64, _n: usize);
    fmi3GetNumberOfEventIndicators(_n: *mut usize);
    fmi3GetNumberOfContinuousStates(_n: *mut usize);
    fmi3GetOutputDerivatives(_v: Vr, _n: usize, _o: *const i32, _x: *mut f64, _m: usize);
    fmi3ActivateModelPartition(_c: u32, _t: f64);
}
