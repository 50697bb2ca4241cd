//! What a call returns and logs on rough roads, through the built library as an importer calls
//! it: the events the model handles (lift-off, landing, a stop engaging or releasing, a change
//! of stroke) are logged under `logEvents` and leave every call fmi2OK; results beyond what the
//! model promises (the linear tire pulling the wheel down, travel past a limit without a stop)
//! are logged under `logStatusWarning` with status fmi2Warning, and the call returns fmi2Warning
//! only with `returnWarnings` = true. Counted against the FMU's own counters.

mod common;

use common::*;
use quartercar::contract::quarter_car::{vr, VARIABLES};
use quartercar::contract::{Causality, ValueType};
use std::os::raw::c_int;

/// An initialized Co-Simulation corner with every log category on, after `setup` (run in
/// initialization mode).
fn rough_corner(setup: impl Fn(&Fmu)) -> Fmu {
    let a = api();
    let fmu = Fmu::new();
    assert_eq!(
        (a.fmi2SetDebugLogging)(fmu.component, 1, 0, std::ptr::null()),
        OK
    );
    assert_eq!(
        (a.fmi2SetupExperiment)(fmu.component, 0, 0.0, 0.0, 0, 0.0),
        OK
    );
    assert_eq!((a.fmi2EnterInitializationMode)(fmu.component), OK);
    setup(&fmu);
    assert_eq!(
        (a.fmi2ExitInitializationMode)(fmu.component),
        OK,
        "{}",
        fmu.last_error()
    );
    fmu.take_messages();
    fmu
}

fn integer(fmu: &Fmu, reference: u32) -> i32 {
    let mut value = -1;
    assert_eq!(
        (api().fmi2GetInteger)(fmu.component, &reference, 1, &mut value),
        OK
    );
    value
}

/// Steps of `step_s` to `duration_s`, every Real and Integer output read after each, as
/// fmuCheck does: each step's status (every read must return fmi2OK).
fn run(fmu: &Fmu, step_s: f64, duration_s: f64) -> Vec<c_int> {
    let outputs = |value_type| -> Vec<u32> {
        VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output && v.value_type == value_type)
            .map(|v| v.value_reference)
            .collect()
    };
    let (reals, integers) = (outputs(ValueType::Real), outputs(ValueType::Integer));
    let (mut real_values, mut integer_values) = (vec![0.0; reals.len()], vec![0; integers.len()]);
    let steps = (duration_s / step_s).round() as usize;
    (0..steps)
        .map(|k| {
            let status = (api().fmi2DoStep)(fmu.component, k as f64 * step_s, step_s, 1);
            let read = (api().fmi2GetReal)(
                fmu.component,
                reals.as_ptr(),
                reals.len(),
                real_values.as_mut_ptr(),
            );
            assert_eq!(read, OK, "{}", fmu.last_error());
            let read = (api().fmi2GetInteger)(
                fmu.component,
                integers.as_ptr(),
                integers.len(),
                integer_values.as_mut_ptr(),
            );
            assert_eq!(read, OK, "{}", fmu.last_error());
            status
        })
        .collect()
}

fn count(messages: &[Message], category: &str, needle: &str) -> usize {
    messages
        .iter()
        .filter(|m| m.category == category && m.text.contains(needle))
        .count()
}

#[test]
fn the_default_corner_on_a_rough_road_logs_its_events_and_every_step_returns_ok() {
    // Class E at 20 m/s: the tire flies and both stops engage within seconds.
    let fmu = rough_corner(|fmu| {
        assert_eq!(fmu.set_integer(vr::ROAD_CLASS, 5), OK);
        assert_eq!(fmu.set_real(vr::SPEED, 20.0), OK);
    });
    let statuses = run(&fmu, 0.001, 20.0);
    assert!(
        statuses.iter().all(|&s| s == OK),
        "a step returned {statuses:?}"
    );
    let messages = fmu.take_messages();
    let lift_offs = integer(&fmu, vr::TIRE_LIFT_OFF_COUNT);
    let hits = integer(&fmu, vr::SUSPENSION_LIMIT_HITS);
    assert!(
        lift_offs > 10 && hits > 10,
        "{lift_offs} lift-offs, {hits} hits"
    );
    assert_eq!(
        count(&messages, "logEvents", "the tire left the road"),
        lift_offs as usize
    );
    let engaged = count(&messages, "logEvents", "bump stop engaged")
        + count(&messages, "logEvents", "rebound stop engaged");
    assert_eq!(engaged, hits as usize);
    let landings = count(&messages, "logEvents", "the wheel landed");
    assert!(landings + 1 >= lift_offs as usize && landings <= lift_offs as usize);
    // Every event is information, with its time and values; nothing is a warning.
    for m in messages.iter().filter(|m| m.category == "logEvents") {
        assert_eq!(m.status, OK, "{}", m.text);
        assert!(m.text.starts_with("at t = ") && m.text.contains("suspensionDeflection = "));
    }
    assert!(messages.iter().all(|m| m.status == OK), "{messages:?}");
}

#[test]
fn events_are_logged_only_when_their_category_is_on() {
    let fmu = rough_corner(|fmu| {
        assert_eq!(fmu.set_integer(vr::ROAD_CLASS, 5), OK);
        assert_eq!(fmu.set_real(vr::SPEED, 20.0), OK);
    });
    let calls = [c"logCalls".as_ptr()];
    assert_eq!(
        (api().fmi2SetDebugLogging)(fmu.component, 0, 1, [c"logEvents".as_ptr()].as_ptr()),
        OK
    );
    assert_eq!(
        (api().fmi2SetDebugLogging)(fmu.component, 0, 1, calls.as_ptr()),
        OK
    );
    assert!(run(&fmu, 0.001, 5.0).iter().all(|&s| s == OK));
    assert!(integer(&fmu, vr::TIRE_LIFT_OFF_COUNT) > 0);
    assert_eq!(fmu.take_messages().len(), 0);
}

#[test]
fn results_beyond_the_model_are_warnings_returned_only_when_asked() {
    // The paper's linear tire with no stops on class H at 20 m/s: the tire would pull the wheel
    // down and the suspension passes its travel.
    let linear = |fmu: &Fmu| {
        assert_eq!(fmu.set_integer(vr::ROAD_CLASS, 8), OK);
        assert_eq!(fmu.set_real(vr::SPEED, 20.0), OK);
        assert_eq!(fmu.set_integer(vr::TIRE_CONTACT, 2), OK);
        assert_eq!(fmu.set_real(vr::BUMP_STOP_STIFFNESS, 0.0), OK);
        assert_eq!(fmu.set_real(vr::REBOUND_STOP_STIFFNESS, 0.0), OK);
    };
    let fmu = rough_corner(linear);
    let statuses = run(&fmu, 0.001, 5.0);
    assert!(statuses.iter().all(|&s| s == OK));
    let messages = fmu.take_messages();
    let pulls = count(&messages, "logStatusWarning", "would pull the wheel down");
    let beyond = count(&messages, "logStatusWarning", "travels on unchecked");
    assert_eq!(pulls, integer(&fmu, vr::TIRE_LIFT_OFF_COUNT) as usize);
    assert_eq!(beyond, integer(&fmu, vr::SUSPENSION_LIMIT_HITS) as usize);
    assert!(pulls > 0 && beyond > 0, "{pulls} {beyond}");
    assert!(messages
        .iter()
        .filter(|m| m.category == "logStatusWarning")
        .all(|m| m.status == WARNING));
    assert_eq!(count(&messages, "logEvents", ""), 0);

    // With returnWarnings the steps in which a warning begins return fmi2Warning, the others
    // fmi2OK, and the same messages are logged.
    let asked = rough_corner(|fmu| {
        linear(fmu);
        let on: c_int = 1;
        assert_eq!(
            (api().fmi2SetBoolean)(fmu.component, &vr::RETURN_WARNINGS, 1, &on),
            OK
        );
    });
    let warned = run(&asked, 0.001, 5.0);
    let asked_messages = asked.take_messages();
    let texts = |ms: &[Message]| ms.iter().map(|m| m.text.clone()).collect::<Vec<_>>();
    assert_eq!(texts(&asked_messages), texts(&messages));
    let warning_steps = warned.iter().filter(|&&s| s == WARNING).count();
    assert!(warning_steps > 0 && warning_steps <= pulls + beyond);
    assert!(warned.iter().all(|&s| s == OK || s == WARNING));
}

#[test]
fn return_warnings_is_a_tunable_boolean_refused_outside_true_and_false() {
    let fmu = Fmu::new();
    let a = api();
    let two: c_int = 2;
    fmu.assert_refused(
        (a.fmi2SetBoolean)(fmu.component, &vr::RETURN_WARNINGS, 1, &two),
        &[
            "fmi2SetBoolean: ",
            "returnWarnings = 2",
            "fmi2True (1) or fmi2False (0)",
        ],
    );
    fmu.assert_refused(
        (a.fmi2SetBoolean)(fmu.component, &vr::M1, 1, &two),
        &["fmi2SetBoolean: ", "m1", "Real"],
    );
    fmu.initialize(None);
    let mut value: c_int = -1;
    assert_eq!(
        (a.fmi2GetBoolean)(fmu.component, &vr::RETURN_WARNINGS, 1, &mut value),
        OK
    );
    assert_eq!(value, 0);
    // Tunable: it changes between steps.
    let on: c_int = 1;
    assert_eq!(
        (a.fmi2SetBoolean)(fmu.component, &vr::RETURN_WARNINGS, 1, &on),
        OK
    );
    assert_eq!(
        (a.fmi2GetBoolean)(fmu.component, &vr::RETURN_WARNINGS, 1, &mut value),
        OK
    );
    assert_eq!(value, 1);
}

#[test]
fn the_body_past_the_small_angles_is_a_warning_an_episode_returned_only_when_asked() {
    use quartercar::contract::vehicle_body::{self as body_contract, vr as body_vr};
    let a = api();
    for asked in [0, 1] {
        let body = Fmu::of(body_contract::GUID);
        assert_eq!(
            (a.fmi2SetDebugLogging)(body.component, 1, 0, std::ptr::null()),
            OK
        );
        assert_eq!(
            (a.fmi2SetBoolean)(body.component, &body_vr::RETURN_WARNINGS, 1, &asked),
            OK
        );
        body.initialize(None);
        body.take_messages();
        // 20 kN up at the front left for 0.3 s, then down for 0.3 s, then none: the free body
        // (no spring holds it) pitches and rolls past 0.25 rad once and stays there.
        let mut statuses = Vec::new();
        let mut time = 0.0;
        for (force, steps) in [(2e4, 300), (-2e4, 300), (0.0, 400)] {
            assert_eq!(body.set_real(body_vr::FRONT_LEFT_FORCE, force), OK);
            for _ in 0..steps {
                statuses.push((a.fmi2DoStep)(body.component, time, 0.001, 1));
                time += 0.001;
            }
        }
        let messages = body.take_messages();
        let warnings: Vec<&Message> = messages
            .iter()
            .filter(|m| m.category == "logStatusWarning")
            .collect();
        assert_eq!(warnings.len(), 1, "{messages:?}");
        assert!(warnings.iter().all(|m| m.status == WARNING
            && m.text.contains("past 0.25 rad")
            && m.text.starts_with("at t = ")));
        let warned = statuses.iter().filter(|&&s| s == WARNING).count();
        if asked == 1 {
            assert_eq!(warned, warnings.len());
        } else {
            assert_eq!(warned, 0);
            assert!(statuses.iter().all(|&s| s == OK));
        }
        let pitch = body.get(body_vr::PITCH).abs();
        let roll = body.get(body_vr::ROLL).abs();
        assert!(pitch > 0.25 || roll > 0.25, "{pitch} {roll}");
    }
}

#[test]
fn model_exchange_on_a_rough_road_in_an_fmucheck_loop_returns_ok_throughout() {
    // As fmuCheck integrates a Model Exchange FMU: forward Euler (0.1 ms), a time event where
    // fmi2NewDiscreteStates announced one, a state event where an indicator changed sign or
    // fmi2CompletedIntegratorStep asked for one. Class E at 20 m/s for 5 s with the default
    // corner: every call returns fmi2OK, and each lift-off is logged under logEvents.
    use quartercar::contract::quarter_car::{EVENT_INDICATORS, STATES};
    let a = api();
    let fmu = Fmu::model_exchange();
    let c = fmu.component;
    assert_eq!((a.fmi2SetDebugLogging)(c, 1, 0, std::ptr::null()), OK);
    assert_eq!((a.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0), OK);
    assert_eq!((a.fmi2EnterInitializationMode)(c), OK);
    assert_eq!(fmu.set_integer(vr::ROAD_CLASS, 5), OK);
    assert_eq!(fmu.set_real(vr::SPEED, 20.0), OK);
    assert_eq!((a.fmi2ExitInitializationMode)(c), OK);
    let mut info = EventInfo::default();
    let settle = |info: &mut EventInfo| loop {
        assert_eq!(
            (a.fmi2NewDiscreteStates)(c, info),
            OK,
            "{}",
            fmu.last_error()
        );
        if info.new_discrete_states_needed == 0 {
            break;
        }
    };
    settle(&mut info);
    assert_eq!((a.fmi2EnterContinuousTimeMode)(c), OK);
    let n = STATES.len();
    let (mut x, mut dx) = (vec![0.0; n], vec![0.0; n]);
    let (mut z, mut z_new) = ([0.0; EVENT_INDICATORS], [0.0; EVENT_INDICATORS]);
    assert_eq!((a.fmi2GetContinuousStates)(c, x.as_mut_ptr(), n), OK);
    assert_eq!((a.fmi2GetEventIndicators)(c, z.as_mut_ptr(), z.len()), OK);
    let (mut time, stop, h): (f64, f64, f64) = (0.0, 5.0, 1e-4);
    let mut events = 0;
    while time < stop {
        let mut next = (time + h).min(stop);
        let timed = info.next_event_time_defined != 0 && next >= info.next_event_time;
        if timed {
            next = info.next_event_time;
        }
        assert_eq!((a.fmi2GetDerivatives)(c, dx.as_mut_ptr(), n), OK);
        for (state, rate) in x.iter_mut().zip(&dx) {
            *state += (next - time) * rate;
        }
        time = next;
        assert_eq!((a.fmi2SetTime)(c, time), OK);
        assert_eq!((a.fmi2SetContinuousStates)(c, x.as_ptr(), n), OK);
        assert_eq!(
            (a.fmi2GetEventIndicators)(c, z_new.as_mut_ptr(), z_new.len()),
            OK
        );
        let (mut enter, mut terminate) = (0, 0);
        assert_eq!(
            (a.fmi2CompletedIntegratorStep)(c, 1, &mut enter, &mut terminate),
            OK
        );
        let crossed = z.iter().zip(&z_new).any(|(b, a)| (*b > 0.0) != (*a > 0.0));
        z = z_new;
        if timed || crossed || enter != 0 {
            events += 1;
            assert_eq!((a.fmi2EnterEventMode)(c), OK);
            settle(&mut info);
            assert_eq!((a.fmi2EnterContinuousTimeMode)(c), OK);
            assert_eq!((a.fmi2GetContinuousStates)(c, x.as_mut_ptr(), n), OK);
            assert_eq!((a.fmi2GetEventIndicators)(c, z.as_mut_ptr(), z.len()), OK);
        }
    }
    let messages = fmu.take_messages();
    let lift_offs = integer(&fmu, vr::TIRE_LIFT_OFF_COUNT);
    assert!(
        lift_offs > 10 && events > 1000,
        "{lift_offs} lift-offs, {events} events"
    );
    assert_eq!(
        count(&messages, "logEvents", "the tire left the road"),
        lift_offs as usize
    );
    let engaged = count(&messages, "logEvents", "stop engaged");
    assert_eq!(engaged, integer(&fmu, vr::SUSPENSION_LIMIT_HITS) as usize);
    assert!(messages.iter().all(|m| m.status == OK), "{messages:?}");
}
