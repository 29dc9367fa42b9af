//! Logging through the host's callback, with the declared categories.
//!
//! Rule: messages of calls that fail (fmi2Error, fmi2Fatal, fmi2Discard) are always passed to the
//! logger, since they are how the host learns what went wrong; every other message (events,
//! warnings, traces) only when debug logging is on and its category is enabled
//! (`fmi2Instantiate(loggingOn)` or `fmi2SetDebugLogging`).

use std::ffi::CString;

use super::model_description::LOG_CATEGORIES;
use super::types::{
    Fmi2CallbackFunctions, Fmi2Status, Fmi3InstanceEnvironment, Fmi3LogMessageCallback,
};

/// A log category (index into [`LOG_CATEGORIES`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// logEvents
    Events = 0,
    /// logStatusWarning
    Warning = 1,
    /// logStatusError
    Error = 2,
    /// logStatusFatal
    Fatal = 3,
    /// logAll
    All = 4,
}

impl Category {
    fn name(self) -> &'static str {
        LOG_CATEGORIES[self as usize].0
    }
}

/// Where messages go: the FMI 2.0 callback struct (a variadic logger) or FMI 3.0's
/// `fmi3LogMessageCallback` with its instance environment.
enum Sink {
    Fmi2(Fmi2CallbackFunctions),
    Fmi3(Fmi3InstanceEnvironment, Fmi3LogMessageCallback),
}

/// The host's logger and the instance's settings.
pub struct Logger {
    sink: Sink,
    instance_name: CString,
    logging_on: bool,
    enabled: [bool; 5],
}

// The callbacks are plain function pointers and an opaque host pointer the host told us to hand
// back; FMI allows calling them from the thread that calls the instance.
unsafe impl Send for Logger {}

impl Logger {
    /// A logger for one instance.
    pub fn new(callbacks: Fmi2CallbackFunctions, instance_name: &str, logging_on: bool) -> Self {
        Self {
            sink: Sink::Fmi2(callbacks),
            instance_name: CString::new(instance_name.replace('\0', "")).unwrap_or_default(),
            logging_on,
            enabled: [true; 5],
        }
    }

    /// A logger for one FMI 3.0 instance (`logMessage` may be NULL: then nothing is told).
    pub fn new_fmi3(
        environment: Fmi3InstanceEnvironment,
        log_message: Fmi3LogMessageCallback,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Self {
            sink: Sink::Fmi3(environment, log_message),
            instance_name: CString::new(instance_name.replace('\0', "")).unwrap_or_default(),
            logging_on,
            enabled: [true; 5],
        }
    }

    /// `fmi2SetDebugLogging` / `fmi3SetDebugLogging`: `categories` empty means all; with
    /// `on` and categories, only those are printed (FMI 2.0 §2.1.5, FMI 3.0 §2.3.1: "only debug
    /// messages according to the categories argument shall be printed"); `on = false` with
    /// categories switches those off and leaves the others. Returns the unknown names, if any
    /// (nothing is changed then).
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        if categories.is_empty() {
            self.logging_on = on;
            self.enabled = [on; 5];
            return Ok(());
        }
        let mut idx = Vec::new();
        for c in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(i) => idx.push(i),
                None => return Err(c.clone()),
            }
        }
        if on {
            self.enabled = [false; 5];
        }
        for i in idx {
            self.enabled[i] = on;
        }
        self.logging_on = self.enabled.iter().any(|&e| e);
        Ok(())
    }

    fn wants(&self, cat: Category) -> bool {
        self.logging_on && (self.enabled[cat as usize] || self.enabled[Category::All as usize])
    }

    /// Send one message if the rule above lets it through.
    pub fn log(&self, status: Fmi2Status, cat: Category, msg: &str) {
        let always = matches!(
            status,
            Fmi2Status::Error | Fmi2Status::Fatal | Fmi2Status::Discard
        );
        if !(always || self.wants(cat)) {
            return;
        }
        let msg = CString::new(msg.replace('\0', "")).unwrap_or_default();
        let cat = CString::new(cat.name()).unwrap_or_default();
        match &self.sink {
            Sink::Fmi2(cb) => {
                let Some(logger) = cb.logger else {
                    return;
                };
                // SAFETY: the host gave us this function at instantiation; the message goes as
                // an argument of a constant "%s" format so that '%' in it is never read as a
                // directive.
                unsafe {
                    logger(
                        cb.component_environment,
                        self.instance_name.as_ptr(),
                        status as i32,
                        cat.as_ptr(),
                        c"%s".as_ptr(),
                        msg.as_ptr(),
                    );
                }
            }
            Sink::Fmi3(env, log_message) => {
                let Some(logger) = log_message else {
                    return;
                };
                // SAFETY: as above; FMI 3.0's callback takes the message itself (no format).
                // fmi3Status has fmi2Status's codes for OK … Fatal.
                unsafe { logger(*env, status as i32, cat.as_ptr(), msg.as_ptr()) };
            }
        }
    }

    /// An error message (category logStatusError).
    pub fn error(&self, msg: &str) {
        self.log(Fmi2Status::Error, Category::Error, msg);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::ffi::{CStr, c_char, c_void};

    type Log = RefCell<Vec<(i32, String, String)>>;

    /// An FMI 3.0 `logMessage` that appends (status, category, message) to the `Log` the
    /// instance environment points at.
    unsafe extern "C" fn record(
        env: *mut c_void,
        status: i32,
        cat: *const c_char,
        msg: *const c_char,
    ) {
        // SAFETY: env is the &Log of the test; cat and msg are the logger's NUL-terminated strings.
        let log = unsafe { &*(env as *const Log) };
        let s = |p| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
        log.borrow_mut().push((status, s(cat), s(msg)));
    }

    fn logger(log: &Log, on: bool) -> Logger {
        Logger::new_fmi3(log as *const Log as *mut c_void, Some(record), "inst", on)
    }

    /// Send one message of each kind; return the categories that got through.
    fn sent(l: &Logger, log: &Log) -> Vec<String> {
        log.borrow_mut().clear();
        l.log(Fmi2Status::Ok, Category::Events, "event");
        l.log(Fmi2Status::Warning, Category::Warning, "warning");
        l.error("error 100% sure");
        l.log(Fmi2Status::Discard, Category::Error, "discard");
        l.log(Fmi2Status::Fatal, Category::Fatal, "fatal");
        log.borrow().iter().map(|(_, c, _)| c.clone()).collect()
    }

    #[test]
    fn failures_always_reach_the_host_the_rest_only_when_enabled() {
        let log = Log::default();
        let mut l = logger(&log, false);
        assert_eq!(
            sent(&l, &log),
            ["logStatusError", "logStatusError", "logStatusFatal"]
        );
        let got = log.borrow().clone();
        // Statuses as sent (fmi3Error 3, fmi3Discard 2, fmi3Fatal 4), messages untouched.
        assert_eq!(
            got[0],
            (3, "logStatusError".into(), "error 100% sure".into())
        );
        assert_eq!((got[1].0, got[2].0), (2, 4));
        l.set_debug_logging(true, &[]).unwrap();
        assert_eq!(sent(&l, &log).len(), 5);
        l.set_debug_logging(false, &[]).unwrap();
        assert_eq!(sent(&l, &log).len(), 3);
        let l = logger(&log, true);
        assert_eq!(sent(&l, &log).len(), 5);
    }

    #[test]
    fn categories_are_switched_one_by_one_and_unknown_ones_change_nothing() {
        let log = Log::default();
        let mut l = logger(&log, true);
        // logAll stands for every category: logEvents is off once both are.
        l.set_debug_logging(false, &["logAll".into()]).unwrap();
        assert_eq!(sent(&l, &log).len(), 5);
        l.set_debug_logging(false, &["logEvents".into()]).unwrap();
        assert_eq!(
            sent(&l, &log),
            [
                "logStatusWarning",
                "logStatusError",
                "logStatusError",
                "logStatusFatal"
            ]
        );
        assert_eq!(
            l.set_debug_logging(true, &["logEvents".into(), "nonsense".into()]),
            Err("nonsense".into())
        );
        assert_eq!(sent(&l, &log).len(), 4, "logEvents stayed off");
        // logAll lets every category through.
        l.set_debug_logging(true, &["logAll".into()]).unwrap();
        assert_eq!(sent(&l, &log).len(), 5);
        // Switching every category off switches logging off: only failures remain.
        let all: Vec<String> = LOG_CATEGORIES.iter().map(|(n, _)| n.to_string()).collect();
        l.set_debug_logging(false, &all).unwrap();
        assert_eq!(sent(&l, &log).len(), 3);
    }

    #[test]
    fn logging_on_with_categories_prints_only_those() {
        // FMI 2.0 §2.1.5: "If loggingOn=fmi2True and nCategories > 0, then only debug messages
        // according to the categories argument shall be printed" — whatever was on before.
        for start_on in [false, true] {
            let log = Log::default();
            let mut l = logger(&log, start_on);
            l.set_debug_logging(true, &["logStatusWarning".into()])
                .unwrap();
            assert_eq!(
                sent(&l, &log),
                [
                    "logStatusWarning",
                    "logStatusError",
                    "logStatusError",
                    "logStatusFatal"
                ],
                "instantiated with loggingOn = {start_on}"
            );
            l.set_debug_logging(true, &["logEvents".into()]).unwrap();
            assert_eq!(sent(&l, &log)[0], "logEvents");
            assert!(!sent(&l, &log).contains(&"logStatusWarning".to_string()));
        }
    }

    #[test]
    fn a_nul_in_a_message_or_name_does_not_lose_the_message() {
        let log = Log::default();
        let l = Logger::new_fmi3(
            &log as *const Log as *mut c_void,
            Some(record),
            "a\0b",
            false,
        );
        l.error("x\0y");
        assert_eq!(log.borrow()[0].2, "xy");
    }
}
