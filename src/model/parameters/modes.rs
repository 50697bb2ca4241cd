//! The corner's modes: each switch has two, one where its switching function is >= 0 and one
//! where it is <= 0 ([`TwoModes`], the one rule of all of them); a combination of the four is a
//! linear system of its own.

/// A switch's two modes, each defined by the sign its switching function keeps in it. The
/// rules every switch shares (which mode is ahead, the other mode, the sign, the saved byte)
/// are written once here; a switch names its modes and nothing else.
pub trait TwoModes: Copy + Eq + Sized + 'static {
    /// The two modes by the byte a saved state holds for them: `[code 0, code 1]`.
    const BY_CODE: [Self; 2];
    /// The mode in which the switching function is >= 0.
    const NON_NEGATIVE: Self;
    /// What a message calls each mode, by code ("free", "engaged").
    const NAMES: [&'static str; 2];

    /// The other mode.
    #[inline]
    fn other(self) -> Self {
        if self == Self::BY_CODE[0] {
            Self::BY_CODE[1]
        } else {
            Self::BY_CODE[0]
        }
    }

    /// +1 where the switching function is >= 0 in this mode, -1 where it is <= 0.
    #[inline]
    fn sign(self) -> f64 {
        if self == Self::NON_NEGATIVE {
            1.0
        } else {
            -1.0
        }
    }

    /// The byte a saved state holds.
    #[inline]
    fn code(self) -> u8 {
        u8::from(self == Self::BY_CODE[1])
    }

    /// The mode of a saved byte; `what` names the switch in the refusal of any other byte.
    fn from_code(code: u8, what: &str) -> Result<Self, String> {
        match code {
            0 | 1 => Ok(Self::BY_CODE[usize::from(code)]),
            other => Err(format!(
                "{what} {other} is neither {} (0) nor {} (1) (corrupt)",
                Self::NAMES[0],
                Self::NAMES[1]
            )),
        }
    }

    /// The mode a switching function moves in from an instant where it is `value` with the
    /// rate `rate`: by the sign of `value`, or of `rate` where `value` is 0; `current` where
    /// both are 0 (at rest either holds). The one rule of every switch, in Co-Simulation and
    /// in Model Exchange.
    #[inline]
    fn ahead(value: f64, rate: f64, current: Self) -> Self {
        let leading = if value != 0.0 { value } else { rate };
        if leading > 0.0 {
            Self::NON_NEGATIVE
        } else if leading < 0.0 {
            Self::NON_NEGATIVE.other()
        } else {
            current
        }
    }
}

/// Whether one of the stops touches: the stop's switching function is its clearance left,
/// `d + travelLimit` for the bump stop and `reboundLimit - d` for the rebound stop (`d` the
/// deflection `z2 - z1`): >= 0 free, <= 0 engaged.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StopContact {
    /// Clear of the stop: no force from it.
    #[default]
    Free,
    /// On the stop: its stiffness times the clearance overrun pushes back.
    Engaged,
}

impl TwoModes for StopContact {
    const BY_CODE: [Self; 2] = [StopContact::Free, StopContact::Engaged];
    const NON_NEGATIVE: Self = StopContact::Free;
    const NAMES: [&'static str; 2] = ["free", "engaged"];
}

/// Whether the tire touches the road. The switching function is the linear tire's force
/// `tire.staticLoad - kw (z1 - zg)`: >= 0 on the road (where it is the contact force), <= 0 in
/// flight (where it is minus the gap to the road times `kw`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TireContact {
    /// On the road: the tire's force is `tire.staticLoad - kw (z1 - zg)`.
    #[default]
    Road,
    /// In flight: no force from the road (gravity and the strut alone move the wheel).
    Flight,
}

impl TwoModes for TireContact {
    const BY_CODE: [Self; 2] = [TireContact::Road, TireContact::Flight];
    const NON_NEGATIVE: Self = TireContact::Road;
    const NAMES: [&'static str; 2] = ["on the road", "in flight"];
}

/// The damper's stroke: which coefficient acts. Compression while the deflection `z2 - z1`
/// shrinks (its rate `z2' - z1'` < 0), rebound while it grows; the switching function is the
/// deflection rate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DamperStroke {
    /// `z2' - z1' < 0`: `c · c.compressionFactor`.
    Compression,
    /// `z2' - z1' > 0`: `c · c.reboundFactor` (also at rest, where either gives the same force).
    #[default]
    Rebound,
}

impl TwoModes for DamperStroke {
    const BY_CODE: [Self; 2] = [DamperStroke::Compression, DamperStroke::Rebound];
    const NON_NEGATIVE: Self = DamperStroke::Rebound;
    const NAMES: [&'static str; 2] = ["compression", "rebound"];
}

/// The modes of a run's piecewise-linear corner: each is a linear system of its own, and a
/// switch between them is an event located exactly.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Modes {
    /// Which damper coefficient acts.
    pub stroke: DamperStroke,
    /// Whether the tire touches the road.
    pub contact: TireContact,
    /// Whether the bump stop touches.
    pub bump_stop: StopContact,
    /// Whether the rebound stop touches.
    pub rebound_stop: StopContact,
}

impl Modes {
    /// What each byte of [`Self::codes`] holds, for messages.
    pub const LABELS: [&'static str; 4] = [
        "the damper stroke",
        "the tire contact",
        "the bump stop",
        "the rebound stop",
    ];

    /// The bytes a saved state holds: the stroke's code, the contact's, the bump stop's, the
    /// rebound stop's.
    pub fn codes(self) -> [u8; 4] {
        [
            self.stroke.code(),
            self.contact.code(),
            self.bump_stop.code(),
            self.rebound_stop.code(),
        ]
    }

    /// The modes of the saved bytes.
    pub fn from_codes([stroke, contact, bump, rebound]: [u8; 4]) -> Result<Self, String> {
        Ok(Self {
            stroke: DamperStroke::from_code(stroke, "damper stroke")?,
            contact: TireContact::from_code(contact, "tire contact")?,
            bump_stop: StopContact::from_code(bump, "bump stop")?,
            rebound_stop: StopContact::from_code(rebound, "rebound stop")?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each switch's rules, written out: the other mode, the sign and the byte.
    #[test]
    fn each_switch_has_its_two_modes_signs_and_bytes() {
        assert_eq!(StopContact::Free.other(), StopContact::Engaged);
        assert_eq!(TireContact::Flight.other(), TireContact::Road);
        assert_eq!(DamperStroke::Compression.other(), DamperStroke::Rebound);
        assert_eq!(
            [StopContact::Free.sign(), StopContact::Engaged.sign()],
            [1.0, -1.0]
        );
        assert_eq!(
            [TireContact::Road.sign(), TireContact::Flight.sign()],
            [1.0, -1.0]
        );
        assert_eq!(
            [
                DamperStroke::Compression.sign(),
                DamperStroke::Rebound.sign()
            ],
            [-1.0, 1.0]
        );
        assert_eq!(
            [
                DamperStroke::Compression.code(),
                DamperStroke::Rebound.code()
            ],
            [0, 1]
        );
        assert_eq!(
            [TireContact::Road.code(), TireContact::Flight.code()],
            [0, 1]
        );
        assert_eq!(
            DamperStroke::from_code(2, "damper stroke"),
            Err("damper stroke 2 is neither compression (0) nor rebound (1) (corrupt)".into())
        );
        assert_eq!(
            TireContact::ahead(0.0, -1.0, TireContact::Road),
            TireContact::Flight
        );
        assert_eq!(
            StopContact::ahead(0.0, 0.0, StopContact::Engaged),
            StopContact::Engaged
        );
        assert_eq!(
            DamperStroke::ahead(-1e-9, 5.0, DamperStroke::Rebound),
            DamperStroke::Compression
        );
    }
}
