//! The suspension parameters a drive uses, with what the checks of its switches derive from
//! them once, where the parameters or the modes change: a step far from any switch then reads
//! each switching function in a few products.

use super::super::parameters::{Modes, SuspensionParameters, TwoModes};
use std::ops::Deref;

/// The suspension parameters a drive uses, with what its switches' checks derive from them
/// (kept together, so that new parameters or modes and stale forms cannot meet). Reads as the
/// parameters; only [`Corner::set`] and [`Corner::set_modes`] change them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Corner {
    parameters: SuspensionParameters,
    forms: SwitchForms,
}

impl Corner {
    /// The corner of `parameters`.
    pub(super) fn new(parameters: SuspensionParameters) -> Self {
        Self {
            parameters,
            forms: SwitchForms::of(&parameters),
        }
    }

    /// The switching functions' forms in the current modes.
    #[inline]
    pub(super) fn forms(&self) -> &SwitchForms {
        &self.forms
    }

    /// Takes new parameters.
    pub(super) fn set(&mut self, parameters: SuspensionParameters) {
        *self = Self::new(parameters);
    }

    /// Takes new modes.
    pub(super) fn set_modes(&mut self, modes: Modes) {
        self.set(self.parameters.in_modes(modes));
    }
}

impl Deref for Corner {
    type Target = SuspensionParameters;

    #[inline]
    fn deref(&self) -> &SuspensionParameters {
        &self.parameters
    }
}

/// The switching functions of the contact and the stops in a corner's modes, each mode's sign
/// and each switch's absence folded into coefficients (the functions are linear in the state
/// and the road), derived once where the parameters or the modes change: reading the levels
/// then costs their few products. Each product is the function written out times a sign of
/// exactly ±1, and an absent switch's value is +∞ (never a change, never the lowest).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct SwitchForms {
    /// Whether the corner has a switch at all (an asymmetric damper, a unilateral tire or a
    /// stop): the linear corner's step checks nothing.
    pub(super) any: bool,
    /// Whether the damper is asymmetric: only then is the stroke's function computed.
    pub(super) stroke: bool,
    /// The contact's `sign · tire.staticLoad`, N (+∞ without a unilateral tire).
    pub(super) contact_static_n: f64,
    /// The contact's `sign · kw`, N/m (0 without a unilateral tire).
    pub(super) contact_stiffness_n_per_m: f64,
    /// The bump stop's sign (0 without a bump stop).
    pub(super) bump_sign: f64,
    /// `suspension.travelLimit`, m.
    pub(super) bump_clearance_m: f64,
    /// 0 with a bump stop, +∞ without.
    pub(super) bump_absent: f64,
    /// The rebound stop's sign (0 without a rebound stop).
    pub(super) rebound_sign: f64,
    /// `suspension.reboundLimit`, m.
    pub(super) rebound_clearance_m: f64,
    /// 0 with a rebound stop, +∞ without.
    pub(super) rebound_absent: f64,
}

impl SwitchForms {
    /// The forms of a corner's parameters in its modes.
    pub(super) fn of(suspension: &SuspensionParameters) -> Self {
        let presence = |active: bool| {
            if active {
                (1.0, 0.0)
            } else {
                (0.0, f64::INFINITY)
            }
        };
        let (contact, contact_absent) = presence(suspension.unilateral_tire);
        let contact_sign = contact * suspension.modes.contact.sign();
        let (bump, bump_absent) = presence(suspension.has_bump_stop());
        let (rebound, rebound_absent) = presence(suspension.has_rebound_stop());
        Self {
            any: suspension.switches(),
            stroke: suspension.is_asymmetric(),
            contact_static_n: contact_sign * suspension.static_tire_load_n() + contact_absent,
            contact_stiffness_n_per_m: contact_sign * suspension.tire_stiffness_n_per_m,
            bump_sign: bump * suspension.modes.bump_stop.sign(),
            bump_clearance_m: suspension.stops.compression_clearance_m,
            bump_absent,
            rebound_sign: rebound * suspension.modes.rebound_stop.sign(),
            rebound_clearance_m: suspension.stops.rebound_clearance_m,
            rebound_absent,
        }
    }

    /// Whether the corner has a switch at all.
    #[inline]
    pub(super) fn any(&self) -> bool {
        self.any
    }
}
