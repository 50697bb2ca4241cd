//! The rules a parameter's value must meet, and the refusal that names the parameter, the
//! value and the rule.

use std::fmt;

/// A refused parameter value: which parameter, the value, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterError {
    /// The parameter's name in the variable contract.
    pub name: &'static str,
    /// The refused value.
    pub value: f64,
    /// The refused value of a String parameter, shown instead of `value`.
    pub text: Option<String>,
    /// What the value must be.
    pub requirement: String,
}

impl ParameterError {
    /// A refused String value.
    pub fn text(name: &'static str, value: &str, requirement: impl Into<String>) -> Self {
        Self {
            name,
            value: f64::NAN,
            text: Some(format!("{value:?}")),
            requirement: requirement.into(),
        }
    }
}

/// A number as messages show it: huge and tiny values in exponent form (-1e300, not three
/// hundred digits), the others as Rust prints them.
#[derive(Debug, Clone, Copy)]
pub struct Shown(pub f64);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let magnitude = self.0.abs();
        if magnitude.is_finite() && magnitude != 0.0 && !(1e-5..1e16).contains(&magnitude) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.text {
            Some(text) => write!(f, "{} = {text} refused: {}", self.name, self.requirement),
            None => write!(
                f,
                "{} = {} refused: {}",
                self.name,
                Shown(self.value),
                self.requirement
            ),
        }
    }
}

impl std::error::Error for ParameterError {}

pub(super) fn refuse(
    name: &'static str,
    value: f64,
    requirement: impl Into<String>,
) -> ParameterError {
    ParameterError {
        name,
        value,
        text: None,
        requirement: requirement.into(),
    }
}

/// `value` must be finite.
pub fn require_finite(name: &'static str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(refuse(name, value, "must be a finite number"))
    }
}

/// `value` must be finite and > 0.
pub fn require_positive(name: &'static str, value: f64) -> Result<(), ParameterError> {
    require_finite(name, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(refuse(name, value, "must be greater than 0"))
    }
}

/// `value` must be finite and >= 0.
pub fn require_non_negative(name: &'static str, value: f64) -> Result<(), ParameterError> {
    require_finite(name, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(refuse(name, value, "must be at least 0"))
    }
}

/// `value` must be finite and within `[minimum, maximum]`.
pub fn require_between(
    name: &'static str,
    value: f64,
    (minimum, maximum): (f64, f64),
    why: &str,
) -> Result<(), ParameterError> {
    require_finite(name, value)?;
    if (minimum..=maximum).contains(&value) {
        Ok(())
    } else {
        Err(refuse(
            name,
            value,
            format!("must be from {minimum} to {maximum} ({why})"),
        ))
    }
}

/// Masses from a gram to a thousand tonnes, kg. With stiffnesses up to
/// [`STIFFNESS_RANGE_N_PER_M`] and damping up to [`DAMPING_RANGE_N_S_PER_M`] the system's
/// fastest rate stays below 1e10 1/s: any vehicle is far inside (a wheel hops near 12 Hz), and
/// the exact stepping's matrix exponentials stay cheap and accurate. A mass of 1e-84 kg made
/// one exponential take minutes.
pub const MASS_RANGE_KG: (f64, f64) = (1e-3, 1e6);
/// Stiffnesses, N/m (see [`MASS_RANGE_KG`]).
pub const STIFFNESS_RANGE_N_PER_M: (f64, f64) = (f64::MIN_POSITIVE, 1e9);
/// Damping, N.s/m (see [`MASS_RANGE_KG`]).
pub const DAMPING_RANGE_N_S_PER_M: (f64, f64) = (0.0, 1e7);

/// `value` must be finite and >= `minimum`.
pub fn require_at_least(
    name: &'static str,
    value: f64,
    minimum: f64,
    why: &str,
) -> Result<(), ParameterError> {
    require_finite(name, value)?;
    if value >= minimum {
        Ok(())
    } else {
        Err(refuse(
            name,
            value,
            format!("must be at least {minimum} ({why})"),
        ))
    }
}

/// The statistics' grid `stats.start + k stats.interval`: the interval at least a
/// microsecond, the start from a million intervals before time 0 to 1e9 s. A start further
/// back puts the first sample after time 0 at `start + k interval` with a rounding error above
/// the grid's tolerance (1e-9 interval), and a start of -1e300 s made the first step take
/// samples without end.
pub fn require_sampling(start_s: f64, interval_s: f64) -> Result<(), ParameterError> {
    require_at_least(
        "stats.interval",
        interval_s,
        1e-6,
        "a microsecond; shorter intervals would take millions of samples a second",
    )?;
    require_between(
        "stats.start",
        start_s,
        (-1e6 * interval_s, 1e9),
        "from a million stats.interval before time 0, where the sample times stay exact, to 1e9 s",
    )
}
