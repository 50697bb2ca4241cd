//! The C ABI as an importer calls it: the built `libquartercar.so` is loaded with `dlopen`
//! and driven through its `fmi2*` symbols, legal and illegal call sequences, NULL pointers and
//! bad values included. Every refusal must return `fmi2Error` and log a message naming what
//! was refused; nothing may crash.

mod common;

use common::*;
use quartercar::contract::quarter_car::{self as contract, vr};
use std::ffi::{c_char, c_void, CStr, CString};

#[test]
fn exports_all_44_functions() {
    // The common and Co-Simulation interfaces' 34, and Model Exchange's 10.
    assert_eq!(SYMBOL_COUNT, 44);
    let a = api();
    assert_eq!(
        unsafe { CStr::from_ptr((a.fmi2GetVersion)()) }
            .to_str()
            .unwrap(),
        "2.0"
    );
    assert_eq!(
        unsafe { CStr::from_ptr((a.fmi2GetTypesPlatform)()) }
            .to_str()
            .unwrap(),
        "default"
    );
}

#[test]
fn instantiate_refuses_a_wrong_guid_type_or_missing_arguments() {
    let (c, log, _cb) = Fmu::try_new("x", "{00000000-0000-0000-0000-000000000000}", 1, false);
    assert!(c.is_null());
    assert!(log
        .0
        .lock()
        .unwrap()
        .iter()
        .any(|m| m.status == ERROR && m.text.contains("fmuGUID")));
    let (c, log, _cb) = Fmu::try_new("x", contract::GUID, 2, false);
    assert!(c.is_null());
    assert!(log
        .0
        .lock()
        .unwrap()
        .iter()
        .any(|m| m.text.contains("fmuType = 2")));
    // Model Exchange (0) is an instance like any other.
    let (c, _log, _cb) = Fmu::try_new("x", contract::GUID, 0, false);
    assert!(!c.is_null());
    (api().fmi2FreeInstance)(c);
    let a = api();
    let guid = CString::new(contract::GUID).unwrap();
    let c = (a.fmi2Instantiate)(
        c"x".as_ptr(),
        1,
        guid.as_ptr(),
        std::ptr::null(),
        std::ptr::null(),
        0,
        0,
    );
    assert!(c.is_null(), "NULL callbacks must be refused");
    let (valid, log, callbacks) = Fmu::try_new("x", contract::GUID, 1, false);
    (a.fmi2FreeInstance)(valid);
    let c = (a.fmi2Instantiate)(
        std::ptr::null(),
        1,
        guid.as_ptr(),
        std::ptr::null(),
        &*callbacks,
        0,
        0,
    );
    assert!(c.is_null());
    assert!(log
        .0
        .lock()
        .unwrap()
        .iter()
        .any(|m| m.text.contains("instanceName")));
}

#[test]
fn runs_the_default_experiment_and_logs_only_when_asked() {
    let fmu = Fmu::new();
    fmu.initialize(Some(5.0));
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!((api().fmi2DoStep)(fmu.component, t, 0.005, 1), OK);
        t += 0.005;
    }
    let position = fmu.get(vr::ROAD_POSITION);
    assert!((position - 100.0).abs() < 1e-9, "{position}");
    assert!(fmu.get(vr::BODY_ACCELERATION).abs() < 10.0);
    let mut last = f64::NAN;
    assert_eq!((api().fmi2GetRealStatus)(fmu.component, 2, &mut last), OK);
    assert!((last - 5.0).abs() < 1e-12);
    // Beyond stopTime is refused.
    fmu.assert_refused(
        (api().fmi2DoStep)(fmu.component, t, 0.005, 1),
        &["stopTime"],
    );
    assert_eq!((api().fmi2Terminate)(fmu.component), OK);
    assert!(
        fmu.messages().iter().all(|m| m.status >= ERROR),
        "logging is off: only errors"
    );
    // With logging on, logCalls information appears.
    let (c, log, _cb) = Fmu::try_new("chatty", contract::GUID, 1, true);
    assert!(log
        .0
        .lock()
        .unwrap()
        .iter()
        .any(|m| m.category == "logCalls" && m.status == OK));
    (api().fmi2FreeInstance)(c);
}

#[test]
fn calls_in_the_wrong_state_are_refused_and_change_nothing() {
    let a = api();
    let fmu = Fmu::new();
    let c = fmu.component;
    fmu.assert_refused(
        (a.fmi2DoStep)(c, 0.0, 0.01, 0),
        &["fmi2DoStep", "instantiated"],
    );
    fmu.assert_refused(
        (a.fmi2ExitInitializationMode)(c),
        &["fmi2ExitInitializationMode"],
    );
    fmu.assert_refused(fmu.real(vr::BODY_ACCELERATION).0, &["instantiated"]);
    fmu.assert_refused((a.fmi2Terminate)(c), &["fmi2Terminate"]);
    assert_eq!((a.fmi2EnterInitializationMode)(c), OK);
    fmu.assert_refused((a.fmi2EnterInitializationMode)(c), &["initialization mode"]);
    fmu.assert_refused(
        (a.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
        &["fmi2SetupExperiment"],
    );
    fmu.assert_refused((a.fmi2DoStep)(c, 0.0, 0.01, 0), &["fmi2DoStep"]);
    assert_eq!((a.fmi2ExitInitializationMode)(c), OK);
    fmu.assert_refused((a.fmi2CancelStep)(c), &["fmi2CancelStep"]);
    // Fixed parameters cannot change after initialization; tunable ones can.
    fmu.assert_refused(fmu.set_real(vr::M1, 40.0), &["m1", "fixed"]);
    assert_eq!(fmu.get(vr::M1), 32.5);
    assert_eq!(fmu.set_real(vr::KS, 18_500.0), OK);
    assert_eq!(fmu.get(vr::KS), 18_500.0);
    fmu.assert_refused(
        fmu.set_real(vr::BODY_ACCELERATION, 1.0),
        &["bodyAcceleration", "output"],
    );
    fmu.assert_refused(
        fmu.set_real(vr::ROAD_GQ, 1.0),
        &["road.Gq", "calculatedParameter"],
    );
    assert_eq!((a.fmi2Terminate)(c), OK);
    fmu.assert_refused((a.fmi2DoStep)(c, 0.0, 0.01, 0), &["terminated"]);
    fmu.assert_refused(fmu.set_real(vr::SPEED, 3.0), &["terminated"]);
    // Outputs can still be read after terminate; reset returns to the start values.
    assert_eq!(fmu.real(vr::ROAD_POSITION).0, OK);
    assert_eq!((a.fmi2Reset)(c), OK);
    assert_eq!(fmu.get_after_reset(vr::KS), 17_155.7);
    fmu.initialize(None);
    assert_eq!((a.fmi2DoStep)(c, 0.0, 0.01, 0), OK);
}

impl Fmu {
    /// Reads a parameter in the instantiated state by going through initialization mode.
    fn get_after_reset(&self, reference: u32) -> f64 {
        assert_eq!((api().fmi2EnterInitializationMode)(self.component), OK);
        let value = self.get(reference);
        assert_eq!((api().fmi2Reset)(self.component), OK);
        value
    }
}

#[test]
fn null_pointers_are_refused() {
    let a = api();
    let null: Component = std::ptr::null_mut();
    assert_eq!((a.fmi2DoStep)(null, 0.0, 0.1, 0), ERROR);
    assert_eq!((a.fmi2EnterInitializationMode)(null), ERROR);
    assert_eq!(
        (a.fmi2GetReal)(null, std::ptr::null(), 0, std::ptr::null_mut()),
        ERROR
    );
    (a.fmi2FreeInstance)(null);
    let fmu = Fmu::new();
    let c = fmu.component;
    assert_eq!((a.fmi2EnterInitializationMode)(c), OK);
    let mut value = 0.0;
    let reference = vr::M1;
    fmu.assert_refused(
        (a.fmi2GetReal)(c, std::ptr::null(), 1, &mut value),
        &["vr", "NULL"],
    );
    fmu.assert_refused(
        (a.fmi2GetReal)(c, &reference, 1, std::ptr::null_mut()),
        &["value", "NULL"],
    );
    fmu.assert_refused(
        (a.fmi2SetReal)(c, &reference, 1, std::ptr::null()),
        &["NULL"],
    );
    fmu.assert_refused(
        (a.fmi2SetDebugLogging)(c, 1, 2, std::ptr::null()),
        &["categories"],
    );
    assert_eq!(
        (a.fmi2GetReal)(c, std::ptr::null(), 0, std::ptr::null_mut()),
        OK,
        "nothing asked"
    );
    assert_eq!((a.fmi2ExitInitializationMode)(c), OK);
    fmu.assert_refused((a.fmi2GetRealStatus)(c, 2, std::ptr::null_mut()), &["NULL"]);
    // A pointer that is not an instance is refused without being used.
    let mut not_an_instance = [0u64; 64];
    assert_eq!(
        (a.fmi2DoStep)(not_an_instance.as_mut_ptr() as Component, 0.0, 0.1, 0),
        ERROR
    );
}

#[test]
fn bad_values_are_refused_by_name_and_value_and_the_previous_value_kept() {
    let fmu = Fmu::new();
    let cases: [(u32, f64, &[&str]); 12] = [
        (vr::M1, f64::NAN, &["m1", "NaN"]),
        (vr::M2, -435.0, &["m2", "-435"]),
        (vr::KW, 0.0, &["kw", "0"]),
        (vr::KS, f64::INFINITY, &["ks", "inf"]),
        (vr::C, -1.0, &["c = -1"]),
        (vr::ROAD_N1, 0.0005, &["road.n1", "0.0005"]),
        (vr::ROAD_DX, 0.0, &["road.dx"]),
        (vr::SPEED, -3.0, &["speed", "-3"]),
        (vr::ZG, f64::NAN, &["zg", "NaN"]),
        (vr::ROAD_VELOCITY, f64::NAN, &["road.velocity", "NaN"]),
        (
            vr::STRUT_TOP_VELOCITY,
            f64::INFINITY,
            &["strut.topVelocity", "inf"],
        ),
        (
            vr::ACTUATOR_FORCE,
            f64::NEG_INFINITY,
            &["actuator.force", "-inf"],
        ),
    ];
    assert_eq!((api().fmi2EnterInitializationMode)(fmu.component), OK);
    for (reference, value, needles) in cases {
        let before = fmu.get(reference);
        // Whichever check refuses it, the message names the exact C function.
        let needles = [needles, &["fmi2SetReal: "]].concat();
        fmu.assert_refused(fmu.set_real(reference, value), &needles);
        assert_eq!(
            fmu.get(reference).to_bits(),
            before.to_bits(),
            "{needles:?}"
        );
    }
    // A refused value in a batch leaves the whole batch untaken.
    let references = [vr::KS, vr::C];
    let values = [20_000.0, -5.0];
    fmu.assert_refused(
        (api().fmi2SetReal)(fmu.component, references.as_ptr(), 2, values.as_ptr()),
        &["c = -5"],
    );
    assert_eq!(fmu.get(vr::KS), 17_155.7);
    fmu.assert_refused(fmu.set_integer(vr::ROAD_SOURCE, 5), &["roadSource", "5"]);
    fmu.assert_refused(fmu.set_integer(vr::BODY_SOURCE, 0), &["body.source", "0"]);
    fmu.assert_refused(fmu.set_integer(vr::ROAD_CLASS, 0), &["road.class", "0"]);
    fmu.assert_refused(
        fmu.set_real(9999, 1.0),
        &["fmi2SetReal: unknown value reference 9999"],
    );
    fmu.assert_refused(
        fmu.set_real(vr::ROAD_SOURCE, 1.0),
        &["fmi2SetReal: ", "roadSource", "Integer"],
    );
    let mut flag = 0;
    fmu.assert_refused(
        (api().fmi2GetBoolean)(fmu.component, &vr::M1, 1, &mut flag),
        &["fmi2GetBoolean: ", "m1"],
    );
    // The instance stays usable: correct the value and go on.
    assert_eq!(fmu.set_real(vr::M2, 400.0), OK);
    assert_eq!((api().fmi2ExitInitializationMode)(fmu.component), OK);
    assert_eq!(fmu.get(vr::M2), 400.0);
    fmu.assert_refused(fmu.set_real(vr::SPEED, f64::NAN), &["speed"]);
    fmu.assert_refused(fmu.set_real(vr::KS, -1.0), &["ks = -1"]);
    let t = 0.0;
    fmu.assert_refused(
        (api().fmi2DoStep)(fmu.component, t, 0.0, 0),
        &["communicationStepSize = 0"],
    );
    fmu.assert_refused(
        (api().fmi2DoStep)(fmu.component, t, f64::NAN, 0),
        &["communicationStepSize"],
    );
    fmu.assert_refused(
        (api().fmi2DoStep)(fmu.component, 0.5, 0.01, 0),
        &["currentCommunicationPoint = 0.5"],
    );
    // Float drift of the master's clock is tolerated.
    assert_eq!((api().fmi2DoStep)(fmu.component, 1e-15, 0.01, 0), OK);
}

#[test]
fn debug_logging_categories_are_checked_and_messages_carry_no_percent() {
    let a = api();
    let (c, log, _cb) = Fmu::try_new("100% car", contract::GUID, 1, false);
    assert!(!c.is_null());
    let unknown = [c"logNonsense".as_ptr()];
    assert_eq!((a.fmi2SetDebugLogging)(c, 1, 1, unknown.as_ptr()), ERROR);
    let calls = [c"logCalls".as_ptr()];
    assert_eq!((a.fmi2SetDebugLogging)(c, 1, 1, calls.as_ptr()), OK);
    assert_eq!((a.fmi2Reset)(c), OK);
    assert_eq!((a.fmi2SetDebugLogging)(c, 0, 0, std::ptr::null()), OK);
    let messages = log.0.lock().unwrap().clone();
    assert!(messages.iter().any(|m| m.text.contains("logNonsense")));
    assert!(messages
        .iter()
        .any(|m| m.category == "logCalls" && m.text.contains("fmi2Reset")));
    assert!(messages.iter().all(|m| !m.text.contains('%')));
    (a.fmi2FreeInstance)(c);
}

#[test]
fn fmu_state_round_trips_and_bad_state_pointers_are_refused() {
    let a = api();
    let fmu = Fmu::new();
    fmu.initialize(None);
    let c = fmu.component;
    let step = |k: usize| (a.fmi2DoStep)(c, k as f64 * 0.004, 0.004, 0);
    for k in 0..100 {
        assert_eq!(step(k), OK);
    }
    let mut state: *mut c_void = std::ptr::null_mut();
    assert_eq!((a.fmi2GetFMUstate)(c, &mut state), OK);
    assert!(!state.is_null());
    let mut size = 0usize;
    assert_eq!((a.fmi2SerializedFMUstateSize)(c, state, &mut size), OK);
    let mut bytes = vec![0 as c_char; size];
    assert_eq!(
        (a.fmi2SerializeFMUstate)(c, state, bytes.as_mut_ptr(), size),
        OK
    );
    fmu.assert_refused(
        (a.fmi2SerializeFMUstate)(c, state, bytes.as_mut_ptr(), size - 1),
        &["size"],
    );
    let trace = |from: usize| -> Vec<u64> {
        (from..from + 300)
            .map(|k| {
                assert_eq!(step(k), OK);
                fmu.get(vr::TIRE_DYNAMIC_LOAD).to_bits()
            })
            .collect()
    };
    let first = trace(100);
    assert_eq!((a.fmi2SetFMUstate)(c, state), OK);
    assert_eq!(trace(100), first, "rollback continues bit-identically");
    // Through bytes, into a fresh state object.
    let mut restored: *mut c_void = std::ptr::null_mut();
    assert_eq!(
        (a.fmi2DeSerializeFMUstate)(c, bytes.as_ptr(), size, &mut restored),
        OK
    );
    assert_eq!((a.fmi2SetFMUstate)(c, restored), OK);
    assert_eq!(
        trace(100),
        first,
        "serialized round trip continues bit-identically"
    );
    // Corrupt, truncated and foreign bytes are refused and change nothing.
    let mut corrupt = bytes.clone();
    corrupt[size / 2] ^= 0x10;
    let mut other: *mut c_void = std::ptr::null_mut();
    fmu.assert_refused(
        (a.fmi2DeSerializeFMUstate)(c, corrupt.as_ptr(), size, &mut other),
        &["corrupted"],
    );
    fmu.assert_refused(
        (a.fmi2DeSerializeFMUstate)(c, bytes.as_ptr(), size - 9, &mut other),
        &["bytes"],
    );
    let foreign = vec![7 as c_char; size];
    fmu.assert_refused(
        (a.fmi2DeSerializeFMUstate)(c, foreign.as_ptr(), size, &mut other),
        &["not a serialized"],
    );
    assert!(other.is_null());
    let mut not_a_state = [0u64; 64];
    fmu.assert_refused(
        (a.fmi2SetFMUstate)(c, not_a_state.as_mut_ptr() as *mut c_void),
        &["not one made"],
    );
    fmu.assert_refused((a.fmi2SetFMUstate)(c, std::ptr::null_mut()), &["NULL"]);
    fmu.assert_refused((a.fmi2GetFMUstate)(c, std::ptr::null_mut()), &["NULL"]);
    assert_eq!((a.fmi2FreeFMUstate)(c, &mut state), OK);
    assert!(state.is_null());
    assert_eq!((a.fmi2FreeFMUstate)(c, &mut restored), OK);
    assert_eq!(
        (a.fmi2FreeFMUstate)(c, &mut state),
        OK,
        "freeing NULL is a no-op"
    );
    let mut status = 0;
    assert_eq!((a.fmi2GetStatus)(c, 0, &mut status), DISCARD);
    let mut terminated = 1;
    assert_eq!((a.fmi2GetBooleanStatus)(c, 3, &mut terminated), OK);
    assert_eq!(terminated, 0);
    fmu.take_messages();
}

#[test]
fn derivatives_and_interpolation_refuse_what_they_cannot_do() {
    let a = api();
    let fmu = Fmu::new();
    assert_eq!(fmu.set_integer(vr::ROAD_SOURCE, 1), OK);
    fmu.initialize(None);
    let c = fmu.component;
    let mut out = 0.0;
    assert_eq!(
        (a.fmi2GetDirectionalDerivative)(c, &vr::TIRE_DYNAMIC_LOAD, 1, &vr::ZG, 1, &1.0, &mut out),
        OK
    );
    assert_eq!(out, -192_000.0);
    fmu.assert_refused(
        (a.fmi2GetDirectionalDerivative)(c, &vr::TIRE_DYNAMIC_LOAD, 1, &vr::KS, 1, &1.0, &mut out),
        &["ks", "not a known"],
    );
    fmu.assert_refused(
        (a.fmi2GetDirectionalDerivative)(c, &vr::KS, 1, &vr::ZG, 1, &1.0, &mut out),
        &["ks", "not an unknown"],
    );
    fmu.assert_refused(
        (a.fmi2SetRealInputDerivatives)(c, &vr::SPEED, 1, &1, &1.0),
        &["speed"],
    );
    fmu.assert_refused(
        (a.fmi2SetRealInputDerivatives)(c, &vr::ZG, 1, &3, &1.0),
        &["order 3"],
    );
    fmu.assert_refused(
        (a.fmi2SetRealInputDerivatives)(c, &vr::M1, 1, &1, &1.0),
        &["m1"],
    );
    assert_eq!((a.fmi2SetRealInputDerivatives)(c, &vr::ZG, 1, &1, &0.5), OK);
    assert_eq!(
        (a.fmi2GetRealOutputDerivatives)(c, &vr::ROAD_DISPLACEMENT, 1, &1, &mut out),
        OK
    );
    assert_eq!(out, 0.5);
    fmu.assert_refused(
        (a.fmi2GetRealOutputDerivatives)(c, &vr::Z1, 1, &3, &mut out),
        &["order 3"],
    );
    fmu.assert_refused(
        (a.fmi2GetRealOutputDerivatives)(c, &vr::KS, 1, &1, &mut out),
        &["not an output"],
    );
}

#[test]
fn instances_on_threads_match_instances_in_sequence() {
    let run = |seed: i32| {
        let fmu = Fmu::new();
        assert_eq!(fmu.set_integer(vr::ROAD_SEED, seed), OK);
        assert_eq!(fmu.set_real(vr::KS, 15_000.0 + 100.0 * f64::from(seed)), OK);
        fmu.initialize(None);
        let mut trace = Vec::new();
        for k in 0..2000 {
            assert_eq!(
                (api().fmi2DoStep)(fmu.component, k as f64 * 1e-3, 1e-3, 1),
                OK
            );
            trace.push(fmu.get(vr::TIRE_DYNAMIC_LOAD).to_bits());
        }
        trace
    };
    let sequential: Vec<_> = (1..=6).map(run).collect();
    let threaded: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (1..=6).map(|seed| s.spawn(move || run(seed))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(sequential, threaded);
    assert_ne!(sequential[0], sequential[1]);
}

#[test]
fn one_library_serves_both_models_and_keeps_their_states_apart() {
    use quartercar::contract::vehicle_body;
    let a = api();
    let car = Fmu::new();
    let body = Fmu::of(vehicle_body::GUID);
    car.initialize(None);
    body.initialize(None);
    // A force held on the body for 1 s: heave = F t^2 / (2 m), exactly (145 N on 1450 kg).
    let force = vehicle_body::vr::FRONT_LEFT_FORCE;
    assert_eq!(body.set_real(force, 145.0), OK);
    for k in 0..1000 {
        assert_eq!((a.fmi2DoStep)(body.component, k as f64 * 1e-3, 1e-3, 1), OK);
        assert_eq!((a.fmi2DoStep)(car.component, k as f64 * 1e-3, 1e-3, 1), OK);
    }
    assert!((body.get(vehicle_body::vr::HEAVE) - 0.05).abs() < 1e-14);
    assert!((body.get(vehicle_body::vr::HEAVE_ACCELERATION) - 0.1).abs() < 1e-15);
    // The body has its own variables: QuarterCar's roadPosition (48) is its rollAcceleration,
    // and 60 is none of them.
    let (status, _) = body.real(60);
    body.assert_refused(status, &["fmi2GetReal", "unknown value reference 60"]);
    assert_eq!(vr::ROAD_POSITION, vehicle_body::vr::ROLL_ACCELERATION);
    // A QuarterCar state is not a VehicleBody state, saved or serialized.
    let mut state: *mut std::ffi::c_void = std::ptr::null_mut();
    assert_eq!((a.fmi2GetFMUstate)(car.component, &mut state), OK);
    body.assert_refused(
        (a.fmi2SetFMUstate)(body.component, state),
        &["fmi2SetFMUstate", "not one made by this FMU's VehicleBody"],
    );
    body.assert_refused(
        (a.fmi2FreeFMUstate)(body.component, &mut state),
        &["fmi2FreeFMUstate", "not one made by this FMU"],
    );
    let mut size = 0usize;
    assert_eq!(
        (a.fmi2SerializedFMUstateSize)(car.component, state, &mut size),
        OK
    );
    let mut bytes = vec![0 as std::ffi::c_char; size];
    assert_eq!(
        (a.fmi2SerializeFMUstate)(car.component, state, bytes.as_mut_ptr(), size),
        OK
    );
    let mut other: *mut std::ffi::c_void = std::ptr::null_mut();
    body.assert_refused(
        (a.fmi2DeSerializeFMUstate)(body.component, bytes.as_ptr(), size, &mut other),
        &["not a serialized VehicleBody state"],
    );
    assert!(other.is_null());
    assert_eq!((a.fmi2FreeFMUstate)(car.component, &mut state), OK);
    // A GUID of neither model names both.
    let (c, log, _cb) = Fmu::try_new("x", "{not-a-guid}", 1, false);
    assert!(c.is_null());
    assert!(log
        .0
        .lock()
        .unwrap()
        .iter()
        .any(|m| m.text.contains("QuarterCar {") && m.text.contains("VehicleBody {")));
}

#[test]
fn every_model_fits_the_layers_state_buffers() {
    use quartercar::contract::vehicle_body;
    use quartercar::fmi2::model_exchange::MAX_STATES;
    for contract in [&contract::CONTRACT, &vehicle_body::CONTRACT] {
        assert!(contract.model_exchange);
        assert!(contract.states.len() <= MAX_STATES);
        assert_eq!(contract.states.len(), contract.derivatives.len());
    }
}
