//! Regression tests for what the fuzz targets found (tests/fuzzing/): saved states that pass
//! their checksum but would have made the FMU report wrong numbers or step for minutes, and
//! parameters whose rates left the range the exact stepping handles. Each test builds its
//! input from a real state or call, so it states the rule rather than replaying bytes.

mod common;
mod fuzzing;

use common::*;
use quartercar::contract::quarter_car::vr;
use quartercar::model::codec::{Reader, Writer};
use quartercar::model::{
    BumpParameters, Inputs, RoadParameters, SamplingPlan, Simulation, SuspensionParameters,
};
use std::ffi::{c_char, c_void};

/// Byte offsets in `Simulation::encode`: distance, time, compensation, then the statistics
/// (next index, then four running statistics of count, mean, sum of squares, max, mean square).
const TIME: usize = 8;
const BODY_MEAN: usize = 40;
const BODY_MAX: usize = 56;
/// After the statistics (24 + 8 + 4 x 40 + 8 + 4 + 8 + 4 + 1 + 1) come the road tag and the states.
const TAG: usize = 218;

fn generated_run() -> Simulation {
    let suspension = SuspensionParameters::PAPER;
    let mut sim = Simulation::generated(
        suspension,
        RoadParameters::PAPER,
        BumpParameters::PAPER,
        0.0,
        SamplingPlan::paper(&suspension),
    );
    for _ in 0..60 {
        sim.step(0.005, 20.0, Inputs::held(0.0));
    }
    sim
}

fn encoded(sim: &Simulation) -> Vec<u8> {
    let mut w = Writer::default();
    sim.encode(&mut w);
    w.bytes
}

fn decode(bytes: &[u8]) -> Result<Simulation, String> {
    let mut fresh = generated_run();
    fresh.decode(&mut Reader::new(bytes)).map(|()| fresh)
}

fn put_f64(bytes: &mut [u8], at: usize, value: f64) {
    bytes[at..at + 8].copy_from_slice(&value.to_le_bytes());
}

fn f64_at(bytes: &[u8], at: usize) -> f64 {
    f64::from_le_bytes(bytes[at..at + 8].try_into().unwrap())
}

#[test]
fn a_saved_simulation_decodes_to_itself() {
    let bytes = encoded(&generated_run());
    assert_eq!(bytes[TAG], 2, "the offsets above follow the encoding");
    let decoded = decode(&bytes).expect("a real state decodes");
    assert_eq!(encoded(&decoded), bytes);
}

#[test]
fn inconsistent_statistics_are_refused() {
    // Found as statistics that overflowed to an infinite std on the next step.
    let real = encoded(&generated_run());
    let max = f64_at(&real, BODY_MAX);
    for (at, value, why) in [
        (BODY_MEAN, 2.0 * max + 1.0, "a mean above the maximum"),
        (BODY_MEAN, -1.0, "negative"),
        (BODY_MAX, 1e-300, "a maximum below the mean"),
    ] {
        let mut bytes = real.clone();
        put_f64(&mut bytes, at, value);
        let error = decode(&bytes).expect_err(why);
        assert!(error.contains("inconsistent"), "{why}: {error}");
    }
}

#[test]
fn a_time_that_does_not_fit_the_next_sample_is_refused() {
    // Found as a state whose next step took billions of samples that were never due.
    let mut bytes = encoded(&generated_run());
    put_f64(&mut bytes, TIME, 1e9);
    let error = decode(&bytes).expect_err("a time far past the next sample");
    assert!(error.contains("does not fit its next sample"), "{error}");
}

#[test]
fn a_road_cell_away_from_the_distance_travelled_is_refused() {
    let mut bytes = encoded(&generated_run());
    // After the road tag, the layout flag and the four modes (stroke, contact, stops), the generated
    // road's augmented state in its plain layout: [X, zn, bc, bs, xi, hb] and the Wk filter's 8.
    let states = 9 + 8;
    let cell_at = TAG + 6 + 8 * states;
    let cell = i64::from_le_bytes(bytes[cell_at..cell_at + 8].try_into().unwrap());
    bytes[cell_at..cell_at + 8].copy_from_slice(&(cell + 1000).to_le_bytes());
    let error = decode(&bytes).expect_err("a cell 100 m away");
    assert!(error.contains("distance travelled"), "{error}");
}

/// The bytes with their length and CRC made to agree again.
fn with_crc(mut bytes: Vec<u8>) -> Vec<u8> {
    fuzzing::fix_header(&mut bytes);
    bytes
}

fn deserialize(fmu: &Fmu, bytes: &[u8]) -> (Status, *mut c_void) {
    let mut state: *mut c_void = std::ptr::null_mut();
    let status = (api().fmi2DeSerializeFMUstate)(
        fmu.component,
        bytes.as_ptr() as *const c_char,
        bytes.len(),
        &mut state,
    );
    (status, state)
}

#[test]
fn a_stop_time_field_without_a_stop_time_is_refused() {
    // Found as a state that decoded but serialized to other bytes (not canonical).
    let fmu = Fmu::new();
    fmu.initialize(None);
    let mut bytes = fuzzing::saved_bytes(&fmu);
    // After the interface and state bytes: the time, the last event's time, the start time
    // and the stop-time flag.
    let stop_at = fuzzing::payload_start(&bytes).expect("a header") + 2 + 8 + 8 + 8 + 1;
    assert_eq!(bytes[stop_at - 1], 0, "no stop time was set");
    bytes[stop_at..stop_at + 8].copy_from_slice(&7.5f64.to_le_bytes());
    let (status, state) = deserialize(&fmu, &with_crc(bytes));
    fmu.assert_refused(status, &["stop-time field", "7.5"]);
    assert!(state.is_null());
}

#[test]
fn a_last_event_after_the_time_is_refused() {
    let fmu = Fmu::new();
    fmu.initialize(None);
    let mut bytes = fuzzing::saved_bytes(&fmu);
    let event_at = fuzzing::payload_start(&bytes).expect("a header") + 2 + 8;
    bytes[event_at..event_at + 8].copy_from_slice(&3.25f64.to_le_bytes());
    let (status, state) = deserialize(&fmu, &with_crc(bytes));
    fmu.assert_refused(status, &["last event at 3.25 s", "after its time"]);
    assert!(state.is_null());
}

#[test]
fn a_value_that_overflows_is_refused_by_get_real_with_its_name() {
    // A state whose values are finite but so large that its outputs overflow (the body at
    // f64::MAX above a wheel at -f64::MAX): the outputs are refused, never reported as
    // infinite or NaN (the step from it is refused too, the state kept).
    let fmu = Fmu::new();
    assert_eq!(fmu.set_integer(vr::ROAD_SOURCE, 1), OK);
    fmu.initialize(None);
    let mut bytes = fuzzing::saved_bytes(&fmu);
    let end = bytes.len() - 4;
    // The external road's augmented state closes the payload, in its plain layout: X, zg and
    // its two derivatives, and the Wk filter's 8.
    let states = 7 + 8;
    for k in 0..states {
        let at = end - 8 * (states - k);
        let value = if k == 3 { -f64::MAX } else { f64::MAX };
        bytes[at..at + 8].copy_from_slice(&value.to_le_bytes());
    }
    let (status, mut state) = deserialize(&fmu, &with_crc(bytes));
    assert_eq!(status, OK, "{}", fmu.last_error());
    let a = api();
    assert_eq!((a.fmi2SetFMUstate)(fmu.component, state), OK);
    assert_eq!((a.fmi2FreeFMUstate)(fmu.component, &mut state), OK);
    let status = (a.fmi2DoStep)(fmu.component, 0.0, 0.01, 1);
    fmu.assert_refused(
        status,
        &["beyond the range of floating point", "the state kept"],
    );
    let (status, value) = fmu.real(vr::BODY_ACCELERATION);
    fmu.assert_refused(status, &["bodyAcceleration", "is not finite"]);
    assert!(value.is_nan(), "the value array is left as it was given");
}

#[test]
fn parameters_beyond_a_physical_vehicle_are_refused_with_their_names() {
    // Found as m2 = 1.3e-84 kg (one matrix exponential took minutes), road.n1 = 4e60 1/m,
    // road.offset = -1.8e308 m (the road's cell number overflowed), and (by VehicleBody's
    // fuzz target) stats.start = -1.8e308 s, whose first step took samples without end.
    for (reference, name, value) in [
        (vr::M2, "m2", 1.3e-84),
        (vr::M1, "m1", 1e7),
        (vr::KW, "kw", 1e10),
        (vr::KS, "ks", 1e12),
        (vr::C, "c", 1e8),
        (vr::SPEED, "speed", 1e4),
        (vr::ROAD_N1, "road.n1", 4e60),
        (vr::ROAD_OFFSET, "road.offset", -f64::MAX),
        (vr::BUMP_LENGTH, "bump.length", 1e-300),
        (vr::STATS_INTERVAL, "stats.interval", 1e-9),
        (vr::STATS_START, "stats.start", -1e300),
        (vr::STATS_START, "stats.start", -5000.1),
        (vr::STATS_START, "stats.start", 2e9),
    ] {
        let fmu = Fmu::new();
        let status = fmu.set_real(reference, value);
        // Huge and tiny values read in exponent form.
        let shown = if (1e-5..1e16).contains(&value.abs()) {
            value.to_string()
        } else {
            format!("{value:e}")
        };
        fmu.assert_refused(status, &[&format!("{name} = {shown} refused")]);
    }
    // The edges of the ranges are accepted, and such a car runs.
    let fmu = Fmu::new();
    for (reference, value) in [
        (vr::M2, 1e-3),
        (vr::M1, 1e6),
        (vr::KS, 1e9),
        (vr::SPEED, 1e3),
        // A million intervals of 5 ms before time 0.
        (vr::STATS_START, -5000.0),
    ] {
        assert_eq!(fmu.set_real(reference, value), OK, "{}", fmu.last_error());
    }
    fmu.initialize(None);
    assert!((api().fmi2DoStep)(fmu.component, 0.0, 0.01, 1) <= 1);
    assert!(fmu.get(vr::Z1).is_finite());
    // VehicleBody keeps the same grid by the same rule.
    use quartercar::contract::vehicle_body;
    let body = Fmu::of(vehicle_body::GUID);
    let status = body.set_real(vehicle_body::vr::STATS_START, -1e300);
    body.assert_refused(status, &["stats.start", "-1e300"]);
}

#[test]
fn a_state_saved_in_initialization_with_values_not_yet_checked_together_restores() {
    // Found as a state that fmi2SerializeFMUstate wrote but fmi2DeSerializeFMUstate refused:
    // road.dx = 1e-295 passes its own check (it is positive) and fails only the check across
    // values (the road's rebuild length), which comes when outputs are computed.
    let fmu = Fmu::new();
    let a = api();
    assert_eq!(
        (a.fmi2SetupExperiment)(fmu.component, 0, 0.0, 0.0, 0, 0.0),
        OK
    );
    assert_eq!((a.fmi2EnterInitializationMode)(fmu.component), OK);
    assert!(fmu.get(vr::Z1).is_finite(), "outputs computed once");
    assert_eq!(fmu.set_real(vr::ROAD_DX, 1e-295), OK);
    let bytes = fuzzing::saved_bytes(&fmu);
    let (status, mut state) = deserialize(&fmu, &bytes);
    assert_eq!(status, OK, "{}", fmu.last_error());
    assert_eq!((a.fmi2SetFMUstate)(fmu.component, state), OK);
    assert_eq!((a.fmi2FreeFMUstate)(fmu.component, &mut state), OK);
    let (status, _) = fmu.real(vr::Z1);
    fmu.assert_refused(status, &["road.dx", "initial outputs cannot be computed"]);
}

#[test]
fn extreme_inputs_are_refused_by_their_ranges_and_every_state_reached_restores() {
    // Found as zg = 1e300 accepted with roadSource = 1: the step took bodyAcceleration to
    // -1.95e301 and a sum of squares to infinity, and the state then saved could not be
    // restored ("a sum of squares = inf is not finite"). Each input now has its declared range.
    let fmu = Fmu::new();
    assert_eq!(fmu.set_integer(vr::ROAD_SOURCE, 1), OK);
    fmu.initialize(None);
    let a = api();
    for (reference, name, edge) in [
        (vr::ZG, "zg", 1e4),
        (vr::ROAD_VELOCITY, "road.velocity", 1e3),
        (vr::STRUT_TOP_VELOCITY, "strut.topVelocity", 1e3),
        (vr::ACTUATOR_FORCE, "actuator.force", 1e12),
    ] {
        for beyond in [1.5 * edge, -1.5 * edge, 1e300] {
            let status = fmu.set_real(reference, beyond);
            fmu.assert_refused(
                status,
                &[
                    &format!("{name} = "),
                    &format!("must be from -{edge} to {edge}"),
                ],
            );
        }
        assert_eq!(fmu.set_real(reference, -edge), OK, "{}", fmu.last_error());
        assert_eq!(fmu.set_real(reference, 0.0), OK);
    }
    // The edge of zg's range runs, and the state it reaches restores.
    assert_eq!(fmu.set_real(vr::ZG, 1e4), OK);
    let mut time = 0.0;
    for _ in 0..100 {
        // fmi2Warning once: the tire leaves a road that rose by 10 km.
        assert!((a.fmi2DoStep)(fmu.component, time, 0.01, 1) <= 1);
        time += 0.01;
    }
    assert!(fmu.get(vr::BODY_ACCELERATION).is_finite());
    let bytes = fuzzing::saved_bytes(&fmu);
    let (status, mut state) = deserialize(&fmu, &bytes);
    assert_eq!(status, OK, "{}", fmu.last_error());
    assert_eq!((a.fmi2FreeFMUstate)(fmu.component, &mut state), OK);
    // A ramp far beyond the range would leave floating point within the step: refused, the
    // state kept.
    let z1 = fmu.get(vr::Z1);
    let (order, rate) = (1, 1e300);
    let status = (a.fmi2SetRealInputDerivatives)(fmu.component, &vr::ZG, 1, &order, &rate);
    assert_eq!(status, OK);
    let status = (a.fmi2DoStep)(fmu.component, time, 0.01, 1);
    fmu.assert_refused(
        status,
        &["beyond the range of floating point", "the state kept"],
    );
    assert_eq!(fmu.get(vr::Z1).to_bits(), z1.to_bits());
    let mut last = 0.0;
    assert_eq!((a.fmi2GetRealStatus)(fmu.component, 2, &mut last), OK);
    assert_eq!(last, time, "the time is kept");
    // A step holding more samples than one step may is refused, the state kept.
    let rate = 0.0;
    let status = (a.fmi2SetRealInputDerivatives)(fmu.component, &vr::ZG, 1, &order, &rate);
    assert_eq!(status, OK);
    let status = (a.fmi2DoStep)(fmu.component, time, 1e300, 1);
    fmu.assert_refused(
        status,
        &["samples of the statistics", "take it in shorter steps"],
    );
    assert_eq!(fmu.get(vr::Z1).to_bits(), z1.to_bits());
    assert_eq!((a.fmi2DoStep)(fmu.component, time, 0.01, 1), OK);
}

#[test]
fn a_step_that_would_leave_floating_point_is_refused_with_the_state_kept() {
    // The statistics sampled once in 1e300 s: a step of 1e300 s holds one sample, and its
    // transition overflows (the road's chain grows as t²).
    let suspension = SuspensionParameters::PAPER;
    let plan = SamplingPlan {
        interval_s: 1e300,
        ..SamplingPlan::paper(&suspension)
    };
    let mut sim = Simulation::external(suspension, 0.0, 0.0, 0.0, plan);
    sim.checked_step(0.01, 20.0, Inputs::held(0.01))
        .expect("an ordinary step");
    let before = encoded(&sim);
    let error = sim
        .checked_step(1e300, 20.0, Inputs::held(0.01))
        .expect_err("beyond floating point");
    assert!(
        error.contains("beyond the range of floating point"),
        "{error}"
    );
    assert_eq!(encoded(&sim), before, "the state is kept");
    let mut restored = Simulation::external(suspension, 0.0, 0.0, 0.0, plan);
    restored
        .decode(&mut Reader::new(&before))
        .expect("the kept state restores");
}
