//! The master's side of the FMI 2.0 C ABI, for a unit's own tests.
//!
//! A unit's ABI tests must run inside the unit's crate (two FMU rlibs in one test binary
//! clash on the `fmi2*` symbols), so each test binary reaches its unit through the function
//! pointers of its `fmi2_functions` module: [`fmu!`] collects them into [`Functions`] and
//! [`Fmu`] adds the parsed modelDescription. Every call goes through a C function pointer
//! with C types, exactly as a tool calls the shared library. [`Master`] is one master with a
//! recording logger. The helpers panic with the logged messages when a call that must succeed
//! does not; the raw variants return the status for tests that expect a refusal.
//!
//! The helpers take the raw `fmi2Component` as a tool holds it (the tests pass null, freed or
//! foreign handles on purpose, to see the glue refuse them), so they are safe functions over
//! a raw pointer: this dev-only crate's contract is that a handle comes from this FMU's
//! [`Master::instantiate`] or is one the test wants refused.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

/// A struct `$name` of C function pointers and the exported macro `$collect!` that fills it
/// from a unit's export module and parses its XML into a `$fmu` (the `$` of the inner macro
/// is passed as the first token, as nested macros need).
macro_rules! c_functions {
    ($d:tt $collect:ident: $fmu:ident($name:ident) { $($field:ident: $ty:ty,)* }) => {
        /// The exported functions of one unit, as C function pointers.
        #[derive(Clone, Copy)]
        #[allow(missing_docs)]
        pub struct $name {
            $(pub $field: $ty,)*
        }

        /// The unit whose export module is `$functions` (an identifier in scope) and whose
        /// `modelDescription.xml` text is `$xml`.
        #[macro_export]
        macro_rules! $collect {
            ($d functions:ident, $d xml:expr) => {
                $d crate::$fmu::new(
                    $d crate::$name { $($field: $d functions::$field,)* },
                    &$d xml,
                )
            };
        }
    };
}

/// `new` (the unit of these functions and this `modelDescription.xml`, which must parse),
/// `vr` (the value reference of a variable name, which must exist, read from the variable
/// `$v` by `$vr`) and `vrs` (those of several names) of a harness's `Fmu` type.
macro_rules! lookups {
    ($functions:ty, |$v:ident| $vr:expr) => {
        /// The unit of these functions and this `modelDescription.xml`.
        ///
        /// # Panics
        /// If the XML does not parse.
        pub fn new(f: $functions, xml: &str) -> Self {
            let description = ModelDescription::from_xml(xml).expect("the modelDescription parses");
            Self { f, description }
        }

        /// The value reference of a variable name.
        pub fn vr(&self, name: &str) -> u32 {
            let model = &self.description.model_name;
            let $v = self.description.variable(name);
            let $v = $v.unwrap_or_else(|| panic!("{model}: no variable {name}"));
            $vr
        }

        /// The value references of names.
        pub fn vrs(&self, names: &[&str]) -> Vec<u32> {
            names.iter().map(|n| self.vr(n)).collect()
        }
    };
}

/// The FMU-state calls of a harness's `Fmu` type: `$set` (restore a state: the status),
/// `free_state` (must succeed and null the slot), `serialize` (the bytes of a state, which
/// must succeed), `deserialize` (bytes into `*state`: the status) and `restore_bytes`, for the version's
/// handle, state, byte and status types.
macro_rules! state_calls {
    ($handle:ty, $state:ty, $byte:ty, $status:ty, $ok:expr, $set:ident) => {
        /// `SetFMUState`: the status.
        pub fn $set(&self, c: $handle, state: $state) -> $status {
            // SAFETY: `state` is null or a live state of this unit (the unit checks null).
            unsafe { (self.f.set_fmu_state)(c, state) }
        }

        /// `FreeFMUState`, which must succeed and null the slot.
        pub fn free_state(&self, c: $handle, state: &mut $state) {
            // SAFETY: a slot holding null or a live state of this unit.
            assert_eq!(unsafe { (self.f.free_fmu_state)(c, state) }, $ok);
            assert!(state.is_null());
        }

        /// `SerializedFMUStateSize` and `SerializeFMUState`: the bytes of a state.
        pub fn serialize(&self, c: $handle, state: $state) -> Vec<$byte> {
            let mut size = 0usize;
            // SAFETY: a live state of this unit, a writable size, a buffer of that size.
            unsafe {
                assert_eq!((self.f.serialized_fmu_state_size)(c, state, &mut size), $ok);
                let mut bytes = vec![0 as $byte; size];
                let status = (self.f.serialize_fmu_state)(c, state, bytes.as_mut_ptr(), size);
                assert_eq!(status, $ok);
                bytes
            }
        }

        /// `DeserializeFMUState` of `bytes` into `*state`: the status.
        pub fn deserialize(&self, c: $handle, bytes: &[$byte], state: &mut $state) -> $status {
            // SAFETY: the slice gives pointer and length; the slot holds null or a live state.
            unsafe { (self.f.deserialize_fmu_state)(c, bytes.as_ptr(), bytes.len(), state) }
        }

        /// `bytes` deserialized into a fresh slot, restored in `c` and freed, each call of
        /// which must succeed: an instance continuing from a serialized state.
        pub fn restore_bytes(&self, c: $handle, bytes: &[$byte]) {
            let mut state = std::ptr::null_mut();
            assert_eq!(self.deserialize(c, bytes, &mut state), $ok);
            assert_eq!(self.$set(c, state), $ok);
            self.free_state(c, &mut state);
        }
    };
}

pub mod alloc_count;
pub mod dummy;
pub mod fmi3;
pub mod mutate;
pub mod states;
pub mod step_cost;

pub use fmi3::{Fmu3, Functions3};

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

use fmi2_logger::LogBook;
use fmi2_schema::{LogCategories, ModelDescription};
use fmi2_sys::functions::*;
use fmi2_sys::*;

c_functions! {$ fmu: Fmu(Functions) {
    get_types_platform: fmi2GetTypesPlatformTYPE,
    get_version: fmi2GetVersionTYPE,
    set_debug_logging: fmi2SetDebugLoggingTYPE,
    instantiate: fmi2InstantiateTYPE,
    free_instance: fmi2FreeInstanceTYPE,
    setup_experiment: fmi2SetupExperimentTYPE,
    enter_initialization_mode: fmi2ComponentCallTYPE,
    exit_initialization_mode: fmi2ComponentCallTYPE,
    terminate: fmi2ComponentCallTYPE,
    reset: fmi2ComponentCallTYPE,
    get_real: fmi2GetRealTYPE,
    get_integer: fmi2GetIntegerTYPE,
    get_boolean: fmi2GetBooleanTYPE,
    set_real: fmi2SetRealTYPE,
    set_integer: fmi2SetIntegerTYPE,
    set_boolean: fmi2SetBooleanTYPE,
    get_fmu_state: fmi2GetFMUstateTYPE,
    set_fmu_state: fmi2SetFMUstateTYPE,
    free_fmu_state: fmi2FreeFMUstateTYPE,
    serialized_fmu_state_size: fmi2SerializedFMUstateSizeTYPE,
    serialize_fmu_state: fmi2SerializeFMUstateTYPE,
    deserialize_fmu_state: fmi2DeSerializeFMUstateTYPE,
    do_step: fmi2DoStepTYPE,
}}

/// The names of the `<LogCategories>` a description declares, in order.
pub fn log_category_names(description: &ModelDescription) -> Vec<&str> {
    LogCategories::names(&description.log_categories).collect()
}

/// One unit: its C functions and its modelDescription.
pub struct Fmu {
    /// The C functions.
    pub f: Functions,
    /// The parsed modelDescription.
    pub description: ModelDescription,
}

impl Fmu {
    lookups!(Functions, |v| v.value_reference);

    /// `generated` (the unit's own description) breaks no FMI 2.0 rule and is what its
    /// XML reads back to.
    pub fn assert_legal_and_read_back(&self, generated: &ModelDescription) {
        assert_eq!(generated.problems(), vec![]);
        assert_eq!(
            &self.description, generated,
            "the XML reads back to the same description"
        );
    }

    /// The value references of `prefix[1]` … `prefix[count]`.
    pub fn array(&self, prefix: &str, count: usize) -> Vec<u32> {
        (1..=count)
            .map(|i| self.vr(&format!("{prefix}[{i}]")))
            .collect()
    }

    /// A master with a fresh recording logger and one Co-Simulation instance it made.
    pub fn instance(&self) -> (Master<'_>, fmi2Component) {
        let master = self.master();
        let c = master.instantiate();
        (master, c)
    }

    /// A master with a fresh recording logger.
    pub fn master(&self) -> Master<'_> {
        Master {
            fmu: self,
            book: LogBook::new(),
        }
    }

    /// `fmi2GetReal`: the status and the values.
    pub fn get_real(&self, c: fmi2Component, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of the same length `n`; `c` is the caller's live instance.
        let status = unsafe { (self.f.get_real)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (status, out)
    }

    /// `fmi2GetReal` into `out` (one slot per value reference), without allocating: the
    /// status.
    pub fn get_real_into(&self, c: fmi2Component, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        assert_eq!(vrs.len(), out.len(), "one slot per value reference");
        // SAFETY: arrays of the same length `n`; `c` is the caller's live instance.
        unsafe { (self.f.get_real)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }

    /// `fmi2GetReal`, which must succeed.
    pub fn real(&self, c: fmi2Component, vrs: &[u32]) -> Vec<f64> {
        let (status, values) = self.get_real(c, vrs);
        assert_eq!(status, fmi2OK, "fmi2GetReal of {vrs:?}");
        values
    }

    /// `fmi2GetReal` by names, which must succeed.
    pub fn real_by_name(&self, c: fmi2Component, names: &[&str]) -> Vec<f64> {
        self.real(c, &self.vrs(names))
    }

    /// `fmi2GetInteger` of one variable, which must succeed.
    pub fn integer(&self, c: fmi2Component, name: &str) -> i32 {
        let mut value = 0;
        // SAFETY: one value reference, one slot.
        let status = unsafe { (self.f.get_integer)(c, &self.vr(name), 1, &mut value) };
        assert_eq!(status, fmi2OK, "fmi2GetInteger of {name}");
        value
    }

    /// `fmi2SetReal` with `n = vrs.len()`: the status. The lengths must agree.
    pub fn set_real(&self, c: fmi2Component, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        // SAFETY: arrays of the same length `n`; `c` is the caller's live instance.
        unsafe { (self.f.set_real)(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    /// `fmi2SetReal`, which must succeed.
    pub fn set(&self, c: fmi2Component, vrs: &[u32], values: &[f64]) {
        assert_eq!(
            self.set_real(c, vrs, values),
            fmi2OK,
            "fmi2SetReal of {vrs:?}"
        );
    }

    /// `fmi2SetReal` by names, which must succeed.
    pub fn set_by_name(&self, c: fmi2Component, names: &[&str], values: &[f64]) {
        self.set(c, &self.vrs(names), values);
    }

    /// `fmi2SetInteger` of one variable: the status.
    pub fn set_integer(&self, c: fmi2Component, name: &str, value: i32) -> fmi2Status {
        // SAFETY: one value reference, one value.
        unsafe { (self.f.set_integer)(c, &self.vr(name), 1, &value) }
    }

    /// `fmi2SetBoolean` of one variable: the status.
    pub fn set_boolean(&self, c: fmi2Component, name: &str, value: bool) -> fmi2Status {
        let value = fmi2Boolean::from(value);
        // SAFETY: one value reference, one value.
        unsafe { (self.f.set_boolean)(c, &self.vr(name), 1, &value) }
    }

    /// `fmi2SetupExperiment` at t = 0 and `fmi2EnterInitializationMode`, which must succeed.
    pub fn enter_initialization(&self, c: fmi2Component) {
        // SAFETY: `c` is the caller's live instance.
        unsafe {
            assert_eq!((self.f.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!((self.f.enter_initialization_mode)(c), fmi2OK);
        }
    }

    /// `fmi2ExitInitializationMode`: the status.
    pub fn exit_initialization(&self, c: fmi2Component) -> fmi2Status {
        // SAFETY: `c` is the caller's live instance.
        unsafe { (self.f.exit_initialization_mode)(c) }
    }

    /// Set up, enter and exit initialization: the status of the exit.
    pub fn try_initialize(&self, c: fmi2Component) -> fmi2Status {
        self.enter_initialization(c);
        self.exit_initialization(c)
    }

    /// Set up, enter and exit initialization, which must succeed.
    pub fn initialize(&self, c: fmi2Component) {
        assert_eq!(self.try_initialize(c), fmi2OK, "fmi2ExitInitializationMode");
    }

    /// `fmi2DoStep` (no prior FMU-state set): the status.
    pub fn do_step(&self, c: fmi2Component, t: f64, h: f64) -> fmi2Status {
        // SAFETY: `c` is the caller's live instance.
        unsafe { (self.f.do_step)(c, t, h, fmi2True) }
    }

    /// `fmi2DoStep`, which must succeed.
    pub fn step(&self, c: fmi2Component, t: f64, h: f64) {
        assert_eq!(
            self.do_step(c, t, h),
            fmi2OK,
            "fmi2DoStep at t = {t}, h = {h}"
        );
    }

    /// `fmi2Reset`: the status.
    pub fn reset(&self, c: fmi2Component) -> fmi2Status {
        // SAFETY: `c` is the caller's live instance.
        unsafe { (self.f.reset)(c) }
    }

    /// `fmi2FreeInstance`; `c` is invalid afterwards.
    pub fn free(&self, c: fmi2Component) {
        // SAFETY: the caller's live instance, not used afterwards.
        unsafe { (self.f.free_instance)(c) }
    }

    /// `fmi2GetFMUstate` into `*state` (null: a new state), which must succeed.
    pub fn get_state(&self, c: fmi2Component, state: &mut fmi2FMUstate) {
        // SAFETY: a writable slot holding null or a state of this unit.
        assert_eq!(unsafe { (self.f.get_fmu_state)(c, state) }, fmi2OK);
    }

    /// A new saved state of `c`.
    pub fn save(&self, c: fmi2Component) -> fmi2FMUstate {
        let mut state = null_mut();
        self.get_state(c, &mut state);
        state
    }

    state_calls!(
        fmi2Component,
        fmi2FMUstate,
        fmi2Byte,
        fmi2Status,
        fmi2OK,
        set_state
    );

    /// `fmi2SetDebugLogging` for the named categories (none: all): the status.
    pub fn set_debug_logging(
        &self,
        c: fmi2Component,
        on: bool,
        categories: &[&CStr],
    ) -> fmi2Status {
        let names: Vec<fmi2String> = categories.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: `names.len()` valid strings that outlive the call.
        unsafe { (self.f.set_debug_logging)(c, fmi2Boolean::from(on), names.len(), names.as_ptr()) }
    }
}

/// One master: a recording logger and the instances it creates.
pub struct Master<'a> {
    fmu: &'a Fmu,
    /// Every message the unit logged.
    pub book: LogBook,
}

impl Master<'_> {
    /// Callbacks carrying this master's logger.
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        fmi2CallbackFunctions::with_logger(Some(self.book.callback()), self.book.environment())
    }

    /// `fmi2Instantiate` with this `fmuType` (a raw C int) and GUID, debug logging off:
    /// the component, null when refused.
    pub fn instantiate_with(&self, guid: &str, fmu_type: fmi2Type) -> fmi2Component {
        self.instantiate_raw(c"instance1", fmu_type, guid, false)
    }

    /// `fmi2Instantiate` with every argument chosen.
    pub fn instantiate_raw(
        &self,
        name: &CStr,
        fmu_type: fmi2Type,
        guid: &str,
        logging_on: bool,
    ) -> fmi2Component {
        let guid = CString::new(guid).expect("a GUID without NUL");
        let callbacks = self.callbacks();
        // SAFETY: valid strings and callbacks that outlive the call.
        unsafe {
            (self.fmu.f.instantiate)(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                null(),
                &callbacks,
                fmi2False,
                fmi2Boolean::from(logging_on),
            )
        }
    }

    /// A Co-Simulation instance with the right GUID, which must be created.
    pub fn instantiate(&self) -> fmi2Component {
        let c = self.instantiate_with(&self.fmu.description.guid, fmi2CoSimulation);
        assert!(
            !c.is_null(),
            "fmi2Instantiate refused: {:?}",
            self.messages()
        );
        c
    }

    /// Every message logged so far.
    pub fn messages(&self) -> Vec<String> {
        self.book.messages()
    }

    /// The last message logged.
    pub fn last_message(&self) -> String {
        self.book.last_message()
    }
}
