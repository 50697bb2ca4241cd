//! The quarter car as an ordinary differential equation, for Model Exchange: the importer's
//! solver integrates the continuous states, this file gives their derivatives, the event
//! indicators and what happens at an event. The equations are those the exact Co-Simulation
//! step solves in closed form (docs/DESIGN.md, "The model" and "The road generator"):
//!
//! ```text
//! m2 z2'' = -c (z2' - z1') - ks (z2 - z1) + u          (own body; else z2' is strut.topVelocity)
//! m1 z1'' =  c (z2' - z1') + ks (z2 - z1) - kw (z1 - zg) - u   (on the road; in flight the
//!                                                          tire's term is -tire.staticLoad)
//! zn'     =  speed (-2π n1 zn + gain ξ_k)               (generated road, ξ_k held on cell k)
//! x'      =  speed                                      (the wheel's place on the road)
//! w'      =  A_wk w + B_wk z2''                          (ISO 2631-1 Wk filter)
//! ```
//!
//! On the generated road `zg = zn + (h/2) (1 - cos 2π (x - start) / L)` on the bump, `zn`
//! elsewhere; on the external road `zg` is the input, or the state `∫ road.velocity dt`; on a
//! measured road the track's height at `x`, linear between its rows (`measured.rs`).
//!
//! The discrete state changes only at events: the noise `ξ_k` when the wheel enters a new
//! cell, a measured road's piece when the wheel reaches a row, the bump's term at its edges (an event indicator each, on the travelled distance, and
//! a time event for each predicted from the speed), and the statistics sampled at
//! `stats.interval` (time events); so do the corner's modes (the damper's stroke, the tire's
//! contact, the stops), each at the zero of its event indicator. No continuous state jumps: `zn` is
//! continuous across cells, the bump's term is 0 at both edges, and the modes' forces agree
//! where they switch.

mod equations;
mod measured;
mod road;
mod states;

pub use equations::Equations;
use measured::MeasuredRoad;
use road::GeneratedRoad;
pub use road::RoadEvents;
pub use states::*;

use super::super::clock::{ClockLabels, SampledClock};
use super::super::codec::{Reader, Writer};
use super::super::comfort::WkFilter;
use super::super::journal::{Happening, Journal, Occurrence};
use super::super::outputs::{self, View};
use super::super::parameters::{
    BumpParameters, DamperStroke, Modes, RoadParameters, StopContact, SuspensionParameters,
    TireContact, TwoModes,
};
use super::super::rest;
use super::super::statistics::{Events, Sample, SamplingPlan, Statistics};
use super::super::suspension::{StateSpace, BODY_VELOCITY, STATES, WHEEL_VELOCITY};
use super::values::{Coupling, RoadSource};
use crate::model::track::TrackProfile;
use std::sync::Arc;

/// The road a [`ContinuousQuarterCar`] starts on.
#[derive(Debug, Clone, PartialEq)]
pub enum ContinuousRoad {
    /// The external road (`zg`, or the integral of `road.velocity` as the coupling says),
    /// `zg` at the start.
    External {
        /// `zg` at the start, m.
        zg0_m: f64,
    },
    /// The generated road with its bump.
    Generated(RoadParameters, BumpParameters),
    /// A measured road's track.
    Measured(Arc<TrackProfile>),
}

/// What the saved continuous model calls its clock's values.
const CLOCK_LABELS: ClockLabels = ClockLabels {
    time: "the time",
    compensation: "the time compensation",
    sample: "sample",
};

/// The quarter car for an importer's solver: its continuous states as the solver last set
/// them, the discrete state, and the statistics sampled at time events.
#[derive(Debug, Clone)]
pub struct ContinuousQuarterCar {
    suspension: SuspensionParameters,
    space: StateSpace,
    wk: WkFilter,
    source: RoadSource,
    external_body: bool,
    road: Option<GeneratedRoad>,
    measured: Option<MeasuredRoad>,
    x: [f64; CONTINUOUS_STATES],
    /// The time the solver set, with the statistics; the compensation stays 0.
    clock: SampledClock,
    /// The time of the last event, s: the modes hold since (for the time in flight).
    last_event_s: f64,
    /// The events and warnings of the current event, for the log (not saved).
    journal: Journal,
}

/// What an event left: the results beyond what the model promises among its samples (the
/// changes of mode it handles go to the journal), what the road did,
/// and when the next time event is due.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventOutcome {
    /// Results beyond what the model promises among the samples taken, for warnings.
    pub events: Events,
    /// What the road's discrete state did (all 0 on the external road).
    pub road: RoadEvents,
    /// Rows of a measured road the wheel reached.
    pub rows_passed: u32,
    /// The next time event, s.
    pub next_time_s: Option<f64>,
}

impl ContinuousQuarterCar {
    /// A quarter car at `start_s` in static equilibrium on the road under it, as
    /// [`super::Simulation::new`] starts: on `road`, the wheel at `offset_m` along it (the
    /// generated road's own offset on that road), coupled as `coupling` says.
    pub fn new(
        suspension: SuspensionParameters,
        road: ContinuousRoad,
        offset_m: f64,
        coupling: Coupling,
        start_s: f64,
        sampling: SamplingPlan,
    ) -> Self {
        let (mut source, mut generated_road, mut measured, mut position_m) =
            (RoadSource::External, None, None, offset_m);
        let mut zg0_m = 0.0;
        match road {
            ContinuousRoad::Generated(road, bump) => {
                source = RoadSource::Generated;
                generated_road = Some(GeneratedRoad::at(road, bump, road.offset_m));
                position_m = road.offset_m;
            }
            ContinuousRoad::Measured(track) => {
                source = RoadSource::Measured;
                measured = Some(MeasuredRoad::at(track, offset_m));
            }
            ContinuousRoad::External { zg0_m: zg0 } => {
                zg0_m = zg0;
                if coupling.road_velocity_input {
                    source = RoadSource::RoadVelocity;
                }
            }
        }
        let mut x = [0.0; CONTINUOUS_STATES];
        x[ROAD_POSITION] = position_m;
        let zg0 = match (&generated_road, &measured) {
            (Some(generated), _) => {
                x[ROAD_NOISE] = generated.profile.displacement_at(position_m);
                x[ROAD_NOISE] + generated.bump_m(position_m).0
            }
            (None, Some(measured)) => measured.height_m(position_m).0,
            (None, None) => zg0_m,
        };
        if source == RoadSource::RoadVelocity {
            x[ROAD_DISPLACEMENT] = zg0;
        }
        let road = generated_road;
        // At rest as in Co-Simulation: under an external body the top mount at 0 and the
        // wheel where the strut and the tire balance.
        let rest = rest::at_rest(suspension, zg0, coupling.external_body);
        let suspension = rest.suspension;
        x[..STATES].copy_from_slice(&rest.x);
        let mut model = Self {
            space: suspension.state_space(),
            suspension,
            wk: WkFilter::iso_2631(),
            source,
            external_body: coupling.external_body,
            road,
            measured,
            x,
            clock: SampledClock::new(sampling, start_s),
            last_event_s: start_s,
            journal: Journal::default(),
        };
        if model.clock.sample_due_now() {
            // The external road's zg is its start value here, as in Co-Simulation.
            let inputs = ContinuousInputs {
                zg_m: zg0_m,
                ..ContinuousInputs::default()
            };
            model.take_sample(&inputs, &mut Events::default());
        }
        model
    }

    /// The suspension parameters in use.
    pub fn suspension(&self) -> &SuspensionParameters {
        &self.suspension
    }

    /// Takes new (validated) suspension parameters (tunable ones, in event mode).
    /// The modes (the damper's stroke, the tire's contact, the stops) are the run's: they are kept.
    pub fn set_suspension(&mut self, suspension: SuspensionParameters) {
        self.clock.statistics.plan.static_load_n = suspension.static_tire_load_n();
        let suspension = suspension.in_modes(self.suspension.modes);
        self.space = suspension.state_space();
        self.suspension = suspension;
    }

    /// The deflection rate `z2' - z1'` (the top mount's velocity for an external body), m/s,
    /// and its rate, m/s² (without the top mount's acceleration, which Model Exchange does
    /// not know), under `inputs`.
    fn deflection_rates(&self, inputs: &ContinuousInputs) -> (f64, f64) {
        let x = self.view(inputs).x;
        let mut rates = [0.0; CONTINUOUS_STATES];
        self.derivatives(inputs, &mut rates);
        (
            x[BODY_VELOCITY] - x[WHEEL_VELOCITY],
            rates[BODY_VELOCITY] - rates[WHEEL_VELOCITY],
        )
    }

    /// The time the solver last set, s.
    pub fn time_s(&self) -> f64 {
        self.clock.time_s()
    }

    /// The running statistics.
    pub fn statistics(&self) -> &Statistics {
        &self.clock.statistics
    }

    /// The continuous states, in the contract's order.
    pub fn states(&self) -> &[f64; CONTINUOUS_STATES] {
        &self.x
    }

    /// Sets the continuous states (finite: the FMI layer refuses others).
    pub fn set_states(&mut self, x: &[f64; CONTINUOUS_STATES]) {
        self.x = *x;
    }

    /// Sets the time (finite, and not before the last event: the FMI layer checks both).
    pub fn set_time(&mut self, time_s: f64) {
        self.clock.set_time(time_s);
    }

    /// The road displacement under the tire, m.
    pub fn road_displacement(&self, inputs: &ContinuousInputs) -> f64 {
        if let Some(measured) = &self.measured {
            return measured.height_m(self.x[ROAD_POSITION]).0;
        }
        match (&self.road, self.source) {
            (Some(road), _) => self.x[ROAD_NOISE] + road.bump_m(self.x[ROAD_POSITION]).0,
            (None, RoadSource::RoadVelocity) => self.x[ROAD_DISPLACEMENT],
            (None, _) => inputs.zg_m,
        }
    }

    /// The equations, for this model's parameters and coupling.
    fn equations(&self) -> Equations<'_> {
        Equations {
            suspension: &self.suspension,
            space: &self.space,
            wk: &self.wk,
            source: self.source,
            external_body: self.external_body,
        }
    }

    /// The time derivatives of the continuous states at the current time and states.
    pub fn derivatives(&self, inputs: &ContinuousInputs, out: &mut [f64; CONTINUOUS_STATES]) {
        let x = &self.x;
        let noise_rate = self.road.as_ref().map_or(0.0, |road| {
            inputs.speed_m_per_s
                * (-road.profile.decay_per_m * x[ROAD_NOISE] + road.profile.noise_gain * road.xi)
        });
        let zg = self.road_displacement(inputs);
        self.equations().rates(x, zg, noise_rate, inputs, out);
    }

    /// The directional derivative of [`Self::derivatives`] along the states' direction `dx`
    /// and the inputs' `du`: exact (the equations are linear but for the speed's products and
    /// the bump's cosine, which are differentiated here).
    pub fn derivatives_along(
        &self,
        inputs: &ContinuousInputs,
        dx: &[f64; CONTINUOUS_STATES],
        du: &ContinuousInputs,
        out: &mut [f64; CONTINUOUS_STATES],
    ) {
        let equations = self.equations();
        let suspension = equations.suspension_state(dx, du);
        let dzg = self.road_along(dx, du);
        equations.linear_rates(suspension, dzg, du.actuator_force_n, &dx[WK_FIRST..], out);
        let speed = inputs.speed_m_per_s;
        out[ROAD_NOISE] = match &self.road {
            Some(road) => {
                let decay = road.profile.decay_per_m;
                let level = -decay * self.x[ROAD_NOISE] + road.profile.noise_gain * road.xi;
                speed * (-decay * dx[ROAD_NOISE]) + du.speed_m_per_s * level
            }
            None => 0.0,
        };
        out[ROAD_DISPLACEMENT] = if self.source == RoadSource::RoadVelocity {
            du.road_velocity_m_per_s
        } else {
            0.0
        };
        out[ROAD_POSITION] = du.speed_m_per_s;
    }

    /// The directional derivative of the road displacement.
    fn road_along(&self, dx: &[f64; CONTINUOUS_STATES], du: &ContinuousInputs) -> f64 {
        if let Some(measured) = &self.measured {
            return measured.height_m(self.x[ROAD_POSITION]).1 * dx[ROAD_POSITION];
        }
        match (&self.road, self.source) {
            (Some(road), _) => {
                dx[ROAD_NOISE] + road.bump_m(self.x[ROAD_POSITION]).1 * dx[ROAD_POSITION]
            }
            (None, RoadSource::RoadVelocity) => dx[ROAD_DISPLACEMENT],
            (None, _) => du.zg_m,
        }
    }

    /// The outputs' view of the current states and inputs.
    pub fn view(&self, inputs: &ContinuousInputs) -> View<'_> {
        self.view_of(&self.x, inputs, self.road_displacement(inputs))
    }

    /// The view of a direction `dx`, `du`: the state outputs, linear in the view, evaluated
    /// on it are their directional derivatives.
    pub fn view_along(&self, dx: &[f64; CONTINUOUS_STATES], du: &ContinuousInputs) -> View<'_> {
        self.view_of(dx, du, self.road_along(dx, du))
            .of_derivatives()
    }

    /// The view of states `x` under `inputs` and the road `zg_m` (values or a direction).
    fn view_of(
        &self,
        x: &[f64; CONTINUOUS_STATES],
        inputs: &ContinuousInputs,
        zg_m: f64,
    ) -> View<'_> {
        View {
            suspension: &self.suspension,
            wk: &self.wk,
            x: self.equations().suspension_state(x, inputs),
            w: std::array::from_fn(|i| x[WK_FIRST + i]),
            road_m: zg_m,
            road_position_m: x[ROAD_POSITION],
            actuator_n: inputs.actuator_force_n,
            body_outputs: !self.external_body,
            flight_load_n: self.suspension.flight_load_n(),
        }
    }

    /// The event indicators: the distance to the next cell boundary and to the next bump
    /// edge (negative before it, crossing zero as the wheel reaches it), 1 where there is
    /// none ahead; and with an asymmetric damper the deflection rate, whose sign is the
    /// stroke (1 with a symmetric one).
    pub fn event_indicators(&self, inputs: &ContinuousInputs, out: &mut [f64; EVENT_INDICATORS]) {
        let position = self.x[ROAD_POSITION];
        let [cell, edge] = match (&self.road, &self.measured) {
            (Some(road), _) => [
                position - road.cell_end_m(),
                road.next_edge_m().map_or(1.0, |edge| position - edge),
            ],
            // A measured road's rows take the cells' indicator.
            (None, Some(measured)) if measured.piece_end_m().is_finite() => {
                [position - measured.piece_end_m(), 1.0]
            }
            _ => [1.0, 1.0],
        };
        let view = self.view(inputs);
        let stroke = if self.suspension.is_asymmetric() {
            view.x[BODY_VELOCITY] - view.x[WHEEL_VELOCITY]
        } else {
            1.0
        };
        let contact = if self.suspension.unilateral_tire {
            self.suspension.linear_tire_force_n(&view.x, view.road_m)
        } else {
            1.0
        };
        let bump_stop = if self.suspension.has_bump_stop() {
            self.suspension.bump_stop_clearance_m(&view.x)
        } else {
            1.0
        };
        let rebound_stop = if self.suspension.has_rebound_stop() {
            self.suspension.rebound_stop_clearance_m(&view.x)
        } else {
            1.0
        };
        *out = [cell, edge, stroke, contact, bump_stop, rebound_stop];
    }

    /// The linear tire's force `tire.staticLoad - kw (z1 - zg)`, N, and its rate, N/s, under
    /// `inputs` (the external road's `zg` held: its rate is the importer's to announce by an
    /// event).
    fn contact_rates(&self, inputs: &ContinuousInputs) -> (f64, f64) {
        let view = self.view(inputs);
        let mut rates = [0.0; CONTINUOUS_STATES];
        self.derivatives(inputs, &mut rates);
        let road_rate = match (&self.road, self.source) {
            (None, RoadSource::Measured) => self.measured.as_ref().map_or(0.0, |measured| {
                measured.height_m(self.x[ROAD_POSITION]).1 * rates[ROAD_POSITION]
            }),
            (Some(road), _) => {
                rates[ROAD_NOISE] + road.bump_m(self.x[ROAD_POSITION]).1 * rates[ROAD_POSITION]
            }
            (None, RoadSource::RoadVelocity) => rates[ROAD_DISPLACEMENT],
            (None, _) => 0.0,
        };
        (
            self.suspension.linear_tire_force_n(&view.x, view.road_m),
            -self.suspension.tire_stiffness_n_per_m * (view.x[WHEEL_VELOCITY] - road_rate),
        )
    }

    /// Puts the corner in the modes its state is about to move in (as the Co-Simulation step
    /// does at each change it locates): the contact and the stops first, then the stroke,
    /// whose rate sees the accelerations in the new modes. Counts a lift-off and a stop's
    /// engagement at the current time, and notes each change in the journal.
    fn enter_modes_ahead(&mut self, inputs: &ContinuousInputs) {
        let modes = self.suspension.modes;
        let mut ahead = modes;
        if self.suspension.unilateral_tire {
            let (force, rate) = self.contact_rates(inputs);
            ahead.contact = TireContact::ahead(force, rate, modes.contact);
        }
        // The stops' functions are the deflection plus or minus a clearance: their rates are
        // the deflection rate's, whatever the modes.
        let x = self.view(inputs).x;
        let (deflection_rate, _) = self.deflection_rates(inputs);
        if self.suspension.has_bump_stop() {
            let clearance_m = self.suspension.bump_stop_clearance_m(&x);
            ahead.bump_stop = StopContact::ahead(clearance_m, deflection_rate, modes.bump_stop);
        }
        if self.suspension.has_rebound_stop() {
            let clearance_m = self.suspension.rebound_stop_clearance_m(&x);
            ahead.rebound_stop =
                StopContact::ahead(clearance_m, -deflection_rate, modes.rebound_stop);
        }
        if modes.contact == TireContact::Road && ahead.contact == TireContact::Flight {
            self.clock.statistics.record_flights(1, 0.0);
        }
        let engaged = |before: StopContact, after: StopContact| {
            u32::from(before == StopContact::Free && after == StopContact::Engaged)
        };
        let stop_hits = engaged(modes.bump_stop, ahead.bump_stop)
            + engaged(modes.rebound_stop, ahead.rebound_stop);
        self.clock.statistics.record_stop_hits(stop_hits);
        // The stroke's rate sees the accelerations in the new contact and stops.
        self.set_modes(ahead);
        if self.suspension.is_asymmetric() {
            let (rate, acceleration) = self.deflection_rates(inputs);
            let stroke = DamperStroke::ahead(rate, acceleration, self.suspension.modes.stroke);
            self.set_modes(self.suspension.in_stroke(stroke).modes);
        }
        if self.journal.is_listening() && self.suspension.modes != modes {
            self.note_changes(inputs, modes);
        }
    }

    /// Notes in the journal each switch whose mode differs from `before`, at the current time.
    #[cold]
    fn note_changes(&mut self, inputs: &ContinuousInputs, before: Modes) {
        let after = self.suspension.modes;
        let view = self.view(inputs);
        let deflection_m = self.suspension.suspension_deflection(&view.x);
        let tire_dynamic_load_n = self.suspension.tire_dynamic_load(&view.x, view.road_m);
        let (rate, _) = self.deflection_rates(inputs);
        let time_s = self.clock.time_s();
        for happening in Happening::changes(before, after) {
            self.journal.note(Occurrence {
                time_s,
                happening,
                deflection_m,
                deflection_rate_m_per_s: Some(rate),
                tire_dynamic_load_n,
            });
        }
    }

    /// Records the events and warnings from now on for [`Self::take_occurrences`] (`true`),
    /// or not (the default).
    pub fn listen(&mut self, on: bool) {
        self.journal.listen(on);
    }

    /// Whether events or warnings were recorded since the last [`Self::take_occurrences`].
    pub fn has_occurrences(&self) -> bool {
        !self.journal.is_empty()
    }

    /// The events and warnings recorded since the last call, in time order.
    pub fn take_occurrences(&mut self) -> Vec<Occurrence> {
        self.journal.take()
    }

    /// Takes `modes` and the linear system they make.
    fn set_modes(&mut self, modes: Modes) {
        if modes != self.suspension.modes {
            self.suspension.modes = modes;
            self.space = self.suspension.state_space();
        }
    }

    /// An event at the current time and states: the road follows the wheel to its place,
    /// an asymmetric damper takes the stroke of the deflection rate's sign ahead, and the
    /// statistics take the samples due.
    pub fn event(&mut self, inputs: &ContinuousInputs) -> EventOutcome {
        let position = self.x[ROAD_POSITION];
        let road = self
            .road
            .as_mut()
            .map_or(RoadEvents::default(), |road| road.follow(position));
        let rows_passed = self
            .measured
            .as_mut()
            .map_or(0, |measured| measured.follow(position));
        let mut events = Events::default();
        // The time in flight since the last event (the contact holds between events).
        let now_s = self.clock.time_s();
        if self.suspension.in_flight() {
            let flown_s = (now_s - self.last_event_s).max(0.0);
            self.clock.statistics.record_flights(0, flown_s);
        }
        self.last_event_s = now_s;
        self.enter_modes_ahead(inputs);
        while self.clock.sample_due_now() {
            self.take_sample(inputs, &mut events);
        }
        EventOutcome {
            events,
            road,
            rows_passed,
            next_time_s: Some(self.next_time_event(inputs.speed_m_per_s)),
        }
    }

    /// The next sample, or an earlier road event predicted from the speed held (if the speed
    /// changes, the event indicators still find the event; a predicted one that comes early
    /// then changes nothing).
    fn next_time_event(&self, speed_m_per_s: f64) -> f64 {
        let now_s = self.clock.time_s();
        let mut next_s = self.clock.next_sample_s();
        let ahead = match (&self.road, &self.measured) {
            (Some(road), _) => [Some(road.cell_end_m()), road.next_edge_m()],
            (None, Some(measured)) => [Some(measured.piece_end_m()), None],
            (None, None) => [None, None],
        };
        if speed_m_per_s > 0.0 {
            let position = self.x[ROAD_POSITION];
            for edge in ahead.into_iter().flatten() {
                let at_s = now_s + (edge - position).max(0.0) / speed_m_per_s;
                if at_s.is_finite() {
                    next_s = next_s.min(at_s);
                }
            }
        }
        next_s
    }

    fn take_sample(&mut self, inputs: &ContinuousInputs, events: &mut Events) {
        let view = self.view(inputs);
        let sample = Sample {
            body_acceleration: outputs::body_acceleration(&view),
            suspension_deflection: outputs::suspension_deflection(&view),
            tire_dynamic_load: outputs::tire_dynamic_load(&view),
            weighted_acceleration: outputs::comfort_weighted_acceleration(&view),
        };
        let time_s = self.clock.statistics.next_time_s();
        let warnings = self.clock.statistics.take(sample, events);
        self.journal.note_sample(time_s, &sample, warnings);
    }

    /// Writes the dynamic state: the clock, the last event's time, the continuous states and
    /// the road's discrete state (the cell and the bump phase; the noise follows from them).
    pub fn encode(&self, w: &mut Writer) {
        self.clock.encode(w);
        w.f64(self.last_event_s);
        for code in self.suspension.modes.codes() {
            w.u8(code);
        }
        w.f64s(&self.x);
        if let Some(road) = &self.road {
            road.encode(w);
        }
        if let Some(measured) = &self.measured {
            measured.encode(w);
        }
    }

    /// Reads what [`Self::encode`] wrote into a model built from the same parameters (`self`
    /// changes only if every field reads back).
    pub fn decode(&mut self, r: &mut Reader) -> Result<(), String> {
        let clock = SampledClock::decode(self.clock.statistics.plan, r, &CLOCK_LABELS)?;
        let last_event_s = r.finite("the last event's time")?;
        // (The continuous states carry the constant forces' terms themselves.)
        let modes = super::layout::read_modes(r, &self.suspension, true)?;
        let mut x = [0.0; CONTINUOUS_STATES];
        r.finite_into(&mut x, "a continuous state")?;
        let road = match &self.road {
            Some(road) => Some(road.decoded(r, x[ROAD_POSITION])?),
            None => None,
        };
        let measured = match &self.measured {
            Some(measured) => Some(measured.decoded(r, x[ROAD_POSITION])?),
            None => None,
        };
        self.clock = clock;
        self.last_event_s = last_event_s;
        self.suspension.modes = modes;
        self.space = self.suspension.state_space();
        self.x = x;
        self.road = road;
        self.measured = measured;
        Ok(())
    }
}
