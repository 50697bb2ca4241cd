//! VehicleBody bound to the FMI layer: its settings and how each call of the layer reaches the
//! body's physics in `src/model/vehicle_body/`.

use super::failure::Failure;
use super::model::{
    require_declared_range, with_start_values, Environment, EventUpdate, InputDerivatives, Model,
    ModelSettings, Notice, Source,
};
use super::state::Interface;
use crate::contract::vehicle_body::{self as contract, vr, Quantity};
use crate::contract::{Contract, Variable};
use crate::model::codec::{Reader, Writer};
use crate::model::comfort::WkFilter;
use crate::model::parameters::{require_sampling, Shown};
use crate::model::vehicle_body::tilt::SMALL_ANGLE_LIMIT_RAD;
use crate::model::vehicle_body::{
    seed_view, BodyParameters, BodySimulation, CONTINUOUS_STATES, CORNERS, NOMINALS,
};
use crate::model::{ParameterError, Ramp};

/// The rigid body of the 7-DOF vehicle, as an FMU.
#[derive(Debug, Clone)]
pub enum VehicleBody {}

/// Every settable value of one instance, as last accepted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// `mass`, `inertia.*`, `cg.toFrontAxle`, `wheelbase`, `track.*`, `seat.*`.
    pub body: BodyParameters,
    /// `stats.interval`, s.
    pub stats_interval_s: f64,
    /// `stats.start`, s.
    pub stats_start_s: f64,
    /// Input `frontLeft.force`, N.
    pub front_left_force_n: f64,
    /// Input `frontRight.force`, N.
    pub front_right_force_n: f64,
    /// Input `rearLeft.force`, N.
    pub rear_left_force_n: f64,
    /// Input `rearRight.force`, N.
    pub rear_right_force_n: f64,
    /// `returnWarnings`: a call in which the body passes the small angles returns fmi2Warning
    /// (false: fmi2OK, the warning logged).
    pub return_warnings: bool,
}

impl Default for Settings {
    /// The contract's start values.
    fn default() -> Self {
        let settings = Settings {
            body: BodyParameters::PAPER,
            stats_interval_s: 0.0,
            stats_start_s: 0.0,
            front_left_force_n: 0.0,
            front_right_force_n: 0.0,
            rear_left_force_n: 0.0,
            rear_right_force_n: 0.0,
            return_warnings: false,
        };
        with_start_values(settings, &contract::CONTRACT)
    }
}

impl Settings {
    /// The corner forces as set, N.
    pub fn forces_n(&self) -> [f64; CORNERS] {
        [
            self.front_left_force_n,
            self.front_right_force_n,
            self.rear_left_force_n,
            self.rear_right_force_n,
        ]
    }

    /// The corner forces over the next step, with the derivatives set for them.
    fn forces(&self, derivatives: &InputDerivatives) -> [Ramp; CORNERS] {
        let values = self.forces_n();
        std::array::from_fn(|i| Ramp {
            value: values[i],
            rate: derivatives[i][0],
            acceleration: derivatives[i][1],
        })
    }
}

impl ModelSettings for Settings {
    fn calculated_real(&self, value_reference: u32) -> Option<f64> {
        match value_reference {
            vr::SPRUNG_MASS_FRONT => Some(self.body.front_corner_mass_kg()),
            vr::SPRUNG_MASS_REAR => Some(self.body.rear_corner_mass_kg()),
            _ => None,
        }
    }

    fn validate_values(&self) -> Result<(), ParameterError> {
        self.body.validate()?;
        require_sampling(self.stats_start_s, self.stats_interval_s)?;
        self.check_inputs(&contract::CONTRACT)
    }

    /// Every input is a corner force within ±1e12 N: far beyond any vehicle (a hundred million
    /// tonnes-force), and where the body's motion and the squares of its comfort stay well
    /// inside floating point whatever the parameters (a force of 1e300 N squared to infinity
    /// in the first comfort sample).
    fn check_input(input: &Variable, value: f64) -> Result<(), ParameterError> {
        require_declared_range(
            input,
            value,
            "a strut's force; beyond it the body's comfort statistics would overflow",
        )
    }
}

// `SettingSlots`: value reference to field, from the contract's `field`s.
include!(concat!(env!("OUT_DIR"), "/VehicleBody/settings.rs"));

impl Model for VehicleBody {
    const CONTRACT: &'static Contract = &contract::CONTRACT;
    const INSTANCE_MAGIC: u64 = 0x5642_4f44_464d_5532;
    const STATE_MAGIC: u64 = 0x5642_4f44_5354_4154;
    const SERIAL_MAGIC: &'static [u8; 8] = b"VBODSTAT";
    const SERIAL_FORMAT_VERSION: u32 = 5;
    /// In the order of [`Settings::forces_n`].
    const INTERPOLATED_INPUTS: &'static [u32] = &[
        vr::FRONT_LEFT_FORCE,
        vr::FRONT_RIGHT_FORCE,
        vr::REAR_LEFT_FORCE,
        vr::REAR_RIGHT_FORCE,
    ];

    type Settings = Settings;
    type Simulation = BodySimulation;
    type Cache = ();
    /// When an episode past the small angles began in the call, s.
    type Events = Option<f64>;

    fn build(
        settings: &Settings,
        start_s: f64,
        _interface: Interface,
        _environment: &Environment,
    ) -> Result<BodySimulation, String> {
        let plan = BodySimulation::plan(settings.stats_start_s, settings.stats_interval_s);
        Ok(BodySimulation::new(
            settings.body,
            plan,
            start_s,
            &settings.forces_n(),
        ))
    }

    fn changes_initial_state(old: &Settings, new: &Settings) -> bool {
        // A comfort sample due at the start takes the forces then.
        old.forces_n() != new.forces_n()
    }

    fn initialized(_: &Settings, time_s: f64) -> String {
        format!("initialized at t = {time_s} s in static equilibrium")
    }

    #[inline]
    fn step(
        simulation: &mut BodySimulation,
        settings: &Settings,
        step_s: f64,
        derivatives: &InputDerivatives,
    ) -> Result<Option<f64>, String> {
        simulation.step(step_s, &settings.forces(derivatives))
    }

    #[inline]
    fn listen(simulation: &mut BodySimulation, on: bool) {
        simulation.listen(on);
    }

    #[inline]
    fn has_notices(simulation: &BodySimulation) -> bool {
        simulation.has_tilts()
    }

    fn notices(simulation: &mut BodySimulation, _settings: &Settings) -> Vec<Notice> {
        simulation
            .take_tilts()
            .into_iter()
            .map(|tilt| Notice {
                warning: true,
                message: format!(
                    "at t = {} s the body's pitch = {} rad and roll = {} rad are past {} rad, beyond the small angles the linear rigid body holds (a vehicle tumbling, not riding): heave, pitch, roll and the loads from here on are the linear model's, not a vehicle's",
                    Shown(tilt.time_s),
                    Shown(tilt.pitch_rad),
                    Shown(tilt.roll_rad),
                    SMALL_ANGLE_LIMIT_RAD
                ),
            })
            .collect()
    }

    #[inline]
    fn returns_warnings(settings: &Settings) -> bool {
        settings.return_warnings
    }

    fn source(value_reference: u32) -> Source {
        match contract::quantity(value_reference) {
            Some(_) => Source::Simulation,
            None => Source::Settings,
        }
    }

    #[inline]
    fn state_outputs(
        simulation: &BodySimulation,
        settings: &Settings,
        value_references: &[u32],
        values: &mut [f64],
    ) -> bool {
        let view = simulation.view(&settings.forces_n());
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

    fn simulated_real(
        simulation: &BodySimulation,
        settings: &Settings,
        value_reference: u32,
    ) -> f64 {
        match contract::quantity(value_reference) {
            Some(Quantity::State(signal)) => signal.of(&simulation.view(&settings.forces_n())),
            Some(Quantity::SampledReal(sampled)) => sampled.of(simulation.statistics()),
            _ => f64::NAN,
        }
    }

    fn simulated_integer(simulation: &BodySimulation, value_reference: u32) -> i32 {
        match contract::quantity(value_reference) {
            Some(Quantity::SampledInteger(sampled)) => sampled.of(simulation.statistics()),
            _ => 0,
        }
    }

    fn output_derivatives(
        simulation: &BodySimulation,
        settings: &Settings,
        derivatives: &InputDerivatives,
        value_references: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) {
        let (first, second) = simulation.derivative_views(&settings.forces(derivatives));
        for ((&value_reference, &order), value) in
            value_references.iter().zip(orders).zip(values.iter_mut())
        {
            let view = if order == 1 { &first } else { &second };
            // The comfort statistics change only at samples: zero between them.
            *value = match contract::quantity(value_reference) {
                Some(Quantity::State(signal)) => signal.of(view),
                _ => 0.0,
            };
        }
    }

    fn directional_derivative(
        _simulation: Option<&Self::Simulation>,
        settings: &Settings,
        _initializing: bool,
        knowns: &[u32],
        seed: &[f64],
        unknowns: &[u32],
        sensitivity: &mut [f64],
    ) -> Result<(), Failure> {
        // Only the accelerations feed through the forces, alike in every mode: the states
        // start at rest whatever the forces.
        let mut seed_n = [0.0; CORNERS];
        for (&known, &direction) in knowns.iter().zip(seed) {
            if let Some(corner) = Self::INTERPOLATED_INPUTS.iter().position(|&i| i == known) {
                seed_n[corner] += direction;
            }
        }
        let wk = WkFilter::iso_2631();
        let view = seed_view(&settings.body, &wk, &seed_n);
        for (&unknown, out) in unknowns.iter().zip(sensitivity.iter_mut()) {
            *out = match contract::quantity(unknown) {
                Some(Quantity::State(signal)) => signal.of(&view),
                _ => 0.0,
            };
        }
        Ok(())
    }

    fn encode(simulation: &BodySimulation, w: &mut Writer) {
        simulation.encode(w);
    }

    // Model Exchange: one body serves both interfaces (its states are the same).
    fn continuous_states(simulation: &BodySimulation, _settings: &Settings, out: &mut [f64]) {
        out.copy_from_slice(&simulation.continuous_states());
    }

    fn set_continuous_states(simulation: &mut BodySimulation, x: &[f64]) -> Result<(), String> {
        let x = x
            .try_into()
            .map_err(|_| "not the model's number of states")?;
        simulation.set_continuous_states(x);
        Ok(())
    }

    fn set_time(simulation: &mut BodySimulation, time_s: f64) -> Result<(), String> {
        simulation.set_time(time_s);
        Ok(())
    }

    #[inline]
    fn derivatives(simulation: &BodySimulation, settings: &Settings, out: &mut [f64]) {
        let rates = simulation.rates(&simulation.continuous_states(), &settings.forces_n());
        out.copy_from_slice(&rates);
    }

    fn nominals() -> &'static [f64] {
        &NOMINALS
    }

    fn event(
        simulation: &mut BodySimulation,
        settings: &Settings,
    ) -> Result<EventUpdate<Option<f64>>, String> {
        let (next_time_s, tilted_s) = simulation.event(&settings.forces_n());
        Ok(EventUpdate {
            events: tilted_s,
            next_time_s: Some(next_time_s),
            note: None,
        })
    }

    fn continuous_directional_derivative(
        simulation: &BodySimulation,
        _settings: &Settings,
        knowns: &[u32],
        seed: &[f64],
        unknowns: &[u32],
        sensitivity: &mut [f64],
    ) -> Result<(), Failure> {
        let mut dx = [0.0; CONTINUOUS_STATES];
        let mut dforces_n = [0.0; CORNERS];
        for (&known, &direction) in knowns.iter().zip(seed) {
            if let Some(i) = contract::STATES.iter().position(|&s| s == known) {
                dx[i] += direction;
            } else if let Some(corner) = Self::INTERPOLATED_INPUTS.iter().position(|&i| i == known)
            {
                dforces_n[corner] += direction;
            }
        }
        // The equations and the outputs are linear: along a direction, they are its values.
        let rates = simulation.rates(&dx, &dforces_n);
        let view = simulation.view_along(&dx, &dforces_n);
        for (&unknown, out) in unknowns.iter().zip(sensitivity.iter_mut()) {
            *out = if let Some(i) = contract::DERIVATIVES.iter().position(|&d| d == unknown) {
                rates[i]
            } else {
                match contract::quantity(unknown) {
                    Some(Quantity::State(signal)) => signal.of(&view),
                    _ => 0.0,
                }
            };
        }
        Ok(())
    }

    fn decode(simulation: &mut BodySimulation, r: &mut Reader) -> Result<(), String> {
        simulation.decode(r)
    }
}
