//! Model-checked call sequences: proptest drives the C ABI with long random sequences of FMI
//! calls and values, legal and illegal, in every state, and checks each result against a
//! small reference model of the FMI 2.0 Co-Simulation state machine and of our refusal rules.
//! Legal calls succeed and agree with a plain run of the model; illegal ones return
//! fmi2Error, log, and change nothing; nothing crashes.

mod common;
mod fuzzing;

use common::*;
use fuzzing::{Model as Reference, State, REALS};
use proptest::prelude::*;
use quartercar::contract::quarter_car::vr;
use quartercar::model::Inputs;
use std::ffi::c_void;

#[derive(Debug, Clone)]
enum Op {
    Setup,
    Enter,
    Exit,
    Terminate,
    Reset,
    Step { h: f64, wrong_time: bool },
    SetReal { which: usize, valid: bool },
    SetSource { source: i32 },
    SetContact { contact: i32 },
    Get,
    SaveRestore,
    NullValue,
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        2 => Just(Op::Setup),
        2 => Just(Op::Enter),
        2 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        6 => (prop::sample::select(vec![0.001, 0.0025, 0.007]), prop::bool::weighted(0.1))
            .prop_map(|(h, wrong_time)| Op::Step { h, wrong_time }),
        4 => (0..REALS.len(), prop::bool::weighted(0.7)).prop_map(|(which, valid)| Op::SetReal { which, valid }),
        1 => (0..4i32).prop_map(|source| Op::SetSource { source }),
        1 => (0..4i32).prop_map(|contact| Op::SetContact { contact }),
        3 => Just(Op::Get),
        1 => Just(Op::SaveRestore),
        1 => Just(Op::NullValue),
    ]
}

/// What can be observed without changing anything, where the state allows reading.
fn observe(fmu: &Fmu) -> Vec<u64> {
    [
        vr::KS,
        vr::C,
        vr::M1,
        vr::SPEED,
        vr::ZG,
        vr::Z1,
        vr::TIRE_DYNAMIC_LOAD,
        vr::ROAD_POSITION,
    ]
    .iter()
    .map(|&r| fmu.real(r).1.to_bits())
    .collect()
}

fn check(ops: &[Op]) -> Result<(), TestCaseError> {
    let a = api();
    let fmu = Fmu::new();
    let c = fmu.component;
    let mut model = Reference::new();
    for (index, op) in ops.iter().enumerate() {
        let readable = matches!(
            model.state,
            State::Initialization | State::StepComplete | State::Terminated
        );
        let before = readable.then(|| observe(&fmu));
        let errors_before = fmu.error_count();
        let outcome = match *op {
            Op::Setup => (
                (a.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
                model.state == State::Instantiated,
            ),
            Op::Enter => {
                let ok = model.state == State::Instantiated;
                let status = (a.fmi2EnterInitializationMode)(c);
                if ok {
                    model.state = State::Initialization;
                }
                (status, ok)
            }
            Op::Exit => {
                let ok = model.state == State::Initialization;
                let status = (a.fmi2ExitInitializationMode)(c);
                if ok {
                    model.state = State::StepComplete;
                    model.start();
                }
                (status, ok)
            }
            Op::Terminate => {
                let ok = model.state == State::StepComplete;
                let status = (a.fmi2Terminate)(c);
                if ok {
                    model.state = State::Terminated;
                }
                (status, ok)
            }
            Op::Reset => {
                let status = (a.fmi2Reset)(c);
                model = Reference::new();
                (status, true)
            }
            Op::Step { h, wrong_time } => {
                let ok = model.state == State::StepComplete && !wrong_time;
                let point = if wrong_time {
                    model.time + 0.5
                } else {
                    model.time
                };
                let status = (a.fmi2DoStep)(c, point, h, 1);
                if ok {
                    let run = model.run.as_mut().expect("initialized");
                    run.step(h, model.speed, Inputs::held(model.zg));
                    model.time += h;
                }
                (status, ok)
            }
            Op::SetReal { which, valid } => {
                let (reference, between_steps, good, bad) = REALS[which];
                let value = if valid { good } else { bad };
                let settable = match model.state {
                    State::Instantiated | State::Initialization => true,
                    State::StepComplete => between_steps,
                    State::Terminated => false,
                };
                let ok = settable && valid;
                let status = fmu.set_real(reference, value);
                if ok {
                    *model.slot(reference) = value;
                    if let Some(run) = model.run.as_mut() {
                        run.set_suspension(model.suspension);
                    }
                }
                (status, ok)
            }
            Op::SetSource { source } => {
                let ok = matches!(model.state, State::Instantiated | State::Initialization)
                    && (1..=3).contains(&source);
                let status = fmu.set_integer(vr::ROAD_SOURCE, source);
                if ok {
                    model.road_source = source;
                }
                (status, ok)
            }
            Op::SetContact { contact } => {
                let ok = matches!(model.state, State::Instantiated | State::Initialization)
                    && (1..=2).contains(&contact);
                let status = fmu.set_integer(vr::TIRE_CONTACT, contact);
                if ok {
                    model.suspension.unilateral_tire = contact == 1;
                }
                (status, ok)
            }
            Op::Get => {
                let (status, z1) = fmu.real(vr::Z1);
                if readable && status == OK {
                    if let (Some(run), State::StepComplete | State::Terminated) =
                        (&model.run, model.state)
                    {
                        let plain = run.outputs(model.zg);
                        prop_assert_eq!(
                            z1.to_bits(),
                            plain.z1.to_bits(),
                            "op {}: z1 differs from a plain run",
                            index
                        );
                        let (_, load) = fmu.real(vr::TIRE_DYNAMIC_LOAD);
                        prop_assert_eq!(load.to_bits(), plain.tire_dynamic_load.to_bits());
                    }
                }
                (status, readable)
            }
            Op::SaveRestore => {
                let mut state: *mut c_void = std::ptr::null_mut();
                let status = (a.fmi2GetFMUstate)(c, &mut state);
                if status == OK {
                    prop_assert_eq!((a.fmi2SetFMUstate)(c, state), OK);
                    prop_assert_eq!((a.fmi2FreeFMUstate)(c, &mut state), OK);
                }
                (status, true)
            }
            Op::NullValue => {
                let reference = vr::KS;
                (
                    (a.fmi2GetReal)(c, &reference, 1, std::ptr::null_mut()),
                    false,
                )
            }
        };
        let what = format!("op {index} {op:?} in {:?}", model.state);
        check_outcome(&fmu, &what, outcome, errors_before, before, || {
            observe(&fmu)
        })
        .map_err(TestCaseError::fail)?;
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn random_call_sequences_follow_the_reference_model(ops in prop::collection::vec(op(), 1..120)) {
        check(&ops)?;
    }
}
