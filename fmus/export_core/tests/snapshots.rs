//! FMU-state snapshots tested once, on the core, against a test ABI (the exporters' C
//! functions are thin layers over these calls): the serialized format (magic `BCS1`,
//! CRC-32 of the payload), every corrupted byte, a forged state with a valid checksum and
//! impossible content, and seeded random mutations are refused, the refusal logged with
//! its reason, the untouched bytes still restoring.

use std::borrow::Cow;
use std::ffi::{CStr, c_char, c_void};
use std::ptr::null_mut;
use std::sync::{Arc, LazyLock, Mutex};

use abi_harness::dummy::Dummy;
use abi_harness::states;
use export_core::boundary::with_instance;
use export_core::{Abi, INSTANTIATED, STEPPING, Status, calls, snapshot};
use unit_api::{CoSimModel, DataType, LogCategory, VarTable};

mod categories {
    export_core::glue_log_categories!("test");
}

/// The fingerprint the test instances are made with.
const TOKEN: &str = "{test-token}";

/// A version whose logger keeps every message.
struct TestAbi;

#[derive(Clone, Default)]
struct Sink(Arc<Mutex<Vec<String>>>);

impl Sink {
    fn last(&self) -> String {
        self.0.lock().unwrap().last().cloned().unwrap_or_default()
    }
}

impl Abi for TestAbi {
    const FINGERPRINT: &'static str = "token";
    const FMU_STATE: &'static str = "FMUState";
    const VALUE_ARGS: [&'static str; 2] = ["vr", "values"];
    const TIME: Option<&'static str> = None;
    const LOG_EVENTS: LogCategory = categories::LOG_EVENTS;
    const LOG_ERROR: LogCategory = categories::LOG_ERROR;
    const LOG_FATAL: LogCategory = categories::LOG_FATAL;
    const LOG_DISCARD: LogCategory = categories::LOG_DISCARD;
    type Logger = Sink;

    fn send(logger: &Sink, _status: Status, _category: &str, message: &str) {
        logger.0.lock().unwrap().push(message.to_owned());
    }

    fn type_name(data_type: DataType) -> &'static str {
        match data_type {
            DataType::Real => "Real",
            DataType::Integer => "Integer",
            DataType::Boolean => "Boolean",
        }
    }

    unsafe fn read_str<'a>(ptr: *const c_char) -> Option<Cow<'a, str>> {
        // SAFETY: forwarded contract (null or NUL-terminated).
        (!ptr.is_null()).then(|| unsafe { CStr::from_ptr(ptr) }.to_string_lossy())
    }
}

static TABLE: LazyLock<VarTable<Dummy>> = LazyLock::new(Dummy::variables);

/// A new instance and the messages it logs.
fn instance() -> (*mut c_void, Sink) {
    let sink = Sink::default();
    let info = || (&*TABLE, TOKEN);
    let given = Some(Cow::Borrowed(TOKEN));
    let c =
        calls::instantiate::<Dummy, TestAbi>("instantiate", "d", sink.clone(), given, info, false);
    assert!(!c.is_null(), "{}", sink.last());
    (c, sink)
}

/// Initialize at t = 0 and take `n` steps of 0.1.
fn stepped(c: *mut c_void, n: usize) {
    // SAFETY: a live handle of this test, used by one thread.
    unsafe {
        let status = with_instance::<Dummy, TestAbi>(c, "setup", INSTANTIATED, |inst| {
            inst.set_experiment(0.0, None)?;
            inst.enter_initialization();
            Ok(Status::Ok)
        });
        assert_eq!(status, Status::Ok);
        assert_eq!(
            calls::exit_initialization::<Dummy, TestAbi>(c, "exit"),
            Status::Ok
        );
        for k in 0..n {
            let t = k as f64 * 0.1;
            let status = with_instance::<Dummy, TestAbi>(c, "step", STEPPING, |inst| {
                inst.step("step", t, 0.1)
            });
            assert_eq!(status, Status::Ok);
        }
    }
}

/// The serialized state of an instance after three steps.
fn saved_bytes() -> Vec<u8> {
    let (c, _) = instance();
    stepped(c, 3);
    let mut state = null_mut();
    let mut size = 0;
    // SAFETY: a live handle, writable slots, a buffer of the size the call gave.
    unsafe {
        assert_eq!(
            snapshot::get_fmu_state::<Dummy, TestAbi>(c, "get", &mut state),
            Status::Ok
        );
        let status = snapshot::serialized_size::<Dummy, TestAbi>(c, "size", state, &mut size);
        assert_eq!(status, Status::Ok);
        let mut bytes = vec![0u8; size];
        let status =
            snapshot::serialize::<Dummy, TestAbi>(c, "ser", state, bytes.as_mut_ptr(), size);
        assert_eq!(status, Status::Ok);
        assert_eq!(
            snapshot::free_fmu_state::<Dummy, TestAbi>(c, "free", &mut state),
            Status::Ok
        );
        calls::free_instance::<Dummy, TestAbi>(c);
        bytes
    }
}

/// Deserialize `bytes` into a null slot of `c`: the status and the slot.
fn deserialize(c: *mut c_void, bytes: &[u8]) -> (Status, *mut c_void) {
    let mut state = null_mut();
    // SAFETY: a live handle, `bytes` holds its length, a writable slot.
    let status = unsafe {
        snapshot::deserialize::<Dummy, TestAbi>(c, "de", bytes.as_ptr(), bytes.len(), &mut state)
    };
    (status, state)
}

/// Deserialize `bytes` into a null slot of `c`, then reset `c`: `Ok` if refused.
fn refused(c: *mut c_void, bytes: &[u8]) -> Result<(), String> {
    let (status, state) = deserialize(c, bytes);
    assert_eq!(
        // SAFETY: a live handle.
        unsafe { calls::reset::<Dummy, TestAbi>(c, "reset") },
        Status::Ok
    );
    if status == Status::Error && state.is_null() {
        Ok(())
    } else {
        Err(format!(
            "status {status:?}, state null: {}",
            state.is_null()
        ))
    }
}

#[test]
fn serialized_states_carry_the_magic_and_a_checksum() {
    let bytes = saved_bytes();
    assert_eq!(bytes[..4], *b"BCS1");
    let crc = u32::from_le_bytes(bytes[4..8].try_into().unwrap());
    assert_eq!(crc, crc32fast::hash(&bytes[8..]));
}

#[test]
fn every_corrupted_byte_of_a_serialized_state_is_refused() {
    let bytes = saved_bytes();
    let (c, log) = instance();
    states::every_corrupted_byte_is_refused(&bytes, |b| refused(c, b));
    assert!(
        log.last().contains("are not a state of dummy"),
        "{}",
        log.last()
    );
    // SAFETY: a live handle, freed once.
    unsafe { calls::free_instance::<Dummy, TestAbi>(c) };
}

#[test]
fn a_state_with_a_valid_checksum_but_impossible_content_is_refused() {
    let bytes = saved_bytes();
    assert_eq!(
        states::stored_time(&bytes, TOKEN),
        0.30000000000000004,
        "the layout assumed"
    );
    let (c, log) = instance();
    refused(c, &states::forged_with_nan_time(&bytes, TOKEN)).unwrap();
    assert!(
        log.last().contains("time NaN and start time 0"),
        "{}",
        log.last()
    );
    // The untouched bytes still restore.
    let (status, mut state) = deserialize(c, &bytes);
    assert_eq!(status, Status::Ok);
    // SAFETY: a live handle and the state it just made.
    unsafe {
        assert_eq!(
            snapshot::free_fmu_state::<Dummy, TestAbi>(c, "free", &mut state),
            Status::Ok
        );
        calls::free_instance::<Dummy, TestAbi>(c);
    }
}

/// Property with fixed seeds (the two the FMI 2.0 and FMI 3.0 tests ran): randomly mutated
/// serialized states (several edits each, spans deleted or duplicated, tokens inserted) are
/// refused, never restored or crashed on.
#[test]
fn mutated_serialized_states_are_refused() {
    let bytes = saved_bytes();
    let (c, _) = instance();
    for seed in [2026, 2027] {
        states::mutated_states_are_refused(&bytes, seed, |b| refused(c, b));
    }
    // SAFETY: a live handle, freed once.
    unsafe { calls::free_instance::<Dummy, TestAbi>(c) };
}
