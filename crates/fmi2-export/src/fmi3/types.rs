//! The C types of the FMI 3.0 standard (fmi3PlatformTypes.h,
//! fmi3FunctionTypes.h), with the layout a master compiled against the
//! standard's headers expects. As in `fmi2::types`, enums a master passes
//! are plain integers, callbacks are `Option`s of function pointers.

use std::ffi::{c_char, c_int, c_void};

pub type Fmi3Instance = *mut c_void;
pub type Fmi3InstanceEnvironment = *mut c_void;
pub type Fmi3FmuState = *mut c_void;
pub type Fmi3ValueReference = u32;
pub type Fmi3Float32 = f32;
pub type Fmi3Float64 = f64;
pub type Fmi3Int8 = i8;
pub type Fmi3UInt8 = u8;
pub type Fmi3Int16 = i16;
pub type Fmi3UInt16 = u16;
pub type Fmi3Int32 = i32;
pub type Fmi3UInt32 = u32;
pub type Fmi3Int64 = i64;
pub type Fmi3UInt64 = u64;
/// `fmi3Boolean` is C99 `bool` (one byte), unlike FMI 2.0's int. Read from
/// a master as a byte: any non-zero byte is true (a Rust `bool` holding 2
/// would be undefined behaviour).
pub type Fmi3Boolean = bool;
/// What the layer reads where a master passes an `fmi3Boolean` by value or
/// in an array: the byte, not a Rust `bool`.
pub type Fmi3BooleanByte = u8;
pub type Fmi3Char = c_char;
pub type Fmi3String = *const c_char;
pub type Fmi3Byte = u8;
pub type Fmi3Binary = *const u8;
pub type Fmi3Clock = bool;
/// `fmi3Status`: fmi3OK = 0 ... fmi3Fatal = 4, the numbers of fmi2's.
pub type Fmi3Status = c_int;
pub type Fmi3DependencyKind = c_int;
pub type Fmi3IntervalQualifier = c_int;

/// `fmi3LogMessageCallback`: not variadic (unlike FMI 2.0's logger).
pub type Fmi3LogMessageCallback = unsafe extern "C" fn(
    env: Fmi3InstanceEnvironment,
    status: Fmi3Status,
    category: Fmi3String,
    message: Fmi3String,
);

/// `fmi3IntermediateUpdateCallback` (accepted, never called: the FMU does
/// not provide intermediate updates).
pub type Fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    env: Fmi3InstanceEnvironment,
    intermediate_update_time: Fmi3Float64,
    intermediate_variable_set_requested: Fmi3BooleanByte,
    intermediate_variable_get_allowed: Fmi3BooleanByte,
    intermediate_step_finished: Fmi3BooleanByte,
    can_return_early: Fmi3BooleanByte,
    early_return_requested: *mut Fmi3Boolean,
    early_return_time: *mut Fmi3Float64,
);
pub type Fmi3ClockUpdateCallback = unsafe extern "C" fn(env: Fmi3InstanceEnvironment);
pub type Fmi3LockPreemptionCallback = unsafe extern "C" fn();
pub type Fmi3UnlockPreemptionCallback = unsafe extern "C" fn();

/// Returned by fmi3GetVersion (the header's `fmi3Version`).
pub const VERSION: &std::ffi::CStr = c"3.0";

/// An opaque pointer type the functions that need none of ours take.
pub type Opaque = *mut c_void;

#[cfg(test)]
mod tests {
    #[test]
    fn boolean_is_one_byte() {
        assert_eq!(std::mem::size_of::<super::Fmi3Boolean>(), 1);
        assert_eq!(std::mem::size_of::<super::Fmi3BooleanByte>(), 1);
    }
}
