//! Where the rigid body leaves what it promises: its pitch and roll are small angles (a point's
//! vertical displacement is `heave + x pitch + y roll`, the moments those of the vertical
//! forces). Past [`SMALL_ANGLE_LIMIT_RAD`] the linear body no longer describes a vehicle (a
//! sine differs from its angle by 1 % at 0.25 rad): each episode past it is a warning.

use crate::model::journal::Recorder;

/// The largest pitch or roll the linear rigid body stands for, rad (14.3°).
pub const SMALL_ANGLE_LIMIT_RAD: f64 = 0.25;

/// The body's angles where an episode past the small angles began.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tilt {
    /// When, s.
    pub time_s: f64,
    /// Pitch, rad (nose up).
    pub pitch_rad: f64,
    /// Roll, rad (left side up).
    pub roll_rad: f64,
}

/// The episodes begun since they were last taken, recorded while someone listens.
pub type TiltLog = Recorder<Tilt>;

/// Whether the angles `pitch_rad` and `roll_rad` are past the small angles.
pub fn past_small_angles(pitch_rad: f64, roll_rad: f64) -> bool {
    pitch_rad.abs() > SMALL_ANGLE_LIMIT_RAD || roll_rad.abs() > SMALL_ANGLE_LIMIT_RAD
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn either_angle_past_the_limit_is_past_and_only_listening_records() {
        assert!(!past_small_angles(0.25, -0.25));
        assert!(past_small_angles(0.2501, 0.0) && past_small_angles(0.0, -0.26));
        let mut log = TiltLog::default();
        let tilt = Tilt {
            time_s: 1.0,
            pitch_rad: 0.3,
            roll_rad: 0.0,
        };
        log.note(tilt);
        assert!(log.take().is_empty());
        log.listen(true);
        log.note(tilt);
        assert_eq!(log.take(), vec![tilt]);
    }
}
