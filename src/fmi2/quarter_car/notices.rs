//! The quarter car's messages for the log: each event the model handles (`logEvents`) and each
//! result beyond what it promises (`logStatusWarning`), with its time and the corner's values,
//! in the names of the model description.

use super::settings::Settings;
use crate::fmi2::model::Notice;
use crate::model::parameters::Shown;
use crate::model::{Happening, Occurrence};

/// The messages of `occurrences`, in their order.
pub fn describe(occurrences: &[Occurrence], settings: &Settings) -> Vec<Notice> {
    occurrences
        .iter()
        .map(|occurrence| Notice {
            warning: occurrence.happening.is_warning(),
            message: message(occurrence, settings),
        })
        .collect()
}

/// One occurrence's message: when, what, and the values at that instant.
fn message(occurrence: &Occurrence, settings: &Settings) -> String {
    let suspension = &settings.suspension;
    let stops = &suspension.stops;
    let static_load_n = Shown(suspension.static_tire_load_n());
    let time = Shown(occurrence.time_s);
    let deflection = Shown(occurrence.deflection_m);
    let load = Shown(occurrence.tire_dynamic_load_n);
    let what = match occurrence.happening {
        Happening::LiftOff => format!(
            "the tire left the road: tireDynamicLoad reached tire.staticLoad = {static_load_n} N, so the road's force is 0; the wheel flies until it lands"
        ),
        Happening::Landing => "the wheel landed on the road".to_string(),
        Happening::BumpStopEngaged => format!(
            "the bump stop engaged: suspensionDeflection reached -suspension.travelLimit = {} m",
            Shown(-stops.compression_clearance_m)
        ),
        Happening::BumpStopReleased => "the bump stop released".to_string(),
        Happening::ReboundStopEngaged => format!(
            "the rebound stop engaged: suspensionDeflection reached suspension.reboundLimit = {} m",
            Shown(stops.rebound_clearance_m)
        ),
        Happening::ReboundStopReleased => "the rebound stop released".to_string(),
        Happening::Compression => format!(
            "the damper entered compression (c times c.compressionFactor = {})",
            Shown(suspension.compression_damping_factor)
        ),
        Happening::Rebound => format!(
            "the damper entered rebound (c times c.reboundFactor = {})",
            Shown(suspension.rebound_damping_factor)
        ),
        Happening::TirePulls => return format!(
            "at t = {time} s tireDynamicLoad = {load} N exceeds tire.staticLoad = {static_load_n} N: the linear tire (tire.contact = 2, the paper's assumption 3) would pull the wheel down, which no road does (suspensionDeflection = {deflection} m); tire.liftOffCount counts such episodes, and tire.contact = 1 lets the wheel fly"
        ),
        Happening::BeyondCompressionTravel => return format!(
            "at t = {time} s suspensionDeflection = {deflection} m is past -suspension.travelLimit = {} m with no bump stop (bumpStop.stiffness = 0): the suspension travels on unchecked, beyond what a real strut allows; suspension.limitHits counts such episodes",
            Shown(-stops.compression_clearance_m)
        ),
        Happening::BeyondReboundTravel => return format!(
            "at t = {time} s suspensionDeflection = {deflection} m is past suspension.reboundLimit = {} m with no rebound stop (reboundStop.stiffness = 0): the suspension travels on unchecked, beyond what a real strut allows; suspension.limitHits counts such episodes",
            Shown(stops.rebound_clearance_m)
        ),
    };
    let rate = occurrence
        .deflection_rate_m_per_s
        .map_or(String::new(), |rate| {
            format!(", its rate {} m/s", Shown(rate))
        });
    format!(
        "at t = {time} s {what} (suspensionDeflection = {deflection} m{rate}, tireDynamicLoad = {load} N)"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(happening: Happening) -> Occurrence {
        Occurrence {
            time_s: 0.1356,
            happening,
            deflection_m: -0.08,
            deflection_rate_m_per_s: Some(-0.5),
            tire_dynamic_load_n: -1200.0,
        }
    }

    #[test]
    fn events_are_notices_and_warnings_warnings_each_with_time_and_values() {
        let settings = Settings::default();
        let notices = describe(
            &[at(Happening::BumpStopEngaged), at(Happening::TirePulls)],
            &settings,
        );
        assert!(!notices[0].warning && notices[1].warning);
        let engaged = &notices[0].message;
        assert!(engaged.starts_with("at t = 0.1356 s the bump stop engaged"));
        for part in [
            "-suspension.travelLimit = -0.08 m",
            "suspensionDeflection = -0.08 m",
            "its rate -0.5 m/s",
            "tireDynamicLoad = -1200 N",
        ] {
            assert!(engaged.contains(part), "{engaged}: {part}");
        }
        assert!(notices[1].message.contains("tire.contact = 2"));
    }
}
