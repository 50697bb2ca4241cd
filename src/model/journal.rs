//! What a run noticed at its instants, for the importer's log: each change of the corner's
//! modes that the model handles (an event: the tire lifting off or landing, a stop engaging or
//! releasing, a change of the damper's stroke), and each result beyond what the model promises
//! (a warning: the linear tire pulling the wheel down, travel past a limit on a side without a
//! stop). A run records them only while someone listens, so a run nobody logs pays nothing.

use super::parameters::{Modes, TwoModes};
use super::statistics::{Sample, SampleWarnings};

/// What happened at an instant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Happening {
    /// The unilateral tire left the road: its force reached 0.
    LiftOff,
    /// The wheel met the road again.
    Landing,
    /// The bump stop engaged: the deflection reached `-suspension.travelLimit`.
    BumpStopEngaged,
    /// The bump stop released.
    BumpStopReleased,
    /// The rebound stop engaged: the deflection reached `suspension.reboundLimit`.
    ReboundStopEngaged,
    /// The rebound stop released.
    ReboundStopReleased,
    /// The damper entered compression (the deflection rate turned negative).
    Compression,
    /// The damper entered rebound (the deflection rate turned positive).
    Rebound,
    /// A warning: the linear tire's load passed the static load (its force would pull the
    /// wheel down), seen at a statistics sample.
    TirePulls,
    /// A warning: travel past `suspension.travelLimit` with no bump stop, seen at a sample.
    BeyondCompressionTravel,
    /// A warning: travel past `suspension.reboundLimit` with no rebound stop, seen at a sample.
    BeyondReboundTravel,
}

impl Happening {
    /// The changes of mode from `before` to `after`, in the order the switches are entered:
    /// the contact, the stops, then the stroke.
    pub fn changes(before: Modes, after: Modes) -> impl Iterator<Item = Happening> {
        use Happening::*;
        [
            change(before.contact, after.contact, [Landing, LiftOff]),
            change(
                before.bump_stop,
                after.bump_stop,
                [BumpStopReleased, BumpStopEngaged],
            ),
            change(
                before.rebound_stop,
                after.rebound_stop,
                [ReboundStopReleased, ReboundStopEngaged],
            ),
            change(before.stroke, after.stroke, [Compression, Rebound]),
        ]
        .into_iter()
        .flatten()
    }

    /// Whether it is a result beyond what the model promises, not an event it handles.
    pub fn is_warning(self) -> bool {
        matches!(
            self,
            Happening::TirePulls
                | Happening::BeyondCompressionTravel
                | Happening::BeyondReboundTravel
        )
    }
}

/// The happening of one switch's change from `before` to `after`, if it changed: `entering`
/// names the entry into each mode, in the order of the modes' codes ([`TwoModes::BY_CODE`]).
fn change<M: TwoModes>(before: M, after: M, entering: [Happening; 2]) -> Option<Happening> {
    (after != before).then(|| entering[usize::from(after.code())])
}

/// One happening with the corner's values at its instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Occurrence {
    /// When, s.
    pub time_s: f64,
    /// What.
    pub happening: Happening,
    /// The suspension deflection `z2 - z1`, m.
    pub deflection_m: f64,
    /// The deflection rate `z2' - z1'`, m/s, where the happening was located on the trajectory
    /// (a sample's warning has none).
    pub deflection_rate_m_per_s: Option<f64>,
    /// The tire's dynamic load `kw (z1 - zg)` of the linear tire, N (at a lift-off it equals
    /// the static load).
    pub tire_dynamic_load_n: f64,
}

/// What a call noticed, recorded only while someone listens (the journal's occurrences, the
/// body's tilts): a run nobody logs pays one test.
#[derive(Debug, Clone)]
pub struct Recorder<T> {
    listening: bool,
    entries: Vec<T>,
}

impl<T> Default for Recorder<T> {
    fn default() -> Self {
        Self {
            listening: false,
            entries: Vec::new(),
        }
    }
}

impl<T> Recorder<T> {
    /// Records from now on (`true`) or not.
    #[inline]
    pub fn listen(&mut self, on: bool) {
        self.listening = on;
    }

    /// Whether it records.
    #[inline]
    pub fn is_listening(&self) -> bool {
        self.listening
    }

    /// Whether nothing was recorded since the last [`Self::take`].
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// Records `entry` if listening.
    pub fn note(&mut self, entry: T) {
        if self.listening {
            self.entries.push(entry);
        }
    }

    /// What was recorded since the last call, in the order of recording.
    pub fn take(&mut self) -> Vec<T> {
        std::mem::take(&mut self.entries)
    }
}

/// The occurrences of the current call, recorded while listening.
#[derive(Debug, Clone, Default)]
pub struct Journal {
    recorded: Recorder<Occurrence>,
    /// The run's time that the switches' offsets count from, s.
    origin_s: f64,
}

impl Journal {
    /// Records from now on (`true`) or not.
    #[inline]
    pub fn listen(&mut self, on: bool) {
        self.recorded.listen(on);
    }

    /// Whether it records.
    #[inline]
    pub fn is_listening(&self) -> bool {
        self.recorded.is_listening()
    }

    /// Whether nothing was recorded since the last [`Self::take`].
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.recorded.is_empty()
    }

    /// Sets the time the offsets of [`Self::note_at`] count from, s.
    pub fn set_origin(&mut self, origin_s: f64) {
        self.origin_s = origin_s;
    }

    /// Records `occurrence` (its `time_s` an offset from the origin) if listening.
    pub fn note_at(&mut self, occurrence: Occurrence) {
        self.note(Occurrence {
            time_s: self.origin_s + occurrence.time_s,
            ..occurrence
        });
    }

    /// Records `occurrence` (its `time_s` the run's time) if listening.
    pub fn note(&mut self, occurrence: Occurrence) {
        self.recorded.note(occurrence);
    }

    /// Records the warnings `warnings` a sample at `time_s` began, if listening.
    pub fn note_sample(&mut self, time_s: f64, sample: &Sample, warnings: SampleWarnings) {
        if !self.is_listening() || warnings == SampleWarnings::default() {
            return;
        }
        let at = |happening| Occurrence {
            time_s,
            happening,
            deflection_m: sample.suspension_deflection,
            deflection_rate_m_per_s: None,
            tire_dynamic_load_n: sample.tire_dynamic_load,
        };
        if warnings.tire_pulls {
            self.note(at(Happening::TirePulls));
        }
        if warnings.beyond_travel {
            self.note(at(if sample.suspension_deflection < 0.0 {
                Happening::BeyondCompressionTravel
            } else {
                Happening::BeyondReboundTravel
            }));
        }
    }

    /// The occurrences recorded since the last call, in time order of recording.
    pub fn take(&mut self) -> Vec<Occurrence> {
        self.recorded.take()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::parameters::{DamperStroke, StopContact, TireContact};

    fn lift_off(time_s: f64) -> Occurrence {
        Occurrence {
            time_s,
            happening: Happening::LiftOff,
            deflection_m: 0.01,
            deflection_rate_m_per_s: Some(0.2),
            tire_dynamic_load_n: 4585.0,
        }
    }

    #[test]
    fn records_only_while_listening_and_from_its_origin() {
        let mut journal = Journal::default();
        journal.note_at(lift_off(0.1));
        assert!(journal.is_empty());
        journal.listen(true);
        journal.set_origin(2.0);
        journal.note_at(lift_off(0.25));
        let taken = journal.take();
        assert_eq!(taken.len(), 1);
        assert_eq!(taken[0].time_s, 2.25);
        assert!(journal.is_empty());
    }

    #[test]
    fn each_change_of_mode_is_its_happening_in_the_order_the_switches_are_entered() {
        let before = Modes::default();
        assert_eq!(Happening::changes(before, before).count(), 0);
        let after = Modes {
            contact: TireContact::Flight,
            rebound_stop: StopContact::Engaged,
            stroke: before.stroke.other(),
            ..before
        };
        let changes: Vec<Happening> = Happening::changes(before, after).collect();
        let stroke = match after.stroke {
            DamperStroke::Compression => Happening::Compression,
            DamperStroke::Rebound => Happening::Rebound,
        };
        assert_eq!(
            changes,
            [Happening::LiftOff, Happening::ReboundStopEngaged, stroke]
        );
        let back: Vec<Happening> = Happening::changes(after, before).collect();
        assert_eq!(
            back[..2],
            [Happening::Landing, Happening::ReboundStopReleased]
        );
    }

    #[test]
    fn a_sample_s_warnings_name_their_side() {
        let mut journal = Journal::default();
        journal.listen(true);
        let sample = Sample {
            suspension_deflection: 0.09,
            tire_dynamic_load: 5000.0,
            ..Sample::default()
        };
        let both = SampleWarnings {
            tire_pulls: true,
            beyond_travel: true,
        };
        journal.note_sample(1.5, &sample, both);
        let kinds: Vec<Happening> = journal.take().iter().map(|o| o.happening).collect();
        assert_eq!(
            kinds,
            [Happening::TirePulls, Happening::BeyondReboundTravel]
        );
        assert!(Happening::TirePulls.is_warning() && !Happening::LiftOff.is_warning());
    }
}
