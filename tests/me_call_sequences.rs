//! Model-checked Model Exchange call sequences: proptest drives a QuarterCar instance made for
//! Model Exchange with long random sequences of calls, legal and illegal, in every state, and
//! checks each result against a reference model of the FMI 2.0 Model Exchange state machine
//! (section 3.2.3) and of the layer's rules, with its own `ContinuousQuarterCar` (the model
//! crate's, driven directly) mirroring every accepted call. Legal calls succeed and their values
//! equal the mirror's bit for bit; illegal ones return fmi2Error, log, and change nothing.

mod common;

use common::*;
use proptest::prelude::*;
use quartercar::contract::quarter_car::{vr, CONTRACT, DERIVATIVES, EVENT_INDICATORS, STATES};
use quartercar::fmi2::model::with_start_values;
use quartercar::fmi2::quarter_car::settings::Settings;
use quartercar::model::simulation::continuous::{
    ContinuousInputs, ContinuousQuarterCar, CONTINUOUS_STATES,
};
use quartercar::model::{StopParameters, SuspensionParameters};
use std::ffi::c_void;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    Instantiated,
    Initialization,
    Event,
    Continuous,
    Terminated,
}

#[derive(Debug, Clone)]
enum Op {
    Setup,
    Enter,
    Exit,
    Terminate,
    Reset,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    /// Forward by `dt` (negative: back).
    SetTime(f64),
    /// Perturb state `which` by `delta` (NaN: refused).
    SetStates {
        which: usize,
        delta: f64,
    },
    GetStates,
    GetDerivatives,
    GetIndicators,
    WrongLength,
    DoStep,
    SetSpeed(f64),
    SetStiffness(f64),
    SaveRestore,
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        1 => Just(Op::Setup),
        2 => Just(Op::Enter),
        2 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        3 => Just(Op::EnterEventMode),
        3 => Just(Op::NewDiscreteStates),
        3 => Just(Op::EnterContinuousTimeMode),
        1 => Just(Op::CompletedIntegratorStep),
        6 => prop::sample::select(vec![0.0004, 0.0021, 0.006, -0.003]).prop_map(Op::SetTime),
        5 => (0..CONTINUOUS_STATES, prop::sample::select(vec![1e-3, -2e-4, 0.5, f64::NAN]))
            .prop_map(|(which, delta)| Op::SetStates { which, delta }),
        2 => Just(Op::GetStates),
        4 => Just(Op::GetDerivatives),
        2 => Just(Op::GetIndicators),
        1 => Just(Op::WrongLength),
        1 => Just(Op::DoStep),
        2 => prop::sample::select(vec![0.0, 7.5, 20.0, -1.0]).prop_map(Op::SetSpeed),
        1 => prop::sample::select(vec![15000.0, 21000.0, -5.0]).prop_map(Op::SetStiffness),
        1 => Just(Op::SaveRestore),
    ]
}

/// The reference: the state machine, the settings the sequence set, and a mirror built from
/// them at fmi2ExitInitializationMode and driven by every accepted call.
struct Reference {
    state: State,
    speed: f64,
    stiffness: f64,
    mirror: Option<ContinuousQuarterCar>,
}

impl Reference {
    fn new() -> Self {
        Self {
            state: State::Instantiated,
            speed: 20.0,
            stiffness: SuspensionParameters::PAPER.suspension_stiffness_n_per_m,
            mirror: None,
        }
    }

    fn suspension(&self) -> SuspensionParameters {
        SuspensionParameters {
            suspension_stiffness_n_per_m: self.stiffness,
            // The contract's start value tire.contact = 1.
            unilateral_tire: true,
            stops: StopParameters::ASSUMED,
            ..SuspensionParameters::PAPER
        }
    }

    /// What fmi2ExitInitializationMode builds: the contract's start values with the speed
    /// and stiffness as set (the generated class B road with the paper's bump).
    fn start(&mut self) {
        let mut settings = with_start_values(Settings::default(), &CONTRACT);
        settings.speed_m_per_s = self.speed;
        settings.suspension = self.suspension();
        self.mirror = Some(
            settings
                .build_continuous(0.0, &Default::default())
                .expect("a mirror on a road of its own"),
        );
    }

    fn inputs(&self) -> ContinuousInputs {
        ContinuousInputs {
            speed_m_per_s: self.speed,
            ..ContinuousInputs::default()
        }
    }
}

fn states_of(fmu: &Fmu) -> (Status, [f64; CONTINUOUS_STATES]) {
    let mut x = [0.0; CONTINUOUS_STATES];
    let status = (api().fmi2GetContinuousStates)(fmu.component, x.as_mut_ptr(), x.len());
    (status, x)
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

fn check(ops: &[Op]) -> Result<(), TestCaseError> {
    let a = api();
    let fmu = Fmu::model_exchange();
    let c = fmu.component;
    let mut model = Reference::new();
    let mut time = 0.0f64;
    let mut event_time = 0.0f64;
    for (index, op) in ops.iter().enumerate() {
        let initialized = matches!(
            model.state,
            State::Event | State::Continuous | State::Terminated
        );
        let before = initialized.then(|| bits(&states_of(&fmu).1));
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
                    model.state = State::Event;
                    model.start();
                    time = 0.0;
                    event_time = 0.0;
                }
                (status, ok)
            }
            Op::Terminate => {
                let ok = matches!(model.state, State::Event | State::Continuous);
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
            Op::EnterEventMode => {
                let ok = matches!(model.state, State::Event | State::Continuous);
                let status = (a.fmi2EnterEventMode)(c);
                if ok {
                    model.state = State::Event;
                }
                (status, ok)
            }
            Op::NewDiscreteStates => {
                let ok = model.state == State::Event;
                let mut info = EventInfo::default();
                let status = (a.fmi2NewDiscreteStates)(c, &mut info);
                if ok {
                    let inputs = model.inputs();
                    let mirror = model.mirror.as_mut().expect("initialized");
                    let outcome = mirror.event(&inputs);
                    event_time = time;
                    prop_assert_eq!(info.next_event_time_defined, 1);
                    prop_assert_eq!(
                        info.next_event_time.to_bits(),
                        outcome.next_time_s.unwrap().to_bits()
                    );
                    prop_assert_eq!(info.values_of_continuous_states_changed, 0);
                    // A result beyond what the model promises among the samples is logged
                    // as a warning, and the call still returns fmi2OK (returnWarnings is
                    // false), as in CS; the events the model handles are never warnings.
                    prop_assert_eq!(status, OK);
                    (OK, true)
                } else {
                    (status, false)
                }
            }
            Op::EnterContinuousTimeMode => {
                let ok = model.state == State::Event;
                let status = (a.fmi2EnterContinuousTimeMode)(c);
                if ok {
                    model.state = State::Continuous;
                }
                (status, ok)
            }
            Op::CompletedIntegratorStep => {
                let ok = model.state == State::Continuous;
                let (mut enter, mut stop) = (7, 7);
                let status = (a.fmi2CompletedIntegratorStep)(c, 1, &mut enter, &mut stop);
                if ok {
                    prop_assert_eq!((enter, stop), (0, 0));
                }
                (status, ok)
            }
            Op::SetTime(dt) => {
                let to = time + dt;
                // Time may not go back past the last event, by more than the rounding of the
                // sums that reach it (the FMU's documented slack of 1e-12 of the time).
                let slack = 1e-12 * (event_time.abs() + 1.0);
                let ok = matches!(model.state, State::Event | State::Continuous)
                    && to >= event_time - slack;
                let status = (a.fmi2SetTime)(c, to);
                if ok {
                    time = to;
                    model.mirror.as_mut().unwrap().set_time(to);
                }
                (status, ok)
            }
            Op::SetStates { which, delta } => {
                let ok = model.state == State::Continuous && delta.is_finite();
                let (_, mut x) = states_of(&fmu);
                x[which] += delta;
                let status = (a.fmi2SetContinuousStates)(c, x.as_ptr(), x.len());
                if ok {
                    model.mirror.as_mut().unwrap().set_states(&x);
                }
                (status, ok)
            }
            Op::GetStates => {
                let ok = model.state != State::Instantiated;
                let (status, x) = states_of(&fmu);
                if ok && initialized {
                    let mirror = model.mirror.as_ref().unwrap();
                    prop_assert_eq!(bits(&x), bits(mirror.states()));
                }
                (status, ok)
            }
            Op::GetDerivatives => {
                let ok = initialized;
                let mut dx = [0.0; CONTINUOUS_STATES];
                let status = (a.fmi2GetDerivatives)(c, dx.as_mut_ptr(), dx.len());
                if ok {
                    let mut expected = [0.0; CONTINUOUS_STATES];
                    let inputs = model.inputs();
                    model
                        .mirror
                        .as_ref()
                        .unwrap()
                        .derivatives(&inputs, &mut expected);
                    prop_assert_eq!(bits(&dx), bits(&expected), "op {}", index);
                }
                (status, ok)
            }
            Op::GetIndicators => {
                let ok = model.state != State::Instantiated;
                let mut z = [0.0; EVENT_INDICATORS];
                let status = (a.fmi2GetEventIndicators)(c, z.as_mut_ptr(), z.len());
                if ok && initialized {
                    let mut expected = [0.0; EVENT_INDICATORS];
                    let inputs = model.inputs();
                    model
                        .mirror
                        .as_ref()
                        .unwrap()
                        .event_indicators(&inputs, &mut expected);
                    prop_assert_eq!(bits(&z), bits(&expected));
                }
                (status, ok)
            }
            Op::WrongLength => {
                let mut x = [0.0; CONTINUOUS_STATES];
                (
                    (a.fmi2GetDerivatives)(c, x.as_mut_ptr(), STATES.len() - 1),
                    false,
                )
            }
            Op::DoStep => ((a.fmi2DoStep)(c, time, 0.001, 1), false),
            Op::SetSpeed(speed) => {
                // A continuous input: in every state but the terminated one, within its range.
                let ok = model.state != State::Terminated && speed >= 0.0;
                let status = fmu.set_real(vr::SPEED, speed);
                if ok {
                    model.speed = speed;
                }
                (status, ok)
            }
            Op::SetStiffness(ks) => {
                // A tunable parameter: not in continuous-time mode.
                let ok = matches!(
                    model.state,
                    State::Instantiated | State::Initialization | State::Event
                ) && ks > 0.0;
                let status = fmu.set_real(vr::KS, ks);
                if ok {
                    model.stiffness = ks;
                    let suspension = model.suspension();
                    if let Some(mirror) = model.mirror.as_mut() {
                        mirror.set_suspension(suspension);
                    }
                }
                (status, ok)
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
        };
        let what = format!("op {index} {op:?} in {:?}", model.state);
        check_outcome(&fmu, &what, outcome, errors_before, before, || {
            bits(&states_of(&fmu).1)
        })
        .map_err(TestCaseError::fail)?;
    }
    prop_assert_eq!(STATES.len(), DERIVATIVES.len());
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn random_model_exchange_sequences_follow_the_reference_model(ops in prop::collection::vec(op(), 1..120)) {
        check(&ops)?;
    }
}
