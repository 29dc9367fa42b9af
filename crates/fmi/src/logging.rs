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

    /// `fmi2SetDebugLogging`: `categories` empty means all. Returns the unknown names, if any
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
