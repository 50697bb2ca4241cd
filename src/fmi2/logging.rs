//! Logging through the importer's callback: errors always, the rest only when logging is on
//! and the message's category is enabled. Messages are fully formatted and carry no `%`, since
//! importers built on ctypes pass them to printf-style code unexpanded.

use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
// build.rs checks that every model declares the same categories.
use crate::contract::quarter_car::LOG_CATEGORIES;
use std::ffi::CString;

/// A log category declared in the model description.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// `logStatusError`: refused calls and values.
    Error,
    /// `logStatusWarning`: accepted, or a result beyond what the model promises, but worth
    /// attention.
    Warning,
    /// `logEvents`: each event the model handles, with its time and values.
    Events,
    /// `logCalls`: what each call did.
    Calls,
}

impl Category {
    /// Every category, in no particular order (the declared order is `LOG_CATEGORIES`').
    pub const ALL: [Category; 4] = [
        Category::Error,
        Category::Warning,
        Category::Events,
        Category::Calls,
    ];

    /// The category's declared name.
    pub fn name(self) -> &'static str {
        match self {
            Category::Error => "logStatusError",
            Category::Warning => "logStatusWarning",
            Category::Events => "logEvents",
            Category::Calls => "logCalls",
        }
    }

    /// The category declared as `name`, if one is.
    fn named(name: &str) -> Option<Category> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// The importer's logger, the instance name, and which categories are on.
#[derive(Debug)]
pub struct Logger {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    logging_on: bool,
    /// Each category's switch, indexed by `Category as usize`.
    enabled: [bool; Category::ALL.len()],
}

// SAFETY: the environment pointer is the importer's and never dereferenced here: it is only
// handed back to the importer's own callback, and one instance is never called from two
// threads at once (FMI 2.0, section 2.1.5).
unsafe impl Send for Logger {}

/// Makes a message safe to hand to a printf-style logger: no `%` (a fullwidth percent sign
/// stands in) and no NUL.
pub fn sanitize(message: &str) -> CString {
    let cleaned: String = message
        .chars()
        .map(|ch| match ch {
            '%' => '\u{FF05}',
            '\0' => ' ',
            other => other,
        })
        .collect();
    CString::new(cleaned).unwrap_or_default()
}

impl Logger {
    /// A logger for instance `instance_name`; `logging_on` enables every category.
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Self {
            callback,
            environment,
            instance_name: sanitize(instance_name),
            logging_on,
            enabled: [true; Category::ALL.len()],
        }
    }

    /// `fmi2SetDebugLogging`: `categories` empty sets every category; an unknown category is
    /// refused and nothing changes.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        let mut named = Vec::with_capacity(categories.len());
        for name in categories {
            match Category::named(name) {
                Some(category) => named.push(category),
                None => {
                    return Err(format!(
                        "unknown log category \"{name}\"; the categories are {}",
                        LOG_CATEGORIES.join(", ")
                    ))
                }
            }
        }
        self.logging_on = on;
        if named.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
        } else {
            for category in named {
                self.enabled[category as usize] = on;
            }
        }
        Ok(())
    }

    /// Whether a message of `category` reaches the importer (errors always do).
    #[inline]
    pub fn is_enabled(&self, category: Category) -> bool {
        category == Category::Error || (self.logging_on && self.enabled[category as usize])
    }

    /// Whether the model's events or its warnings reach the importer: what a run records for
    /// the log.
    #[inline]
    pub fn hears_the_model(&self) -> bool {
        self.logging_on
            && (self.enabled[Category::Events as usize] || self.enabled[Category::Warning as usize])
    }

    /// Hands `message` to the importer if its category is enabled (errors always).
    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        log_to(
            self.callback,
            self.environment,
            &self.instance_name,
            status,
            category,
            message,
        );
    }
}

/// Calls an importer's logger directly (also before an instance exists).
pub(crate) fn log_to(
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: &CString,
    status: fmi2Status,
    category: Category,
    message: &str,
) {
    if let Some(callback) = callback {
        let category = sanitize(category.name());
        let message = sanitize(message);
        // SAFETY: the importer gave us this callback for exactly this use; every string is
        // NUL-terminated and lives across the call; no variadic argument is passed.
        unsafe {
            callback(
                environment,
                instance_name.as_ptr(),
                status,
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_categories_are_those_the_model_descriptions_declare() {
        let mut names: Vec<&str> = Category::ALL.iter().map(|c| c.name()).collect();
        let mut declared = LOG_CATEGORIES.to_vec();
        names.sort_unstable();
        declared.sort_unstable();
        assert_eq!(names, declared);
    }
}
