//! QuarterCar bound to the FMI layer: its settings (`settings.rs`) and how each call of the
//! layer reaches the quarter car's physics in `src/model/`.

pub mod notices;
pub mod run;
pub mod settings;

use super::failure::Failure;
use super::model::{Environment, EventUpdate, InputDerivatives, Model, Notice, Source};
use super::state::Interface;
use crate::contract::quarter_car::{self as contract, vr, Quantity};
use crate::contract::Contract;
use crate::model::codec::{Reader, Writer};
use crate::model::comfort::{WkFilter, WK_STATES};
use crate::model::covariance::{analytic_rms, analytic_rms_speed_derivative, StationaryRms};
use crate::model::rest::{at_rest, wheel_rest_sensitivity};
use crate::model::simulation::continuous::{self as continuous, ContinuousInputs};
use crate::model::{Events, Inputs, RoadParameters, SuspensionParameters, View};
use run::{continuous_inputs, Run};
use settings::Settings;

/// The quarter car of the paper, as an FMU.
#[derive(Debug, Clone)]
pub enum QuarterCar {}

/// The analytic stationary RMS, with the inputs it was computed for (computed when first
/// read after a parameter or the speed changed).
pub type AnalyticCache = Option<((SuspensionParameters, RoadParameters, u64), StationaryRms)>;

/// The Model Exchange quarter car of `run` (the layer calls the continuous-time primitives
/// only on Model Exchange instances).
fn integrated_mut(run: &mut Run) -> Result<&mut continuous::ContinuousQuarterCar, String> {
    match run {
        Run::Integrated(model) => Ok(model),
        Run::Exact(_) => Err("not a Model Exchange instance".into()),
    }
}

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
    const SERIAL_FORMAT_VERSION: u32 = 11;
    /// In the order of the ramps of `step_inputs`.
    const INTERPOLATED_INPUTS: &'static [u32] = &[
        vr::ZG,
        vr::ROAD_VELOCITY,
        vr::STRUT_TOP_VELOCITY,
        vr::ACTUATOR_FORCE,
    ];

    type Settings = Settings;
    type Simulation = Run;
    type Cache = AnalyticCache;
    type Events = Events;

    fn build(
        settings: &Settings,
        start_s: f64,
        interface: Interface,
        environment: &Environment,
    ) -> Result<Run, String> {
        Ok(match interface {
            Interface::CoSimulation => Run::Exact(settings.build_simulation(start_s, environment)?),
            Interface::ModelExchange => {
                Run::Integrated(settings.build_continuous(start_s, environment)?)
            }
        })
    }

    fn changes_initial_state(old: &Settings, new: &Settings) -> bool {
        // The external road starts in equilibrium on zg.
        old.zg_m != new.zg_m
    }

    fn retune(simulation: &mut Run, old: &Settings, new: &Settings) {
        if old.suspension != new.suspension {
            simulation.set_suspension(new.model_suspension());
        }
    }

    fn initialized(settings: &Settings, time_s: f64) -> String {
        let road = settings.road_source().name();
        let body = if settings.coupling().external_body {
            "; body.source = 2: the top mount starts at 0, where the body FMU's static equilibrium is, and the wheel where the strut and the tire balance on the road's first height; bodyAcceleration, comfort.*, stats.bodyAcceleration.* and analytic.* read 0 here (the body FMU knows them)"
        } else {
            ", the corner at rest on the road's first height"
        };
        format!("initialized at t = {time_s} s on the {road} road{body}")
    }

    #[inline]
    fn step(
        simulation: &mut Run,
        settings: &Settings,
        step_s: f64,
        derivatives: &InputDerivatives,
    ) -> Result<Events, String> {
        let Run::Exact(simulation) = simulation else {
            return Err("a Model Exchange instance takes no steps".into());
        };
        let input = step_inputs(settings, derivatives);
        simulation.checked_step(step_s, settings.speed_m_per_s, input)
    }

    #[inline]
    fn listen(simulation: &mut Run, on: bool) {
        simulation.listen(on);
    }

    #[inline]
    fn has_notices(simulation: &Run) -> bool {
        simulation.has_occurrences()
    }

    fn notices(simulation: &mut Run, settings: &Settings) -> Vec<Notice> {
        notices::describe(&simulation.take_occurrences(), settings)
    }

    #[inline]
    fn returns_warnings(settings: &Settings) -> bool {
        settings.return_warnings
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
        simulation: &Run,
        settings: &Settings,
        value_references: &[u32],
        values: &mut [f64],
    ) -> bool {
        let view = simulation.view(settings);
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

    fn simulated_real(simulation: &Run, settings: &Settings, value_reference: u32) -> f64 {
        match contract::quantity(value_reference) {
            Some(Quantity::State(signal)) => signal.of(&simulation.view(settings)),
            Some(Quantity::SampledReal(sampled)) => sampled.of(simulation.statistics()),
            _ => f64::NAN,
        }
    }

    fn simulated_integer(simulation: &Run, value_reference: u32) -> i32 {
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
        simulation: &Run,
        settings: &Settings,
        derivatives: &InputDerivatives,
        value_references: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) {
        // A Co-Simulation function: the layer refuses it for Model Exchange instances.
        let Run::Exact(simulation) = simulation else {
            return;
        };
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
        simulation: Option<&Run>,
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
        // (Under an external body the top mount starts at 0 and the wheel balances between
        // the strut and the tire: `z1 = s zg`, `s` of the modes at rest.)
        let zg_start = if external_road && initializing {
            seeds.zg_m.value
        } else {
            0.0
        };
        let (top_start, wheel_start) = if coupling.external_body {
            let rest = at_rest(settings.model_suspension(), settings.zg_m, true);
            (0.0, wheel_rest_sensitivity(&rest.suspension) * zg_start)
        } else {
            (zg_start, zg_start)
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
                top_start,
                0.0,
                wheel_start,
            ],
            w: [0.0; WK_STATES],
            road_m: if zg_road { seeds.zg_m.value } else { 0.0 },
            road_position_m: 0.0,
            actuator_n: seeds.actuator_force_n.value,
            body_outputs: !coupling.external_body,
            // In flight the tire's load is the static load whatever the inputs.
            flight_load_n: simulation
                .is_some_and(|run| run.suspension().in_flight())
                .then_some(0.0),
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

    fn encode(simulation: &Run, w: &mut Writer) {
        simulation.encode(w);
    }

    fn decode(simulation: &mut Run, r: &mut Reader) -> Result<(), String> {
        simulation.decode(r)
    }

    fn continuous_states(simulation: &Run, settings: &Settings, out: &mut [f64]) {
        match simulation {
            Run::Integrated(model) => out.copy_from_slice(model.states()),
            Run::Exact(simulation) => {
                out.copy_from_slice(&simulation.continuous_values(&continuous_inputs(settings)).0)
            }
        }
    }

    fn set_continuous_states(simulation: &mut Run, x: &[f64]) -> Result<(), String> {
        let x = x
            .try_into()
            .map_err(|_| "not the model's number of states")?;
        integrated_mut(simulation)?.set_states(x);
        Ok(())
    }

    fn set_time(simulation: &mut Run, time_s: f64) -> Result<(), String> {
        integrated_mut(simulation)?.set_time(time_s);
        Ok(())
    }

    #[inline]
    fn derivatives(simulation: &Run, settings: &Settings, out: &mut [f64]) {
        let inputs = continuous_inputs(settings);
        match (simulation, out.try_into()) {
            (Run::Integrated(model), Ok(out)) => model.derivatives(&inputs, out),
            (Run::Exact(simulation), Ok(out)) => *out = simulation.continuous_values(&inputs).1,
            _ => {}
        }
    }

    fn event_indicators(simulation: &Run, settings: &Settings, out: &mut [f64]) {
        if let (Run::Integrated(model), Ok(out)) = (simulation, out.try_into()) {
            model.event_indicators(&continuous_inputs(settings), out);
        }
    }

    fn nominals() -> &'static [f64] {
        &continuous::NOMINALS
    }

    fn event(simulation: &mut Run, settings: &Settings) -> Result<EventUpdate<Events>, String> {
        let model = integrated_mut(simulation)?;
        let outcome = model.event(&continuous_inputs(settings));
        let road = outcome.road;
        let note = if road.cells_entered + road.bump_edges > 0 {
            Some(format!(
                "at t = {} s the wheel entered {} noise cell(s), now cell {}, and reached {} bump edge(s)",
                model.time_s(),
                road.cells_entered,
                road.cell,
                road.bump_edges
            ))
        } else if outcome.rows_passed > 0 {
            Some(format!(
                "at t = {} s the wheel reached {} row(s) of the measured road, now at u = {} m",
                model.time_s(),
                outcome.rows_passed,
                model.states()[continuous::ROAD_POSITION]
            ))
        } else {
            None
        };
        Ok(EventUpdate {
            events: outcome.events,
            next_time_s: outcome.next_time_s,
            note,
        })
    }

    fn continuous_directional_derivative(
        simulation: &Run,
        settings: &Settings,
        knowns: &[u32],
        seed: &[f64],
        unknowns: &[u32],
        sensitivity: &mut [f64],
    ) -> Result<(), Failure> {
        let Run::Integrated(model) = simulation else {
            return Err(Failure::error("not a Model Exchange instance"));
        };
        let mut dx = [0.0; continuous::CONTINUOUS_STATES];
        let mut du = ContinuousInputs::default();
        for (&known, &direction) in knowns.iter().zip(seed) {
            if let Some(i) = contract::STATES.iter().position(|&s| s == known) {
                dx[i] += direction;
                continue;
            }
            let slot = match known {
                vr::ZG => &mut du.zg_m,
                vr::ROAD_VELOCITY => &mut du.road_velocity_m_per_s,
                vr::STRUT_TOP_VELOCITY => &mut du.top_velocity_m_per_s,
                vr::ACTUATOR_FORCE => &mut du.actuator_force_n,
                vr::SPEED => &mut du.speed_m_per_s,
                // The layer admits only the inputs and states.
                _ => continue,
            };
            *slot += direction;
        }
        let inputs = continuous_inputs(settings);
        let mut rates = [0.0; continuous::CONTINUOUS_STATES];
        model.derivatives_along(&inputs, &dx, &du, &mut rates);
        let view = model.view_along(&dx, &du);
        for (&unknown, out) in unknowns.iter().zip(sensitivity.iter_mut()) {
            if let Some(i) = contract::DERIVATIVES.iter().position(|&d| d == unknown) {
                *out = rates[i];
                continue;
            }
            *out = match contract::quantity(unknown) {
                Some(Quantity::State(signal)) => signal.of(&view),
                // The analytic values depend on the speed alone among the knowns: as in
                // Co-Simulation.
                Some(Quantity::Analytic(_)) => {
                    let mut one = [0.0];
                    Self::directional_derivative(
                        None,
                        settings,
                        false,
                        &[vr::SPEED],
                        &[du.speed_m_per_s],
                        &[unknown],
                        &mut one,
                    )?;
                    one[0]
                }
                _ => 0.0,
            };
        }
        Ok(())
    }
}
