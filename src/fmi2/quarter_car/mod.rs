//! QuarterCar bound to the FMI layer: its settings (`settings.rs`) and how each call of the
//! layer reaches the quarter car's physics in `src/model/`.

pub mod settings;

use super::failure::Failure;
use super::model::{InputDerivatives, Model, Source};
use crate::contract::quarter_car::{self as contract, vr, Quantity};
use crate::contract::Contract;
use crate::model::codec::{Reader, Writer};
use crate::model::comfort::{WkFilter, WK_STATES};
use crate::model::covariance::{analytic_rms, analytic_rms_speed_derivative, StationaryRms};
use crate::model::{Events, Inputs, RoadParameters, Simulation, SuspensionParameters, View};
use settings::Settings;

/// The quarter car of the paper, as an FMU.
#[derive(Debug, Clone)]
pub enum QuarterCar {}

/// The analytic stationary RMS, with the inputs it was computed for (computed when first
/// read after a parameter or the speed changed).
pub type AnalyticCache = Option<((SuspensionParameters, RoadParameters, u64), StationaryRms)>;

/// The inputs over the next step: as set, with the derivatives set for them.
fn step_inputs(settings: &Settings, derivatives: &InputDerivatives) -> Inputs {
    let mut inputs = settings.inputs();
    let ramps = [
        &mut inputs.zg_m,
        &mut inputs.road_velocity_m_per_s,
        &mut inputs.top_velocity_m_per_s,
        &mut inputs.actuator_force_n,
    ];
    for (ramp, [rate, acceleration]) in ramps.into_iter().zip(derivatives) {
        ramp.rate = *rate;
        ramp.acceleration = *acceleration;
    }
    inputs
}

impl Model for QuarterCar {
    const CONTRACT: &'static Contract = &contract::CONTRACT;
    const INSTANCE_MAGIC: u64 = 0x5143_4152_464d_5532;
    const STATE_MAGIC: u64 = 0x5143_4152_5354_4154;
    const SERIAL_MAGIC: &'static [u8; 8] = b"QCARSTAT";
    const SERIAL_FORMAT_VERSION: u32 = 4;
    /// In the order of the ramps of [`step_inputs`].
    const INTERPOLATED_INPUTS: &'static [u32] = &[
        vr::ZG,
        vr::ROAD_VELOCITY,
        vr::STRUT_TOP_VELOCITY,
        vr::ACTUATOR_FORCE,
    ];

    type Settings = Settings;
    type Simulation = Simulation;
    type Cache = AnalyticCache;
    type Events = Events;

    fn build(settings: &Settings, start_s: f64) -> Simulation {
        settings.build_simulation(start_s)
    }

    fn changes_initial_state(old: &Settings, new: &Settings) -> bool {
        // The external road starts in equilibrium on zg.
        old.zg_m != new.zg_m
    }

    fn retune(simulation: &mut Simulation, old: &Settings, new: &Settings) {
        if old.suspension != new.suspension {
            simulation.set_suspension(new.suspension);
        }
    }

    fn initialized(settings: &Settings, time_s: f64) -> (String, Option<&'static str>) {
        let road = settings.road_source().name();
        let warning = settings.coupling().external_body.then_some(
            "body.source = 2: the body is another FMU's, so bodyAcceleration, comfort.*, stats.bodyAcceleration.* and analytic.* read 0 here; the body FMU knows them",
        );
        (
            format!("initialized at t = {time_s} s on the {road} road"),
            warning,
        )
    }

    #[inline]
    fn step(
        simulation: &mut Simulation,
        settings: &Settings,
        step_s: f64,
        derivatives: &InputDerivatives,
    ) -> Result<Events, String> {
        let input = step_inputs(settings, derivatives);
        simulation.checked_step(step_s, settings.speed_m_per_s, input)
    }

    fn warnings(events: Events, settings: &Settings) -> Vec<String> {
        let mut warnings = Vec::new();
        if let Some(at) = events.first_lift_off_s {
            warnings.push(format!(
                "at t = {at} s the tire left the road for the first time: tireDynamicLoad exceeded tire.staticLoad = {} N, so the contact force would be negative and the linear model (paper assumption 3) no longer holds; tire.liftOffCount counts such episodes",
                settings.suspension.static_tire_load_n()
            ));
        }
        if let Some(at) = events.first_limit_hit_s {
            warnings.push(format!(
                "at t = {at} s |suspensionDeflection| exceeded suspension.travelLimit = {} m for the first time; suspension.limitHits counts such episodes",
                settings.travel_limit_m
            ));
        }
        warnings
    }

    fn source(value_reference: u32) -> Source {
        match contract::quantity(value_reference) {
            Some(Quantity::Analytic(_)) => Source::Derived,
            Some(_) => Source::Simulation,
            None => Source::Settings,
        }
    }

    #[inline]
    fn state_outputs(
        simulation: &Simulation,
        settings: &Settings,
        value_references: &[u32],
        values: &mut [f64],
    ) -> bool {
        let view = simulation.view(&settings.inputs());
        for (&value_reference, value) in value_references.iter().zip(values.iter_mut()) {
            match contract::quantity(value_reference) {
                Some(Quantity::State(signal)) => {
                    // A value that is not finite is refused, by the general path; the array
                    // keeps what the importer gave for it.
                    let computed = signal.of(&view);
                    if !computed.is_finite() {
                        return false;
                    }
                    *value = computed;
                }
                _ => return false,
            }
        }
        true
    }

    fn simulated_real(simulation: &Simulation, settings: &Settings, value_reference: u32) -> f64 {
        match contract::quantity(value_reference) {
            Some(Quantity::State(signal)) => signal.of(&simulation.view(&settings.inputs())),
            Some(Quantity::SampledReal(sampled)) => sampled.of(simulation.statistics()),
            _ => f64::NAN,
        }
    }

    fn simulated_integer(simulation: &Simulation, value_reference: u32) -> i32 {
        match contract::quantity(value_reference) {
            Some(Quantity::SampledInteger(sampled)) => sampled.of(simulation.statistics()),
            _ => 0,
        }
    }

    fn derived_real(cache: &mut AnalyticCache, settings: &Settings, value_reference: u32) -> f64 {
        let Some(Quantity::Analytic(analytic)) = contract::quantity(value_reference) else {
            return f64::NAN;
        };
        // With an external body the sprung mass is another FMU's: no stationary body response
        // here, the values of speed 0 (all 0).
        let speed = if settings.coupling().external_body {
            0.0
        } else {
            settings.speed_m_per_s
        };
        let key = (settings.suspension, settings.road(), speed.to_bits());
        match cache {
            Some((cached, rms)) if *cached == key => analytic.of(rms),
            _ => {
                let rms = analytic_rms(&key.0, &key.1, speed);
                *cache = Some((key, rms));
                analytic.of(&rms)
            }
        }
    }

    fn why_not_interpolated(value_reference: u32) -> Option<&'static str> {
        (value_reference == vr::SPEED).then_some(
            "a derivative of speed is refused: the speed is held over each step (a ramp in speed has no closed-form exact step)",
        )
    }

    fn output_derivatives(
        simulation: &Simulation,
        settings: &Settings,
        derivatives: &InputDerivatives,
        value_references: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) {
        let input = step_inputs(settings, derivatives);
        let (first, second) = simulation.derivative_views(settings.speed_m_per_s, &input);
        for ((&value_reference, &order), value) in
            value_references.iter().zip(orders).zip(values.iter_mut())
        {
            let derivatives = if order == 1 { &first } else { &second };
            // Statistics change only at samples and the analytic values only with the
            // parameters and the speed: zero between them.
            *value = match contract::quantity(value_reference) {
                Some(Quantity::State(signal)) => signal.of(derivatives),
                _ => 0.0,
            };
        }
    }

    fn directional_derivative(
        settings: &Settings,
        initializing: bool,
        knowns: &[u32],
        seed: &[f64],
        unknowns: &[u32],
        sensitivity: &mut [f64],
    ) -> Result<(), Failure> {
        let mut seeds = Inputs::default();
        let mut speed_seed = 0.0;
        for (&known, &direction) in knowns.iter().zip(seed) {
            let slot = match known {
                vr::ZG => &mut seeds.zg_m.value,
                vr::ROAD_VELOCITY => &mut seeds.road_velocity_m_per_s.value,
                vr::STRUT_TOP_VELOCITY => &mut seeds.top_velocity_m_per_s.value,
                vr::ACTUATOR_FORCE => &mut seeds.actuator_force_n.value,
                vr::SPEED => &mut speed_seed,
                // The layer admits only the inputs above.
                _ => continue,
            };
            *slot += direction;
        }
        let coupling = settings.coupling();
        let external_road = settings.road_source().is_external();
        // The state outputs are linear in (state, inputs): their directional derivative is the
        // output evaluated on the seed. `zg` feeds through the road `zg` in effect (roadSource
        // 1), and in initialization mode the equilibrium start z1 = z2 = zg (roadSource 1 and 3);
        // the top velocity is the top mount's (external body); `road.velocity` only moves
        // integrated states and feeds through nothing.
        let zg_road = external_road && (initializing || !coupling.road_velocity_input);
        let zg_start = if external_road && initializing {
            seeds.zg_m.value
        } else {
            0.0
        };
        let wk = WkFilter::iso_2631();
        let seed_view = View {
            suspension: &settings.suspension,
            wk: &wk,
            x: [
                if coupling.external_body {
                    seeds.top_velocity_m_per_s.value
                } else {
                    0.0
                },
                zg_start,
                0.0,
                zg_start,
            ],
            w: [0.0; WK_STATES],
            road_m: if zg_road { seeds.zg_m.value } else { 0.0 },
            road_position_m: 0.0,
            actuator_n: seeds.actuator_force_n.value,
            body_outputs: !coupling.external_body,
        };
        let speed_derivative = if speed_seed != 0.0 && !coupling.external_body {
            analytic_rms_speed_derivative(
                &settings.suspension,
                &settings.road(),
                settings.speed_m_per_s,
            )
        } else {
            None
        };
        for (&unknown, out) in unknowns.iter().zip(sensitivity.iter_mut()) {
            *out = match contract::quantity(unknown) {
                Some(Quantity::State(signal)) => signal.of(&seed_view),
                Some(Quantity::Analytic(_)) if coupling.external_body => 0.0,
                Some(Quantity::Analytic(analytic)) if speed_seed != 0.0 => {
                    let d = speed_derivative.ok_or_else(|| {
                        let name = contract::CONTRACT.variable(unknown).map_or("", |v| v.name);
                        Failure::error(format!(
                            "d {name}/d speed does not exist at speed 0 (the RMS grows like the square root of the speed)"
                        ))
                    })?;
                    analytic.of(&d) * speed_seed
                }
                _ => 0.0,
            };
        }
        Ok(())
    }

    fn encode(simulation: &Simulation, w: &mut Writer) {
        simulation.encode(w);
    }

    fn decode(simulation: &mut Simulation, r: &mut Reader) -> Result<(), String> {
        simulation.decode(r)
    }
}
