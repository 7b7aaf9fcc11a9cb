//! The importer's side of the FMI 2.0 logger callback.
//!
//! `fmi2CallbackLogger` is a C-variadic function (`printf`-style). A master written in Rust
//! cannot define one on stable Rust, so a small C shim (`logger.c`, built with `cc`) formats
//! the message with `vsnprintf` and hands the finished text to a Rust closure. A master
//! puts [`FmiLogger::callback`] and [`FmiLogger::environment`] into the
//! `fmi2CallbackFunctions` it passes to `fmi2Instantiate`, and keeps the [`FmiLogger`] alive
//! as long as the instance.

use std::ffi::{CStr, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::{Arc, Mutex, PoisonError};

/// One formatted message from an FMU.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LogRecord {
    /// The instance name the FMU reported.
    pub instance: String,
    /// The `fmi2Status` value (0 OK … 4 Fatal).
    pub status: i32,
    /// The log category.
    pub category: String,
    /// The formatted message.
    pub message: String,
}

/// The C type of `fmi2CallbackLogger` (status as the C enum's `int`).
pub type LoggerCallback =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

type Sink = dyn Fn(LogRecord) + Send + Sync;

#[repr(C)]
struct LogTarget {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    user: *mut c_void,
}

unsafe extern "C" {
    fn bridge_cosim_fmi2_logger(
        environment: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

/// A logger callback bound to a Rust closure.
pub struct FmiLogger {
    target: Box<LogTarget>,
    // Owned here, pointed to by `target.user`.
    _sink: Box<Box<Sink>>,
}

// SAFETY: the raw pointers only refer to the boxed closure owned by this value, which is
// itself Send + Sync.
unsafe impl Send for FmiLogger {}
// SAFETY: as above; the closure is Sync.
unsafe impl Sync for FmiLogger {}

impl FmiLogger {
    /// A logger that calls `sink` with every formatted message.
    pub fn new(sink: impl Fn(LogRecord) + Send + Sync + 'static) -> Self {
        let mut sink: Box<Box<Sink>> = Box::new(Box::new(sink));
        let user = (&mut *sink as *mut Box<Sink>).cast::<c_void>();
        let target = Box::new(LogTarget {
            sink: forward,
            user,
        });
        Self {
            target,
            _sink: sink,
        }
    }

    /// The function to put in `fmi2CallbackFunctions.logger`.
    pub fn callback(&self) -> LoggerCallback {
        bridge_cosim_fmi2_logger
    }

    /// The pointer to put in `fmi2CallbackFunctions.componentEnvironment`.
    pub fn environment(&self) -> *mut c_void {
        (&*self.target as *const LogTarget).cast_mut().cast()
    }
}

/// A logger that keeps every record: for tests and tools that check what an FMU said.
pub struct LogBook {
    logger: FmiLogger,
    records: Arc<Mutex<Vec<LogRecord>>>,
}

impl Default for LogBook {
    fn default() -> Self {
        Self::new()
    }
}

impl LogBook {
    /// An empty log book with its logger.
    pub fn new() -> Self {
        let records = Arc::new(Mutex::new(Vec::new()));
        let store = Arc::clone(&records);
        let logger =
            FmiLogger::new(move |r| store.lock().unwrap_or_else(PoisonError::into_inner).push(r));
        Self { logger, records }
    }

    /// The function to put in `fmi2CallbackFunctions.logger`.
    pub fn callback(&self) -> LoggerCallback {
        self.logger.callback()
    }

    /// The pointer to put in `fmi2CallbackFunctions.componentEnvironment`.
    pub fn environment(&self) -> *mut c_void {
        self.logger.environment()
    }

    /// Every record so far.
    pub fn records(&self) -> Vec<LogRecord> {
        self.records
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .clone()
    }

    /// Every message so far.
    pub fn messages(&self) -> Vec<String> {
        self.records().into_iter().map(|r| r.message).collect()
    }

    /// The last message, or an empty string.
    pub fn last_message(&self) -> String {
        self.messages().pop().unwrap_or_default()
    }
}

/// Text of a C string argument, tolerant of null.
///
/// # Safety
/// `text` must be null or a NUL-terminated string.
unsafe fn text(text: *const c_char) -> String {
    if text.is_null() {
        return String::new();
    }
    // SAFETY: non-null and NUL-terminated by contract.
    unsafe { CStr::from_ptr(text) }
        .to_string_lossy()
        .into_owned()
}

/// Called by the C shim with the formatted message.
///
/// # Safety
/// `user` is the `Box<Sink>` of a live `FmiLogger`; the strings are null or NUL-terminated.
unsafe extern "C" fn forward(
    user: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: by contract; the strings are copied before the closure runs.
    let record = unsafe {
        LogRecord {
            instance: text(instance),
            status,
            category: text(category),
            message: text(message),
        }
    };
    // SAFETY: `user` points to the Box<Sink> owned by a live FmiLogger.
    let sink = unsafe { &*user.cast::<Box<Sink>>() };
    // A panicking closure must not unwind through the FMU's C frames.
    let _ = catch_unwind(AssertUnwindSafe(|| sink(record)));
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    #[test]
    fn log_book_keeps_every_record() {
        let book = LogBook::new();
        // SAFETY: called as an FMU would, with valid strings matching the format.
        unsafe {
            let log = book.callback();
            log(
                book.environment(),
                c"x".as_ptr(),
                0,
                c"logEvents".as_ptr(),
                c"%s".as_ptr(),
                c"one".as_ptr(),
            );
            log(
                book.environment(),
                c"x".as_ptr(),
                3,
                c"logStatusError".as_ptr(),
                c"%s".as_ptr(),
                c"two".as_ptr(),
            );
        }
        assert_eq!(book.messages(), ["one", "two"]);
        assert_eq!(book.last_message(), "two");
        assert_eq!(book.records()[1].status, 3);
    }

    #[test]
    fn formats_printf_arguments_and_long_messages() {
        let seen = Arc::new(Mutex::new(Vec::new()));
        let store = Arc::clone(&seen);
        let logger = FmiLogger::new(move |r| store.lock().expect("lock").push(r));
        let long = "x".repeat(5000) + "\0";
        // SAFETY: the callback is called as an FMU would, with valid strings and arguments
        // matching the format.
        unsafe {
            let log = logger.callback();
            log(
                logger.environment(),
                c"road".as_ptr(),
                3,
                c"logStatusError".as_ptr(),
                c"vr %d is %s (%.2f)".as_ptr(),
                7 as c_int,
                c"bad".as_ptr(),
                1.5f64,
            );
            log(
                logger.environment(),
                c"road".as_ptr(),
                0,
                c"logEvents".as_ptr(),
                c"%s".as_ptr(),
                long.as_ptr().cast::<c_char>(),
            );
        }
        let seen = seen.lock().expect("lock");
        assert_eq!(seen[0].message, "vr 7 is bad (1.50)");
        assert_eq!(seen[0].instance, "road");
        assert_eq!(seen[0].status, 3);
        assert_eq!(seen[0].category, "logStatusError");
        assert_eq!(
            seen[1].message.len(),
            5000,
            "messages beyond the stack buffer are whole"
        );
    }

    #[test]
    fn a_format_the_fmu_got_wrong_never_crashes_the_master() {
        let book = LogBook::new();
        // SAFETY: called as a buggy FMU would: a stray %s with no argument, %n with a
        // pointer it must never write through, a junk pointer for %s. The shim reads every
        // argument as a value and copies strings through the kernel, so none of it faults.
        unsafe {
            let log = book.callback();
            let env = book.environment();
            log(env, c"x".as_ptr(), 0, c"c".as_ptr(), c"50%s done".as_ptr());
            let mut target = 7i32;
            log(
                env,
                c"x".as_ptr(),
                0,
                c"c".as_ptr(),
                c"a%nb".as_ptr(),
                &mut target as *mut i32,
            );
            assert_eq!(target, 7, "%n is never honoured");
            log(
                env,
                c"x".as_ptr(),
                0,
                c"c".as_ptr(),
                c"<%s>".as_ptr(),
                8usize as *const c_char,
            );
            log(
                env,
                c"x".as_ptr(),
                0,
                c"c".as_ptr(),
                c"%5.1f|%-3d|%x|%%|%q".as_ptr(),
                2.25f64,
                4 as c_int,
                255 as c_int,
            );
            log(
                env,
                c"x".as_ptr(),
                0,
                c"c".as_ptr(),
                c"%.3s|%s".as_ptr(),
                c"abcdef".as_ptr(),
                std::ptr::null::<c_char>(),
            );
        }
        let messages = book.messages();
        assert!(
            messages[0].starts_with("50") && messages[0].ends_with(" done"),
            "{messages:?}"
        );
        assert_eq!(messages[1], "ab");
        assert_eq!(messages[2], "<(invalid string argument)>");
        assert_eq!(messages[3], "  2.2|4  |ff|%|%q");
        assert_eq!(messages[4], "abc|(null)");
    }
}
