//! The C types of the FMI 2.0 headers, as the importer names them.
//!
//! They are `fmi2-sys`'s, the one definition shared with the export glue; that crate assumes
//! only the standard's `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h`, so the master loads
//! FMUs that any tool built. Enums that come back from the FMU (`fmi2Status`) are `c_int`, so
//! an FMU that returns an out-of-range value cannot cause undefined behaviour. Strings follow
//! `fmi2-sys`'s one NUL policy (`fmi2_sys::c_string`, `fmi2_sys::str_from_ptr`).

pub(crate) use fmi2_sys::functions::{
    fmi2ComponentCallTYPE as ComponentCall, fmi2DeSerializeFMUstateTYPE as DeSerializeFmuState,
    fmi2DoStepTYPE as DoStep, fmi2FreeFMUstateTYPE as FreeFmuState,
    fmi2FreeInstanceTYPE as FreeInstance, fmi2GetBooleanStatusTYPE as GetBooleanStatus,
    fmi2GetBooleanTYPE as GetBoolean, fmi2GetDirectionalDerivativeTYPE as GetDirectionalDerivative,
    fmi2GetFMUstateTYPE as GetFmuState, fmi2GetIntegerStatusTYPE as GetIntegerStatus,
    fmi2GetIntegerTYPE as GetInteger, fmi2GetRealOutputDerivativesTYPE as GetRealOutputDerivatives,
    fmi2GetRealStatusTYPE as GetRealStatus, fmi2GetRealTYPE as GetReal,
    fmi2GetStatusTYPE as GetStatus, fmi2GetStringStatusTYPE as GetStringStatus,
    fmi2GetStringTYPE as GetString, fmi2GetTypesPlatformTYPE as GetTypesPlatform,
    fmi2GetVersionTYPE as GetVersion, fmi2InstantiateTYPE as Instantiate,
    fmi2SerializeFMUstateTYPE as SerializeFmuState,
    fmi2SerializedFMUstateSizeTYPE as SerializedFmuStateSize, fmi2SetBooleanTYPE as SetBoolean,
    fmi2SetDebugLoggingTYPE as SetDebugLogging, fmi2SetFMUstateTYPE as SetFmuState,
    fmi2SetIntegerTYPE as SetInteger, fmi2SetRealInputDerivativesTYPE as SetRealInputDerivatives,
    fmi2SetRealTYPE as SetReal, fmi2SetStringTYPE as SetString,
    fmi2SetupExperimentTYPE as SetupExperiment,
};
pub(crate) use fmi2_sys::{
    fmi2Boolean as Boolean, fmi2CallbackFunctions as CallbackFunctions,
    fmi2CoSimulation as CO_SIMULATION, fmi2LastSuccessfulTime as LAST_SUCCESSFUL_TIME,
    fmi2Terminated as TERMINATED,
};
