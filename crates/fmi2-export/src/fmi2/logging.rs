//! Forwarding of messages to the master's logger, filtered by log category.
//!
//! Policy (see docs/guide.md, "Log categories"):
//! - every model declares the layer's standard categories (`LAYER_CATEGORIES`)
//!   followed by its own;
//! - messages with status fmi2Error or fmi2Fatal are always forwarded: the
//!   standard requires a failing call to say why, whatever the debug settings
//!   (FMI 3.0 forbids that: its logger is only called for enabled categories,
//!   errors included);
//! - every other message is forwarded only when debug logging is on and its
//!   category is enabled (or `logAll` is);
//! - the logger is always called with the format "%s" and the message as its
//!   argument.

use super::types::{Fmi2CallbackLogger, Fmi2ComponentEnvironment, Status};
use super::{Log, LogLevel};
pub use crate::description::log_categories::{categories, LAYER_CATEGORIES, LOG_ALL, LOG_CALLS};
use crate::description::ModelDescription;
use std::ffi::CString;

/// The category a message of a given status goes to when the caller names none.
pub fn status_category(status: Status) -> &'static str {
    match status {
        Status::Warning => "logStatusWarning",
        Status::Discard => "logStatusDiscard",
        Status::Error => "logStatusError",
        Status::Fatal => "logStatusFatal",
        Status::Ok | Status::Pending => LOG_ALL,
    }
}

/// The master's logger, of either version: FMI 2.0's C-variadic one (with
/// the instance name and a format) or FMI 3.0's (environment, status,
/// category, message). The category policy is the same for both.
#[derive(Clone, Copy)]
pub enum Callback {
    Fmi2(Fmi2CallbackLogger),
    Fmi3(crate::fmi3::types::Fmi3LogMessageCallback),
}

/// One instance's connection to the master's logger.
pub struct Logger {
    callback: Option<Callback>,
    env: Fmi2ComponentEnvironment,
    instance_name: CString,
    logging_on: bool,
    names: Vec<String>,
    enabled: Vec<bool>,
    /// `wants(Ok, logCalls)`, kept up to date by `set_debug_logging`:
    /// `call` runs in every fmi2 function, so it must not compare strings.
    calls_on: bool,
    /// Worst status of a message forwarded since the last `take_worst`: a
    /// call that logged a warning returns fmi2Warning, as the standard asks.
    worst: Status,
}

impl Logger {
    pub fn new(
        callback: Option<Fmi2CallbackLogger>,
        env: Fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
        md: &ModelDescription,
    ) -> Self {
        Logger::with_callback(
            callback.map(Callback::Fmi2),
            env,
            instance_name,
            logging_on,
            md,
        )
    }

    /// A logger calling either version's callback.
    pub fn with_callback(
        callback: Option<Callback>,
        env: Fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
        md: &ModelDescription,
    ) -> Self {
        let names: Vec<String> = categories(md).into_iter().map(|(n, _)| n).collect();
        // loggingOn at instantiation switches every category, as
        // fmi2SetDebugLogging with no categories does.
        let enabled = vec![logging_on; names.len()];
        Logger {
            callback,
            env,
            instance_name: to_cstring(instance_name),
            logging_on,
            names,
            enabled,
            calls_on: false,
            worst: Status::Ok,
        }
        .with_calls_flag()
    }

    fn with_calls_flag(mut self) -> Self {
        self.calls_on = self.wants(Status::Ok, LOG_CALLS);
        self
    }

    /// A logger that prints nothing (tests, and masters without a logger).
    pub fn silent(md: &ModelDescription) -> Self {
        Logger::new(None, std::ptr::null_mut(), "", false, md)
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("")
    }

    /// fmi2SetDebugLogging. With no categories, switches all of them. With
    /// categories and `on`, exactly those are logged from now on (the
    /// standard: "only debug messages according to the categories"), even
    /// after loggingOn = true at instantiation enabled all; with categories
    /// and not `on`, those are switched off and the others kept. `Err` names
    /// an undeclared category, as the message fmi2SetDebugLogging logs.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        if let Some(bad) = categories.iter().find(|c| !self.names.contains(c)) {
            return Err(format!(
                "unknown log category \"{bad}\" (declared: {})",
                self.names.join(", ")
            ));
        }
        if categories.is_empty() || on {
            self.enabled
                .iter_mut()
                .for_each(|e| *e = on && categories.is_empty());
        }
        if !categories.is_empty() {
            for c in categories {
                let i = self
                    .names
                    .iter()
                    .position(|n| n == c)
                    .expect("checked above");
                self.enabled[i] = on;
            }
        }
        self.logging_on = self.enabled.iter().any(|e| *e);
        self.calls_on = self.wants(Status::Ok, LOG_CALLS);
        Ok(())
    }

    /// Whether a message of this status and category would reach the master.
    pub fn wants(&self, status: Status, category: &str) -> bool {
        if self.callback.is_none() {
            return false;
        }
        // FMI 2.0: a failing call says why, whatever the settings. FMI 3.0
        // (section 2.3.1): the callback "must only be called for log
        // categories that were enabled", errors included (a master that
        // wants only them enables logStatusError).
        if status >= Status::Error && matches!(self.callback, Some(Callback::Fmi2(_))) {
            return true;
        }
        self.logging_on && (self.is_enabled(category) || self.is_enabled(LOG_ALL))
    }

    fn is_enabled(&self, category: &str) -> bool {
        self.names
            .iter()
            .position(|n| n == category)
            .is_some_and(|i| self.enabled[i])
    }

    /// Send one message (if its category is enabled).
    pub fn log(&mut self, status: Status, category: &str, message: &str) {
        if !self.wants(status, category) {
            return;
        }
        self.worst = self.worst.max(status);
        let Some(callback) = self.callback else {
            return;
        };
        let category = to_cstring(category);
        let message = to_cstring(message);
        // SAFETY: the master gave us this logger and its environment at
        // instantiation; the format "%s" takes exactly the one C string
        // passed; fmi3 statuses are fmi2's without fmi2Pending.
        unsafe {
            match callback {
                Callback::Fmi2(cb) => cb(
                    self.env,
                    self.instance_name.as_ptr(),
                    status.into(),
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                ),
                Callback::Fmi3(cb) => {
                    cb(self.env, status.into(), category.as_ptr(), message.as_ptr())
                }
            }
        }
    }

    /// Log under the standard category of the status.
    pub fn status(&mut self, status: Status, message: &str) {
        self.log(status, status_category(status), message);
    }

    pub fn error(&mut self, message: &str) {
        self.status(Status::Error, message);
    }

    /// Log a call under `logCalls`; the message is only built when wanted.
    pub fn call(&mut self, message: impl FnOnce() -> String) {
        if self.calls_on {
            let m = message();
            self.log(Status::Ok, LOG_CALLS, &m);
        }
    }

    /// Worst status logged since the last call, and start over.
    pub fn take_worst(&mut self) -> Status {
        std::mem::replace(&mut self.worst, Status::Ok)
    }
}

fn status_of(level: LogLevel) -> Status {
    match level {
        LogLevel::Info => Status::Ok,
        LogLevel::Warning => Status::Warning,
        LogLevel::Error => Status::Error,
    }
}

impl Log for Logger {
    fn log(&mut self, level: LogLevel, category: &str, message: &str) {
        Logger::log(self, status_of(level), category, message);
    }

    fn wants(&self, level: LogLevel, category: &str) -> bool {
        Logger::wants(self, status_of(level), category)
    }
}

/// A C string of any Rust string: an interior NUL would end the C string
/// early, so it is replaced.
pub fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).expect("no NUL left")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::test_model::Conformance;
    use crate::fmi2::Model;
    use std::ffi::{c_char, c_int, c_void, CStr};
    use std::sync::Mutex;

    /// A C-variadic logger cannot be defined in stable Rust; this one reads
    /// exactly the argument the layer promises to pass ("%s" + one string).
    unsafe extern "C" fn capture(
        env: *mut c_void,
        _name: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        message: *const c_char,
    ) {
        let sink = &*(env as *const Mutex<Vec<(i32, String, String)>>);
        assert_eq!(CStr::from_ptr(format).to_str().unwrap(), "%s");
        let cat = CStr::from_ptr(category).to_string_lossy().into_owned();
        let msg = CStr::from_ptr(message).to_string_lossy().into_owned();
        sink.lock().unwrap().push((status, cat, msg));
    }

    fn logger(sink: &Mutex<Vec<(i32, String, String)>>, on: bool) -> Logger {
        // SAFETY: on x86_64 SysV a variadic callee called with one extra
        // pointer argument reads it exactly like a fixed sixth parameter.
        let cb: Fmi2CallbackLogger = unsafe { std::mem::transmute(capture as *const ()) };
        Logger::new(
            Some(cb),
            sink as *const _ as *mut c_void,
            "inst",
            on,
            Conformance::description(),
        )
    }

    #[test]
    fn errors_always_pass_other_messages_follow_the_categories() {
        let sink = Mutex::new(Vec::new());
        let mut l = logger(&sink, false);
        l.status(Status::Warning, "w1");
        l.call(|| "c0".to_string());
        l.error("e1 100%");
        l.set_debug_logging(true, &["logStatusWarning".to_string()])
            .unwrap();
        l.set_debug_logging(false, &["logCalls".to_string(), "logAll".to_string()])
            .unwrap();
        l.status(Status::Warning, "w2");
        l.call(|| "c1".to_string());
        let got = sink.lock().unwrap().clone();
        let msgs: Vec<&str> = got.iter().map(|(_, _, m)| m.as_str()).collect();
        assert_eq!(msgs, ["e1 100%", "w2"]);
        assert_eq!(got[0].1, "logStatusError");
        assert_eq!(got[0].0, 3);
        assert_eq!(l.take_worst(), Status::Error);
        assert_eq!(l.take_worst(), Status::Ok);
    }

    #[test]
    fn categories_narrow_what_logging_on_at_instantiation_enabled() {
        let sink = Mutex::new(Vec::new());
        let mut l = logger(&sink, true);
        l.set_debug_logging(true, &["logStatusWarning".to_string()])
            .unwrap();
        l.call(|| "c0".to_string());
        l.log(Status::Ok, "logModel", "m0");
        l.status(Status::Warning, "w0");
        l.set_debug_logging(true, &["logCalls".to_string()])
            .unwrap();
        l.status(Status::Warning, "w1");
        l.call(|| "c1".to_string());
        let got = sink.lock().unwrap().clone();
        let msgs: Vec<&str> = got.iter().map(|(_, _, m)| m.as_str()).collect();
        assert_eq!(msgs, ["w0", "c1"]);
    }

    #[test]
    fn unknown_category_is_refused() {
        let sink = Mutex::new(Vec::new());
        let mut l = logger(&sink, true);
        assert!(l
            .set_debug_logging(true, &["noSuchCategory".to_string()])
            .is_err());
        l.set_debug_logging(false, &[]).unwrap();
        l.status(Status::Warning, "hidden");
        assert!(sink.lock().unwrap().is_empty());
    }

    #[test]
    fn layer_categories_come_first_and_model_ones_follow() {
        let c = categories(Conformance::description());
        assert_eq!(c[0].0, "logStatusWarning");
        assert!(c.iter().any(|(n, _)| n == "logModel"));
        assert_eq!(c.iter().filter(|(n, _)| n == "logAll").count(), 1);
    }
}
