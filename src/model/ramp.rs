//! An input over one step as a polynomial of degree 2 in time: how every FMU of the library
//! takes an input held, or ramped with the derivatives an importer gives
//! (`fmi2SetRealInputDerivatives`).

/// An input over one step: `x(t) = value + rate t + acceleration t² / 2` (held when the rate
/// and acceleration are 0), in the input's unit.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Ramp {
    /// The value at the start of the step.
    pub value: f64,
    /// Its first time derivative, per second.
    pub rate: f64,
    /// Its second time derivative, per second squared.
    pub acceleration: f64,
}

impl Ramp {
    /// `value` held over the step.
    pub fn held(value: f64) -> Self {
        Self {
            value,
            ..Self::default()
        }
    }

    /// The same input seen from `t_s` into the step.
    pub fn at(&self, t_s: f64) -> Self {
        Self {
            value: self.value + self.rate * t_s + 0.5 * self.acceleration * t_s * t_s,
            rate: self.rate + self.acceleration * t_s,
            acceleration: self.acceleration,
        }
    }
}
