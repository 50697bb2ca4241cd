//! One drive of each kind and layout, and [`with_drive!`], the one place that dispatches
//! over them (statically: each arm is its own type).

use super::external::{PlainExternal, PortedExternal};
use super::generated::{PlainGenerated, PortedGenerated};
use super::values::RoadSource;

/// One drive of each kind and layout. The plain external drive stays inline (its step is the
/// fastest path and there is one drive per instance); the others are boxed.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)]
pub(super) enum Drive {
    /// `roadSource` 1, no ports.
    External(PlainExternal),
    /// `roadSource` 1 or 3, with the ports.
    ExternalPorted(Box<PortedExternal>),
    /// `roadSource` 2, no ports.
    Generated(Box<PlainGenerated>),
    /// `roadSource` 2, with the ports.
    GeneratedPorted(Box<PortedGenerated>),
}

/// Runs `$body` with `$d` bound to the drive inside `$drive` (a `Drive`, `&Drive` or
/// `&mut Drive`): the one dispatch over the kinds of drive, resolved statically.
macro_rules! with_drive {
    ($drive:expr, $d:ident => $body:expr) => {
        match $drive {
            Drive::External($d) => $body,
            Drive::ExternalPorted($d) => $body,
            Drive::Generated($d) => $body,
            Drive::GeneratedPorted($d) => $body,
        }
    };
}
pub(super) use with_drive;

impl Drive {
    /// Which source the drive is.
    pub(super) fn source(&self) -> RoadSource {
        match self {
            Drive::External(d) => d.source(),
            Drive::ExternalPorted(d) => d.source(),
            Drive::Generated(_) | Drive::GeneratedPorted(_) => RoadSource::Generated,
        }
    }

    /// Whether the drive has the ports' chains.
    pub(super) fn is_ported(&self) -> bool {
        matches!(self, Drive::ExternalPorted(_) | Drive::GeneratedPorted(_))
    }

    /// The same drive in the ported layout (itself if it is).
    pub(super) fn ported(&self) -> Drive {
        match self {
            Drive::External(d) => Drive::ExternalPorted(Box::new(d.ported())),
            Drive::Generated(d) => Drive::GeneratedPorted(Box::new(d.ported())),
            ported => ported.clone(),
        }
    }

    /// Whether a changed speed may take the live plant (generated road; the default).
    pub(super) fn set_live_speed(&mut self, enabled: bool) {
        match self {
            Drive::Generated(d) => d.set_live_speed(enabled),
            Drive::GeneratedPorted(d) => d.set_live_speed(enabled),
            Drive::External(_) | Drive::ExternalPorted(_) => {}
        }
    }
}
