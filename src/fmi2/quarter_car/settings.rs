//! The values an importer sets (parameters and inputs), mapped from value references onto the
//! model's parameter types, with the refusal rules of each variable.

use crate::contract::quarter_car::{vr, CONTRACT};
use crate::contract::Variable;
use crate::fmi2::model::{
    empty_text, require_declared_range, with_start_values, Environment, ModelSettings, Text,
};
use crate::fmi2::road_surface::{BorderMode, RoadSurface};
use crate::model::parameters::{require_non_negative, require_sampling};
use crate::model::road::LateralNoise;
use crate::model::simulation::continuous::{ContinuousQuarterCar, ContinuousRoad};
use crate::model::track::TrackProfile;
use crate::model::SamplingPlan;
use crate::model::{
    BumpParameters, Coupling, Inputs, ParameterError, Ramp, RoadClass, RoadParameters, RoadSource,
    Simulation, SuspensionParameters, Track,
};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Every settable value of one instance, as last accepted.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// `m1`, `m2`, `kw`, `ks`, `c`, the damper's factors and the stops (the tire's contact is
    /// `tire_contact`'s: see [`Self::model_suspension`]).
    pub suspension: SuspensionParameters,
    /// `tire.contact`: 1 unilateral (the road only pushes), 2 the paper's linear tire.
    pub tire_contact: i32,
    /// `roadSource`: 1 external `zg`, 2 generated, 3 external `road.velocity`, 4 measured.
    pub road_source: i32,
    /// `road.file`: the OpenCRG file of the measured road.
    pub road_file: Text,
    /// `road.border`: the measured road beyond its rows, 0 as its file says, else OpenCRG's
    /// border mode (1 zero, 2 keep, 3 repeat, 4 reflect).
    pub road_border: i32,
    /// `body.source`: 1 own sprung mass, 2 external body.
    pub body_source: i32,
    /// `road.class`: 1..8 = A..H, 9 custom.
    pub road_class: i32,
    /// `road.GqCustom`, m³.
    pub road_gq_custom_m3: f64,
    /// `road.*` other than the class (its `class` field follows `road_class`).
    pub road: RoadParameters,
    /// `bump.*`.
    pub bump: BumpParameters,
    /// `stats.interval`, s.
    pub stats_interval_s: f64,
    /// `stats.start`, s.
    pub stats_start_s: f64,
    /// Input `zg`, m.
    pub zg_m: f64,
    /// Input `speed`, m/s.
    pub speed_m_per_s: f64,
    /// Input `road.velocity`, m/s.
    pub road_velocity_m_per_s: f64,
    /// Input `strut.topVelocity`, m/s.
    pub top_velocity_m_per_s: f64,
    /// Input `actuator.force`, N.
    pub actuator_force_n: f64,
    /// `returnWarnings`: a call in which a result beyond what the model promises begins
    /// returns fmi2Warning (false: fmi2OK, the warning logged).
    pub return_warnings: bool,
}

impl Default for Settings {
    /// The contract's start values.
    fn default() -> Self {
        let settings = Settings {
            suspension: SuspensionParameters::PAPER,
            tire_contact: 0,
            road_source: 0,
            road_file: empty_text(),
            road_border: 0,
            body_source: 0,
            road_class: 0,
            road_gq_custom_m3: 0.0,
            road: RoadParameters::PAPER,
            bump: BumpParameters::PAPER,
            stats_interval_s: 0.0,
            stats_start_s: 0.0,
            zg_m: 0.0,
            speed_m_per_s: 0.0,
            road_velocity_m_per_s: 0.0,
            top_velocity_m_per_s: 0.0,
            actuator_force_n: 0.0,
            return_warnings: false,
        };
        with_start_values(settings, &CONTRACT)
    }
}

impl ModelSettings for Settings {
    fn calculated_real(&self, value_reference: u32) -> Option<f64> {
        match value_reference {
            vr::ROAD_GQ => Some(self.road().gq_m3()),
            vr::TIRE_STATIC_LOAD => Some(self.suspension.static_tire_load_n()),
            vr::STRUT_STATIC_FORCE => Some(self.suspension.static_strut_force_n()),
            _ => None,
        }
    }

    /// Every value in its own domain (what a single `fmi2Set*` may refuse).
    fn validate_values(&self) -> Result<(), ParameterError> {
        self.suspension.validate()?;
        if !(1..=2).contains(&self.tire_contact) {
            return Err(integer_refusal(
                "tire.contact",
                self.tire_contact,
                "must be 1 (unilateral: the road pushes the tire, never pulls it) or 2 (the paper's linear tire)",
            ));
        }
        if !(1..=4).contains(&self.road_source) {
            return Err(integer_refusal(
                "roadSource",
                self.road_source,
                "must be 1 (external input zg), 2 (generated road), 3 (external input road.velocity) or 4 (the measured road road.file)",
            ));
        }
        if !(0..=4).contains(&self.road_border) {
            return Err(integer_refusal(
                "road.border",
                self.road_border,
                "must be 0 (as the road file says), 1 (zero), 2 (the border height kept), 3 (the rows repeated) or 4 (the rows mirrored)",
            ));
        }
        if !(1..=2).contains(&self.body_source) {
            return Err(integer_refusal(
                "body.source",
                self.body_source,
                "must be 1 (the own sprung mass m2) or 2 (an external body at the strut's top mount)",
            ));
        }
        if !(1..=9).contains(&self.road_class) {
            return Err(integer_refusal(
                "road.class",
                self.road_class,
                "must be 1 to 8 (ISO 8608 classes A to H) or 9 (custom road.GqCustom)",
            ));
        }
        require_non_negative("road.GqCustom", self.road_gq_custom_m3)?;
        self.road().validate()?;
        self.bump.validate()?;
        require_sampling(self.stats_start_s, self.stats_interval_s)?;
        self.check_inputs(&CONTRACT)
    }

    /// Everything, including the checks across values (done at fmi2ExitInitializationMode).
    fn validate_all(&self) -> Result<(), ParameterError> {
        self.validate_values()?;
        match self.road_source() {
            RoadSource::Generated => {
                self.road().validate_rebuild_length()?;
                self.validate_lateral_track()?;
            }
            RoadSource::Measured if self.road_file.is_empty() => {
                return Err(ParameterError::text(
                    "road.file",
                    "",
                    "must name an OpenCRG file when roadSource = 4 (an absolute path, or one inside the FMU's resources folder)",
                ))
            }
            _ => {}
        }
        Ok(())
    }

    /// The rule of an input (a Real): its declared range, far beyond any vehicle's, inside
    /// which the exact stepping and the squares of the statistics stay well inside floating
    /// point.
    fn check_input(input: &Variable, value: f64) -> Result<(), ParameterError> {
        let why = match input.value_reference {
            vr::SPEED => {
                "a vehicle's speed; above it the road's rates leave the range the exact stepping handles"
            }
            vr::ZG => "a road's height anywhere on Earth, with room to spare",
            vr::ACTUATOR_FORCE => {
                "an actuator's force; beyond it the comfort statistics would overflow"
            }
            _ => "a vertical velocity beyond any vehicle's; beyond it the statistics would overflow",
        };
        require_declared_range(input, value, why)
    }
}

impl Settings {
    /// A generated road's track beside the reference track keeps a block of its filtered
    /// noise: refused where the block would exceed [`LateralNoise::MAX_BLOCK_CELLS`] (a track
    /// hundreds of metres aside, or on very short cells).
    fn validate_lateral_track(&self) -> Result<(), ParameterError> {
        let road = self.road();
        if road.lateral_m == 0.0 {
            return Ok(());
        }
        let cells = LateralNoise::new(&road).block_cells();
        if cells > LateralNoise::MAX_BLOCK_CELLS {
            return Err(ParameterError {
                name: "road.v",
                value: road.lateral_m,
                text: None,
                requirement: format!(
                    "with road.dx = {} m the track this far aside would keep {cells} cells of noise, more than {}; its coherence with the reference track is nil at every wave the road has",
                    road.cell_length_m,
                    LateralNoise::MAX_BLOCK_CELLS
                ),
            });
        }
        Ok(())
    }

    /// The road parameters in effect (class from `road.class` and `road.GqCustom`).
    pub fn road(&self) -> RoadParameters {
        RoadParameters {
            class: RoadClass::from_selector(self.road_class, self.road_gq_custom_m3)
                .unwrap_or(RoadClass::Iso(2)),
            ..self.road
        }
    }

    /// The road source in effect (the external road takes `zg` or `road.velocity`).
    pub fn road_source(&self) -> RoadSource {
        // `validate_values` refuses codes outside the contract's; before that, the external road.
        RoadSource::from_code(self.road_source).unwrap_or(RoadSource::External)
    }

    /// How the quarter car couples: `road.velocity` or `zg`, its own body or an external one.
    pub fn coupling(&self) -> Coupling {
        Coupling {
            road_velocity_input: self.road_source() == RoadSource::RoadVelocity,
            external_body: self.body_source == 2,
        }
    }

    /// The inputs as set, held.
    pub fn inputs(&self) -> Inputs {
        Inputs {
            zg_m: Ramp::held(self.zg_m),
            road_velocity_m_per_s: Ramp::held(self.road_velocity_m_per_s),
            top_velocity_m_per_s: Ramp::held(self.top_velocity_m_per_s),
            actuator_force_n: Ramp::held(self.actuator_force_n),
        }
    }

    /// Where and how the statistics are sampled.
    pub fn sampling_plan(&self) -> SamplingPlan {
        SamplingPlan {
            start_s: self.stats_start_s,
            interval_s: self.stats_interval_s,
            static_load_n: self.suspension.static_tire_load_n(),
            travel_limit_m: self.suspension.stops.compression_clearance_m,
            rebound_limit_m: self.suspension.stops.rebound_clearance_m,
            stops: [
                self.suspension.has_bump_stop(),
                self.suspension.has_rebound_stop(),
            ],
            body_outputs: self.body_source != 2,
            unilateral_tire: self.model_suspension().unilateral_tire,
        }
    }

    /// The suspension parameters as the model takes them: with the tire's contact.
    pub fn model_suspension(&self) -> SuspensionParameters {
        SuspensionParameters {
            unilateral_tire: self.tire_contact != 2,
            ..self.suspension
        }
    }

    /// The simulation these settings describe, starting at `start_s` (call after
    /// [`Self::validate_all`]), in `environment` (where a relative `road.file` lies); refused
    /// where the measured road cannot be read.
    pub fn build_simulation(
        &self,
        start_s: f64,
        environment: &Environment,
    ) -> Result<Simulation, String> {
        let plan = self.sampling_plan();
        let coupling = self.coupling();
        let track = match self.road_source() {
            RoadSource::Measured => Track::Measured {
                profile: self.measured_track(environment)?,
                offset_m: self.road.offset_m,
                external_body: coupling.external_body,
            },
            RoadSource::Generated => Track::Generated {
                road: self.road(),
                bump: self.bump,
                external_body: coupling.external_body,
            },
            RoadSource::External | RoadSource::RoadVelocity => Track::External {
                zg0_m: self.zg_m,
                offset_m: self.road.offset_m,
                coupling,
            },
        };
        Ok(Simulation::new(
            self.model_suspension(),
            track,
            start_s,
            plan,
        ))
    }

    /// The track of `road.file` at `road.v`, with `road.border`'s mode.
    pub fn measured_track(&self, environment: &Environment) -> Result<Arc<TrackProfile>, String> {
        let path = self.road_file_path(environment)?;
        let mut surface = RoadSurface::open(&path).map_err(|why| {
            let named = self.road_file.to_string_lossy();
            if Path::new(named.as_ref()).is_absolute() {
                why
            } else {
                format!("road.file = {named:?} (in the FMU's resources folder): {why}")
            }
        })?;
        if let Some(mode) = BorderMode::from_code(self.road_border) {
            surface.set_border_mode_u(mode);
        }
        let track = surface.track(self.road.lateral_m).map_err(|why| {
            format!(
                "the road file {} refused at road.v = {} m: {why}",
                path.display(),
                self.road.lateral_m
            )
        })?;
        Ok(Arc::new(track))
    }

    /// Where `road.file` is: itself if absolute, else inside the FMU's resources folder.
    fn road_file_path(&self, environment: &Environment) -> Result<PathBuf, String> {
        let named = PathBuf::from(self.road_file.to_string_lossy().into_owned());
        if named.is_absolute() {
            return Ok(named);
        }
        match &environment.resources {
            Some(resources) => Ok(resources.join(named)),
            None => Err(format!(
                "road.file = {} is a relative path, but the importer gave no resources folder (fmuResourceLocation) to find it in; give an absolute path",
                named.display()
            )),
        }
    }
}

impl Settings {
    /// The quarter car these settings describe for an importer's solver (Model Exchange),
    /// starting at `start_s` as [`Self::build_simulation`] starts.
    pub fn build_continuous(
        &self,
        start_s: f64,
        environment: &Environment,
    ) -> Result<ContinuousQuarterCar, String> {
        let road = match self.road_source() {
            RoadSource::Generated => ContinuousRoad::Generated(self.road(), self.bump),
            RoadSource::Measured => ContinuousRoad::Measured(self.measured_track(environment)?),
            RoadSource::External | RoadSource::RoadVelocity => {
                ContinuousRoad::External { zg0_m: self.zg_m }
            }
        };
        Ok(ContinuousQuarterCar::new(
            self.model_suspension(),
            road,
            self.road.offset_m,
            self.coupling(),
            start_s,
            self.sampling_plan(),
        ))
    }
}

// `SettingSlots`: value reference to field, from the contract's `field`s.
include!(concat!(env!("OUT_DIR"), "/QuarterCar/settings.rs"));

fn integer_refusal(name: &'static str, value: i32, requirement: &str) -> ParameterError {
    ParameterError {
        name,
        value: f64::from(value),
        text: None,
        requirement: requirement.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contract::quarter_car::VARIABLES;
    use crate::contract::{Causality, ValueType};

    #[test]
    fn every_parameter_and_input_has_a_slot_and_calculated_parameters_a_value() {
        let settings = Settings::default();
        for v in VARIABLES {
            let has_value = match v.value_type {
                ValueType::Integer => settings.integer(v.value_reference).is_some(),
                ValueType::Boolean => settings.boolean(v.value_reference).is_some(),
                ValueType::String => settings.string(v.value_reference).is_some(),
                ValueType::Real => settings.real(v.value_reference).is_some(),
            };
            let mut copy = settings.clone();
            let settable = match v.value_type {
                ValueType::Integer => copy.set_integer(v.value_reference, 1),
                ValueType::Boolean => copy.set_boolean(v.value_reference, true),
                ValueType::String => copy.set_string(v.value_reference, Text::from(c"x")),
                ValueType::Real => copy.set_real(v.value_reference, 1.0),
            };
            match v.causality {
                Causality::Parameter | Causality::Input => {
                    assert!(has_value && settable, "{} has no slot in Settings", v.name)
                }
                Causality::CalculatedParameter => {
                    assert!(has_value && !settable, "{} is not computed", v.name)
                }
                _ => assert!(!has_value && !settable, "{} is not a setting", v.name),
            }
        }
    }
}
