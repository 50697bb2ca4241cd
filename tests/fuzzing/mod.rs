//! The bodies of the fuzz targets, shared by `fuzz/fuzz_targets/*.rs` (libFuzzer on the
//! nightly toolchain, the exports linked in-process) and `tests/fuzz_replay.rs` (stable,
//! through the packaged library), which replays the committed corpora. Each body decodes
//! its bytes into calls and asserts the invariants, not only that nothing crashes:
//! - a refused call returns fmi2Error (or fmi2Discard), logs a message without `%`, and
//!   changes nothing that can be observed;
//! - no call returns fmi2Fatal (the boundary's answer to a caught panic);
//! - a successful step equals a plain run of the model (while the sequence has used only
//!   calls the reference follows), a restored state steps bit-identically, and a decoded
//!   state serializes back to the very bytes it came from.
#![allow(dead_code)]

use crate::common::*;
use arbitrary::{Arbitrary, Unstructured};
use quartercar::contract::quarter_car::{self as contract, vr};
use quartercar::contract::{vehicle_body, Contract, ValueType, Variable};
use quartercar::model::{
    BumpParameters, Coupling, Inputs, RoadParameters, SamplingPlan, Simulation, StopParameters,
    SuspensionParameters, Track,
};
use std::ffi::{c_char, c_int, c_uint, c_void};
use std::sync::OnceLock;

/// The fmi2Status values.
const FATAL: Status = 4;
const LAST_SUCCESSFUL_TIME: c_int = 2;

/// The longest step a sequence may take (s): the FMU takes any finite step, but its work
/// grows with the step (the road's cells and the samples inside it), and a fuzz input must
/// stay fast.
const MAX_STEP_S: f64 = 2.0;

/// Values that find edges: NaN, infinities, subnormals, huge and tiny, signed zeros.
const SPECIAL_REALS: [f64; 14] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    f64::MIN_POSITIVE,
    5e-324,
    1e-300,
    -1.0,
    1.0,
    1e6,
    1e300,
    f64::MAX,
    -f64::MAX,
];

/// QuarterCar's Real variables, in the order [`observe`] reads them.
fn reals() -> impl Iterator<Item = &'static Variable> {
    reals_of(&contract::CONTRACT)
}

/// The Real variables of a model, in the order [`observe_of`] reads them.
fn reals_of(model: &'static Contract) -> impl Iterator<Item = &'static Variable> {
    model
        .variables
        .iter()
        .filter(|v| v.value_type == ValueType::Real)
}

/// Every Real a QuarterCar reports, as bits (NaN-safe to compare), where reading is allowed.
fn observe(fmu: &Fmu) -> Option<Vec<u64>> {
    observe_of(fmu, &contract::CONTRACT)
}

/// Every Real an instance of `model` reports, as bits, where reading is allowed.
fn observe_of(fmu: &Fmu, model: &'static Contract) -> Option<Vec<u64>> {
    let references: Vec<c_uint> = reals_of(model).map(|v| v.value_reference).collect();
    let mut values = vec![0.0; references.len()];
    let status = (api().fmi2GetReal)(
        fmu.component,
        references.as_ptr(),
        references.len(),
        values.as_mut_ptr(),
    );
    (status == OK).then(|| values.iter().map(|v| v.to_bits()).collect())
}

/// The checks every call's result must pass.
fn check_status(fmu: &Fmu, what: &str, status: Status, errors_before: usize) {
    assert!(
        matches!(status, OK | WARNING | DISCARD | ERROR),
        "{what}: status {status} (fmi2Fatal is a caught panic): {:?}",
        fmu.messages().last()
    );
    if status == ERROR || status == DISCARD {
        assert!(
            fmu.error_count() > errors_before || status == DISCARD,
            "{what}: refused without a message"
        );
    }
    if let Some(m) = fmu.messages().iter().find(|m| m.text.contains('%')) {
        panic!("{what}: a message contains a percent sign: {:?}", m.text);
    }
}

/// The bytes of a saved state, through fmi2SerializedFMUstateSize and fmi2SerializeFMUstate.
pub fn serialize(fmu: &Fmu, state: *mut c_void) -> Vec<u8> {
    let a = api();
    let mut size = 0usize;
    assert_eq!(
        (a.fmi2SerializedFMUstateSize)(fmu.component, state, &mut size),
        OK,
        "{}",
        fmu.last_error()
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        (a.fmi2SerializeFMUstate)(
            fmu.component,
            state,
            bytes.as_mut_ptr() as *mut c_char,
            size
        ),
        OK,
        "{}",
        fmu.last_error()
    );
    bytes
}

/// A real serialized state: the paper's car 0.3 s into its run (generated road, inside the
/// filter's block, samples taken), the base that mutations start from.
pub fn real_state_bytes(road_source: i32) -> Vec<u8> {
    static BYTES: [OnceLock<Vec<u8>>; 2] = [OnceLock::new(), OnceLock::new()];
    BYTES[usize::from(road_source == 2)]
        .get_or_init(|| make_real_state_bytes(road_source))
        .clone()
}

fn make_real_state_bytes(road_source: i32) -> Vec<u8> {
    let fmu = Fmu::new();
    assert_eq!(fmu.set_integer(vr::ROAD_SOURCE, road_source), OK);
    assert_eq!(fmu.set_real(vr::ZG, 0.01), OK);
    fmu.initialize(None);
    for k in 0..60 {
        assert_eq!(
            (api().fmi2DoStep)(fmu.component, k as f64 * 0.005, 0.005, 1),
            OK
        );
    }
    saved_bytes(&fmu)
}

/// A real serialized VehicleBody state: 0.3 s under ramped corner forces, comfort samples
/// taken.
pub fn real_body_state_bytes() -> Vec<u8> {
    static BYTES: OnceLock<Vec<u8>> = OnceLock::new();
    BYTES
        .get_or_init(|| {
            let a = api();
            let fmu = Fmu::of(vehicle_body::GUID);
            fmu.initialize(None);
            let forces = [
                vehicle_body::vr::FRONT_LEFT_FORCE,
                vehicle_body::vr::REAR_RIGHT_FORCE,
            ];
            for k in 0..60 {
                let values = [100.0 * (k % 7) as f64, -40.0];
                assert_eq!(
                    (a.fmi2SetReal)(fmu.component, forces.as_ptr(), 2, values.as_ptr()),
                    OK
                );
                let orders = [1, 2];
                let rates = [500.0, -2e4];
                assert_eq!(
                    (a.fmi2SetRealInputDerivatives)(
                        fmu.component,
                        forces.as_ptr(),
                        2,
                        orders.as_ptr(),
                        rates.as_ptr()
                    ),
                    OK
                );
                assert_eq!(
                    (a.fmi2DoStep)(fmu.component, k as f64 * 0.005, 0.005, 1),
                    OK
                );
            }
            saved_bytes(&fmu)
        })
        .clone()
}

/// The instance's current state, serialized (got, serialized and freed).
pub fn saved_bytes(fmu: &Fmu) -> Vec<u8> {
    let mut state: *mut c_void = std::ptr::null_mut();
    assert_eq!((api().fmi2GetFMUstate)(fmu.component, &mut state), OK);
    let bytes = serialize(fmu, state);
    assert_eq!((api().fmi2FreeFMUstate)(fmu.component, &mut state), OK);
    bytes
}

/// Where the serialized format's header ends and its payload begins.
pub fn payload_start(bytes: &[u8]) -> Option<usize> {
    let guid_length = usize::from(u16::from_le_bytes(bytes.get(12..14)?.try_into().ok()?));
    Some(14 + guid_length + 8)
}

/// Makes the length field and the CRC-32 agree with the bytes, so that a mutation reaches the
/// payload decoder instead of stopping at the checksum.
pub fn fix_header(bytes: &mut [u8]) {
    let Some(start) = payload_start(bytes) else {
        return;
    };
    if bytes.len() < start + 4 {
        return;
    }
    let payload = (bytes.len() - start - 4) as u64;
    bytes[start - 8..start].copy_from_slice(&payload.to_le_bytes());
    let end = bytes.len() - 4;
    let crc = crc32(&bytes[..end]);
    bytes[end..].copy_from_slice(&crc.to_le_bytes());
}

/// CRC-32 (IEEE), written out here so that the check is independent of the FMU's crate.
fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// One edit of a real serialized state.
#[derive(Debug, Arbitrary)]
enum Edit {
    Set { at: u16, byte: u8 },
    Insert { at: u16, byte: u8 },
    Remove { at: u16 },
    Truncate { at: u16 },
    Real { at: u16, which: u8 },
}

fn apply(bytes: &mut Vec<u8>, edit: &Edit) {
    let len = bytes.len().max(1);
    match *edit {
        Edit::Set { at, byte } => {
            if let Some(b) = bytes.get_mut(usize::from(at) % len) {
                *b = byte;
            }
        }
        Edit::Insert { at, byte } => bytes.insert(usize::from(at) % (bytes.len() + 1), byte),
        Edit::Remove { at } => {
            if !bytes.is_empty() {
                bytes.remove(usize::from(at) % len);
            }
        }
        Edit::Truncate { at } => bytes.truncate(usize::from(at) % len),
        Edit::Real { at, which } => {
            let value = SPECIAL_REALS[usize::from(which) % SPECIAL_REALS.len()];
            let at = usize::from(at) % len;
            if at + 8 <= bytes.len() {
                bytes[at..at + 8].copy_from_slice(&value.to_le_bytes());
            }
        }
    }
}

/// Target 1: `fmi2DeSerializeFMUstate` on arbitrary bytes (first byte 0 mod 7), or on a real
/// state edited by the input: a QuarterCar's of the generated road (1, 2) or the external one
/// (3, 4), or a VehicleBody's (5, 6), as edited (odd) or with its length and checksum made to
/// agree (even). QuarterCar states and arbitrary bytes are decoded by a QuarterCar, VehicleBody
/// states by a VehicleBody.
pub fn deserialize_state(data: &[u8]) {
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let kind = mode % 7;
    let bytes = match kind {
        0 => rest.to_vec(),
        kind => {
            let fix = kind % 2 == 0;
            let mut bytes = match kind {
                1 | 2 => real_state_bytes(2),
                3 | 4 => real_state_bytes(1),
                _ => real_body_state_bytes(),
            };
            let mut u = Unstructured::new(rest);
            let edits: Vec<Edit> = u.arbitrary().unwrap_or_default();
            for edit in edits.iter().take(64) {
                apply(&mut bytes, edit);
            }
            if fix {
                fix_header(&mut bytes);
            }
            bytes
        }
    };
    if kind >= 5 {
        BODY_HOST.with(|host| decode_into(&host.0, host.1, &bytes, &vehicle_body::CONTRACT));
    } else {
        HOST.with(|host| decode_into(&host.0, host.1, &bytes, &contract::CONTRACT));
    }
}

thread_local! {
    /// The instance that decodes, made once per thread and put back into its base state
    /// before each input (a new instance per input would spend the run on matrix
    /// exponentials): on the external road, 0.01 s into its run. The states it decodes carry
    /// their own settings, the generated road among them.
    static HOST: (Fmu, usize) = {
        let a = api();
        let fmu = Fmu::new();
        assert_eq!(fmu.set_integer(vr::ROAD_SOURCE, 1), OK);
        fmu.initialize(None);
        assert_eq!((a.fmi2DoStep)(fmu.component, 0.0, 0.01, 1), OK);
        let mut base: *mut c_void = std::ptr::null_mut();
        assert_eq!((a.fmi2GetFMUstate)(fmu.component, &mut base), OK);
        (fmu, base as usize)
    };

    /// The VehicleBody that decodes its states, 0.01 s into its run.
    static BODY_HOST: (Fmu, usize) = {
        let a = api();
        let fmu = Fmu::of(vehicle_body::GUID);
        fmu.initialize(None);
        assert_eq!((a.fmi2DoStep)(fmu.component, 0.0, 0.01, 1), OK);
        let mut base: *mut c_void = std::ptr::null_mut();
        assert_eq!((a.fmi2GetFMUstate)(fmu.component, &mut base), OK);
        (fmu, base as usize)
    };
}

fn decode_into(fmu: &Fmu, base: usize, bytes: &[u8], model: &'static Contract) {
    let a = api();
    assert_eq!((a.fmi2SetFMUstate)(fmu.component, base as *mut c_void), OK);
    fmu.take_messages();
    let before = observe_of(fmu, model);
    let errors = fmu.error_count();
    let mut state: *mut c_void = std::ptr::null_mut();
    let status = (a.fmi2DeSerializeFMUstate)(
        fmu.component,
        bytes.as_ptr() as *const c_char,
        bytes.len(),
        &mut state,
    );
    check_status(fmu, "fmi2DeSerializeFMUstate", status, errors);
    if status != OK {
        assert_eq!(status, ERROR);
        assert!(state.is_null(), "a refused state was handed out");
        assert_eq!(
            observe_of(fmu, model),
            before,
            "a refused state changed the instance"
        );
        return;
    }
    // Accepted: the format is canonical, so the decoded state serializes to the same bytes.
    assert!(!state.is_null());
    let again = serialize(fmu, state);
    if again.as_slice() != bytes {
        let at = again.iter().zip(bytes).position(|(a, b)| a != b);
        panic!(
            "a decoded state serializes to other bytes: {} bytes in, {} out, first difference at {at:?} (payload from {:?})",
            bytes.len(),
            again.len(),
            payload_start(bytes)
        );
    }
    let errors = fmu.error_count();
    let status = (a.fmi2SetFMUstate)(fmu.component, state);
    check_status(fmu, "fmi2SetFMUstate", status, errors);
    assert_eq!(
        status,
        OK,
        "a decoded state was refused: {}",
        fmu.last_error()
    );
    // Whatever the state, the instance answers every call with a status, never a panic.
    let mut time = f64::NAN;
    let errors = fmu.error_count();
    let status = (a.fmi2GetRealStatus)(fmu.component, LAST_SUCCESSFUL_TIME, &mut time);
    check_status(fmu, "fmi2GetRealStatus", status, errors);
    let errors = fmu.error_count();
    let status = (a.fmi2DoStep)(fmu.component, time, 0.01, 1);
    check_status(fmu, "fmi2DoStep after a decoded state", status, errors);
    if let (OK | WARNING, Some(values)) = (status, observe_of(fmu, model)) {
        let not_finite: Vec<String> = reals_of(model)
            .zip(&values)
            .filter(|(_, v)| !f64::from_bits(**v).is_finite())
            .map(|(variable, v)| format!("{} = {}", variable.name, f64::from_bits(*v)))
            .collect();
        assert!(
            not_finite.is_empty(),
            "a step from a decoded state gave values that are not finite: {not_finite:?}"
        );
    }
    assert_eq!((a.fmi2FreeFMUstate)(fmu.component, &mut state), OK);
}

/// The FMI 2.0 Co-Simulation states the reference model tracks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum State {
    Instantiated,
    Initialization,
    StepComplete,
    Terminated,
}

/// A value from the input: one of the special values or arbitrary bits.
#[derive(Debug, Clone, Copy, Arbitrary)]
enum Real {
    Special(u8),
    Bits(u64),
}

impl Real {
    fn value(self) -> f64 {
        match self {
            Real::Special(i) => SPECIAL_REALS[usize::from(i) % SPECIAL_REALS.len()],
            Real::Bits(bits) => f64::from_bits(bits),
        }
    }
}

/// A value reference from the input: one of the contract's, or any number.
#[derive(Debug, Clone, Copy, Arbitrary)]
enum Reference {
    Known(u8),
    Any(u32),
}

impl Reference {
    fn get(self) -> u32 {
        match self {
            Reference::Known(i) => {
                contract::VARIABLES[usize::from(i) % contract::VARIABLES.len()].value_reference
            }
            Reference::Any(r) => r,
        }
    }
}

/// One call of a sequence. The first group is followed by the reference model exactly; the
/// `Wild` calls take any value reference and value, and once one of them succeeds in changing
/// something the reference stops predicting values (it still predicts the state machine).
#[derive(Debug, Clone, Arbitrary)]
enum Op {
    Setup {
        stop: Option<u8>,
    },
    Enter,
    Exit,
    Terminate,
    Reset,
    Step {
        h: u8,
        wrong_time: bool,
    },
    SetReal {
        which: u8,
        valid: bool,
    },
    SetSource {
        source: i8,
    },
    /// `tire.contact`: 1 unilateral, 2 linear, anything else refused.
    SetContact {
        contact: i8,
    },
    Get,
    SaveStepRestoreStep {
        h: u8,
    },
    SerializeRoundTrip,
    NullValue,
    WildSetReal {
        references: Vec<Reference>,
        value: Real,
    },
    WildSetInteger {
        reference: Reference,
        value: i32,
    },
    WildSetBoolean {
        reference: Reference,
        value: i32,
    },
    WildGet {
        references: Vec<Reference>,
        kind: u8,
    },
    WildStep {
        h: Real,
    },
    WildInputDerivative {
        reference: Reference,
        order: i32,
        value: Real,
    },
    WildOutputDerivative {
        reference: Reference,
        order: i32,
    },
    WildDirectional {
        unknown: Reference,
        known: Reference,
        seed: Real,
    },
    WildStatus {
        kind: i32,
    },
    WildLogging {
        on: bool,
        category: u8,
    },
    CancelStep,
}

/// Settable Reals: (value reference, tunable or input, a valid value, an invalid value).
pub const REALS: [(u32, bool, f64, f64); 9] = [
    (vr::KS, true, 19_000.0, -1.0),
    (vr::C, true, 1_800.0, f64::NAN),
    (vr::M1, false, 36.0, 0.0),
    (vr::SPEED, true, 13.0, -5.0),
    (vr::ZG, true, 0.004, f64::INFINITY),
    // The asymmetric damper: its strokes change inside steps from the first unequal pair.
    (vr::C_COMPRESSION_FACTOR, true, 0.3, -0.5),
    (vr::C_REBOUND_FACTOR, true, 2.8, 1e9),
    // The stops: a stiffer bump stop engaging sooner (class B reaches it), a shorter rebound.
    (vr::BUMP_STOP_STIFFNESS, false, 5e5, -1.0),
    (vr::SUSPENSION_TRAVEL_LIMIT, false, 0.004, f64::NAN),
];

const STEPS: [f64; 6] = [0.001, 0.0025, 0.007, 1e-9, 0.13, 1.7];

/// The reference: what the standard and our rules say, and a plain run of the model (also
/// the reference of the proptest sequences in `tests/call_sequences.rs`).
pub struct Model {
    /// The FMI state.
    pub state: State,
    /// The suspension parameters as set.
    pub suspension: SuspensionParameters,
    /// `roadSource` as set.
    pub road_source: i32,
    /// `speed` as set, m/s.
    pub speed: f64,
    /// `zg` as set, m.
    pub zg: f64,
    /// The FMU's time, s.
    pub time: f64,
    /// The stop time of fmi2SetupExperiment, s.
    pub stop: Option<f64>,
    /// The plain run, from fmi2ExitInitializationMode on.
    pub run: Option<Simulation>,
    /// False once a wild call changed something the reference does not follow.
    pub tracking: bool,
}

impl Model {
    /// A freshly instantiated FMU.
    pub fn new() -> Self {
        Self {
            state: State::Instantiated,
            // The contract's start values: the unilateral tire (tire.contact = 1).
            suspension: SuspensionParameters {
                unilateral_tire: true,
                stops: StopParameters::ASSUMED,
                ..SuspensionParameters::PAPER
            },
            road_source: 2,
            speed: 20.0,
            zg: 0.0,
            time: 0.0,
            stop: None,
            run: None,
            tracking: true,
        }
    }

    /// fmi2ExitInitializationMode: the plain run starts.
    pub fn start(&mut self) {
        let plan = SamplingPlan::paper(&self.suspension);
        let velocity = Coupling {
            road_velocity_input: true,
            external_body: false,
        };
        self.run = Some(if self.road_source == 1 {
            Simulation::external(self.suspension, 0.0, self.zg, 0.0, plan)
        } else if self.road_source == 3 {
            let track = Track::External {
                zg0_m: self.zg,
                offset_m: 0.0,
                coupling: velocity,
            };
            Simulation::new(self.suspension, track, 0.0, plan)
        } else {
            Simulation::generated(
                self.suspension,
                RoadParameters::PAPER,
                BumpParameters::PAPER,
                0.0,
                plan,
            )
        });
    }

    /// Whether a step of `h` ends by the stop time, with the drift the FMU allows masters
    /// (documented: 1e-9 of the time plus 1e-6 of the step).
    fn fits(&self, h: f64) -> bool {
        let tolerance = 1e-9 * (self.time.abs() + 1.0) + 1e-6 * h;
        self.stop
            .is_none_or(|stop| self.time + h <= stop + tolerance)
    }

    fn step(&mut self, h: f64) {
        if let Some(run) = self.run.as_mut() {
            run.step(h, self.speed, Inputs::held(self.zg));
        }
        self.time += h;
    }

    fn readable(&self) -> bool {
        self.state != State::Instantiated
    }

    /// The value a settable Real of `REALS` is kept in.
    pub fn slot(&mut self, reference: u32) -> &mut f64 {
        match reference {
            vr::KS => &mut self.suspension.suspension_stiffness_n_per_m,
            vr::C => &mut self.suspension.damping_n_s_per_m,
            vr::M1 => &mut self.suspension.unsprung_mass_kg,
            vr::C_COMPRESSION_FACTOR => &mut self.suspension.compression_damping_factor,
            vr::C_REBOUND_FACTOR => &mut self.suspension.rebound_damping_factor,
            vr::BUMP_STOP_STIFFNESS => &mut self.suspension.stops.bump_stiffness_n_per_m,
            vr::SUSPENSION_TRAVEL_LIMIT => &mut self.suspension.stops.compression_clearance_m,
            vr::SPEED => &mut self.speed,
            _ => &mut self.zg,
        }
    }
}

/// The FMU's time as it reports it.
fn fmu_time(fmu: &Fmu) -> f64 {
    let mut time = f64::NAN;
    (api().fmi2GetRealStatus)(fmu.component, LAST_SUCCESSFUL_TIME, &mut time);
    time
}

/// Target 2: a sequence of calls decoded from the input, checked call by call against the
/// reference state machine and a plain run.
pub fn call_sequence(data: &[u8]) {
    let mut u = Unstructured::new(data);
    let ops: Vec<Op> = match u.arbitrary() {
        Ok(ops) => ops,
        Err(_) => return,
    };
    let a = api();
    let fmu = Fmu::new();
    let c = fmu.component;
    let mut model = Model::new();
    for (index, op) in ops.iter().take(200).enumerate() {
        let before = model.readable().then(|| observe(&fmu)).flatten();
        let errors = fmu.error_count();
        let what = format!("op {index} {op:?} in {:?}", model.state);
        // (status, Some(expected success) where the reference predicts it, changes state)
        let (status, expected): (Status, Option<bool>) = match op {
            Op::Setup { stop } => {
                let stop = stop.map(|s| f64::from(s) * 0.01);
                let ok = model.state == State::Instantiated;
                let status = (a.fmi2SetupExperiment)(
                    c,
                    0,
                    0.0,
                    0.0,
                    c_int::from(stop.is_some()),
                    stop.unwrap_or(0.0),
                );
                if ok {
                    model.stop = stop;
                }
                (status, Some(ok))
            }
            Op::Enter => {
                let ok = model.state == State::Instantiated;
                let status = (a.fmi2EnterInitializationMode)(c);
                if ok {
                    model.state = State::Initialization;
                }
                (status, Some(ok))
            }
            Op::Exit => {
                let legal = model.state == State::Initialization;
                // A measured road (roadSource = 4) on road.file's start value needs a road
                // packed in the resources, which the harness's folder does not hold: refused,
                // still in initialization mode.
                let starts = legal && model.road_source != 4;
                let status = (a.fmi2ExitInitializationMode)(c);
                if starts && status == OK {
                    model.state = State::StepComplete;
                    model.start();
                }
                // After wild settings the reference cannot say whether they fit together.
                (status, (model.tracking || !legal).then_some(starts))
            }
            Op::Terminate => {
                let ok = model.state == State::StepComplete;
                let status = (a.fmi2Terminate)(c);
                if ok {
                    model.state = State::Terminated;
                }
                (status, Some(ok))
            }
            Op::Reset => {
                let status = (a.fmi2Reset)(c);
                model = Model::new();
                (status, Some(true))
            }
            Op::Step { h, wrong_time } => {
                let h = STEPS[usize::from(*h) % STEPS.len()];
                let ok = model.state == State::StepComplete && !wrong_time && model.fits(h);
                let point = if *wrong_time {
                    model.time + 0.5
                } else {
                    model.time
                };
                let status = (a.fmi2DoStep)(c, point, h, 1);
                if ok {
                    model.step(h);
                }
                let status = if status == WARNING { OK } else { status };
                (status, Some(ok))
            }
            Op::SetReal { which, valid } => {
                let (reference, between_steps, good, bad) =
                    REALS[usize::from(*which) % REALS.len()];
                let value = if *valid { good } else { bad };
                let settable = match model.state {
                    State::Instantiated | State::Initialization => true,
                    State::StepComplete => between_steps,
                    State::Terminated => false,
                };
                let ok = settable && *valid;
                let status = fmu.set_real(reference, value);
                if ok {
                    *model.slot(reference) = value;
                    let suspension = model.suspension;
                    if let Some(run) = model.run.as_mut() {
                        run.set_suspension(suspension);
                    }
                }
                (status, Some(ok))
            }
            Op::SetSource { source } => {
                let source = i32::from(*source);
                let ok = matches!(model.state, State::Instantiated | State::Initialization)
                    && (1..=4).contains(&source);
                let status = fmu.set_integer(vr::ROAD_SOURCE, source);
                if ok {
                    model.road_source = source;
                }
                (status, Some(ok))
            }
            Op::SetContact { contact } => {
                let contact = i32::from(*contact);
                let ok = matches!(model.state, State::Instantiated | State::Initialization)
                    && (1..=2).contains(&contact);
                let status = fmu.set_integer(vr::TIRE_CONTACT, contact);
                if ok {
                    model.suspension.unilateral_tire = contact == 1;
                }
                (status, Some(ok))
            }
            Op::Get => {
                let (status, z1) = fmu.real(vr::Z1);
                if status == OK && model.tracking {
                    if let (Some(run), State::StepComplete | State::Terminated) =
                        (&model.run, model.state)
                    {
                        let plain = run.outputs(model.zg);
                        assert_eq!(
                            z1.to_bits(),
                            plain.z1.to_bits(),
                            "{what}: z1 differs from a plain run"
                        );
                        let (_, load) = fmu.real(vr::TIRE_DYNAMIC_LOAD);
                        assert_eq!(
                            load.to_bits(),
                            plain.tire_dynamic_load.to_bits(),
                            "{what}: the tire load differs from a plain run"
                        );
                    }
                }
                // After wild settings the outputs may be refused (values that pass their own
                // checks but not the checks across values, made when outputs are computed).
                (
                    status,
                    (model.tracking || !model.readable()).then_some(model.readable()),
                )
            }
            Op::SaveStepRestoreStep { h } => {
                let h = STEPS[usize::from(*h) % 3];
                let mut state: *mut c_void = std::ptr::null_mut();
                let status = (a.fmi2GetFMUstate)(c, &mut state);
                check_status(&fmu, &what, status, errors);
                if status == OK && model.state == State::StepComplete && model.fits(h) {
                    let time = fmu_time(&fmu);
                    let first = (a.fmi2DoStep)(c, time, h, 1);
                    let after_first = observe(&fmu);
                    assert_eq!((a.fmi2SetFMUstate)(c, state), OK, "{what}");
                    assert_eq!(observe(&fmu), before, "{what}: the restore differs");
                    let second = (a.fmi2DoStep)(c, time, h, 1);
                    assert_eq!(first, second, "{what}: the repeated step's status differs");
                    assert_eq!(
                        observe(&fmu),
                        after_first,
                        "{what}: a restored state stepped differently"
                    );
                    if first == OK || first == WARNING {
                        model.step(h);
                    }
                }
                if !state.is_null() {
                    assert_eq!((a.fmi2FreeFMUstate)(c, &mut state), OK, "{what}");
                }
                (status, Some(true))
            }
            Op::SerializeRoundTrip => {
                let mut state: *mut c_void = std::ptr::null_mut();
                let status = (a.fmi2GetFMUstate)(c, &mut state);
                if status == OK {
                    let bytes = serialize(&fmu, state);
                    let mut decoded: *mut c_void = std::ptr::null_mut();
                    assert_eq!(
                        (a.fmi2DeSerializeFMUstate)(
                            c,
                            bytes.as_ptr() as *const c_char,
                            bytes.len(),
                            &mut decoded
                        ),
                        OK,
                        "{what}: {}",
                        fmu.last_error()
                    );
                    assert!(serialize(&fmu, decoded) == bytes, "{what}: not canonical");
                    assert_eq!((a.fmi2SetFMUstate)(c, decoded), OK, "{what}");
                    assert_eq!(
                        observe(&fmu),
                        before,
                        "{what}: the round trip changed values"
                    );
                    assert_eq!((a.fmi2FreeFMUstate)(c, &mut decoded), OK);
                    assert_eq!((a.fmi2FreeFMUstate)(c, &mut state), OK);
                }
                (status, Some(true))
            }
            Op::NullValue => {
                let reference = vr::KS;
                (
                    (a.fmi2GetReal)(c, &reference, 1, std::ptr::null_mut()),
                    Some(false),
                )
            }
            Op::WildSetReal { references, value } => {
                let references: Vec<c_uint> = references.iter().take(8).map(|r| r.get()).collect();
                let values = vec![value.value(); references.len()];
                let status =
                    (a.fmi2SetReal)(c, references.as_ptr(), references.len(), values.as_ptr());
                if status != ERROR && !references.is_empty() {
                    model.tracking = false;
                }
                (status, None)
            }
            Op::WildSetInteger { reference, value } => {
                let status = fmu.set_integer(reference.get(), *value);
                if status != ERROR {
                    model.tracking = false;
                    if reference.get() == vr::ROAD_SOURCE {
                        model.road_source = *value;
                    }
                }
                (status, None)
            }
            Op::WildSetBoolean { reference, value } => {
                let reference = reference.get();
                let status = (a.fmi2SetBoolean)(c, &reference, 1, value);
                if status != ERROR {
                    model.tracking = false;
                }
                (status, None)
            }
            Op::WildGet { references, kind } => {
                let references: Vec<c_uint> = references.iter().take(8).map(|r| r.get()).collect();
                let n = references.len();
                let p = references.as_ptr();
                let status = match kind % 4 {
                    0 => (a.fmi2GetReal)(c, p, n, vec![0.0; n].as_mut_ptr()),
                    1 => (a.fmi2GetInteger)(c, p, n, vec![0; n].as_mut_ptr()),
                    2 => (a.fmi2GetBoolean)(c, p, n, vec![0; n].as_mut_ptr()),
                    _ => (a.fmi2GetString)(c, p, n, vec![std::ptr::null(); n].as_mut_ptr()),
                };
                (status, None)
            }
            Op::WildStep { h } => {
                let h = h.value();
                // Within the work bound: any value up to MAX_STEP_S, and every refused kind.
                let h = if h.is_finite() && h > MAX_STEP_S {
                    MAX_STEP_S
                } else {
                    h
                };
                let time = fmu_time(&fmu);
                let point = if time.is_finite() { time } else { model.time };
                let status = (a.fmi2DoStep)(c, point, h, 1);
                if status == OK || status == WARNING {
                    if h.is_finite() && h > 0.0 && model.fits(h) && model.tracking {
                        model.step(h);
                    } else {
                        model.tracking = false;
                        model.time = point + h;
                    }
                }
                (status, None)
            }
            Op::WildInputDerivative {
                reference,
                order,
                value,
            } => {
                let reference = reference.get();
                let value = value.value();
                let status = (a.fmi2SetRealInputDerivatives)(c, &reference, 1, order, &value);
                if status != ERROR {
                    model.tracking = false;
                }
                (status, None)
            }
            Op::WildOutputDerivative { reference, order } => {
                let reference = reference.get();
                let mut value = 0.0;
                let status = (a.fmi2GetRealOutputDerivatives)(c, &reference, 1, order, &mut value);
                (status, None)
            }
            Op::WildDirectional {
                unknown,
                known,
                seed,
            } => {
                let (unknown, known, seed) = (unknown.get(), known.get(), seed.value());
                let mut value = 0.0;
                let status =
                    (a.fmi2GetDirectionalDerivative)(c, &unknown, 1, &known, 1, &seed, &mut value);
                (status, None)
            }
            Op::WildStatus { kind } => {
                let mut real = 0.0;
                let mut integer = 0;
                let mut string: *const c_char = std::ptr::null();
                let statuses = [
                    (a.fmi2GetStatus)(c, *kind, &mut integer),
                    (a.fmi2GetRealStatus)(c, *kind, &mut real),
                    (a.fmi2GetIntegerStatus)(c, *kind, &mut integer),
                    (a.fmi2GetBooleanStatus)(c, *kind, &mut integer),
                    (a.fmi2GetStringStatus)(c, *kind, &mut string),
                ];
                let status = statuses.iter().copied().max().unwrap_or(OK);
                (status, None)
            }
            Op::WildLogging { on, category } => {
                let names = [
                    c"logStatusError",
                    c"logStatusWarning",
                    c"logAll",
                    c"noSuchCategory",
                ];
                let name: *const c_char = names[usize::from(*category) % names.len()].as_ptr();
                let status = (a.fmi2SetDebugLogging)(c, c_int::from(*on), 1, &name);
                (status, None)
            }
            Op::CancelStep => ((a.fmi2CancelStep)(c), None),
        };
        check_status(&fmu, &what, status, errors);
        match expected {
            Some(true) => assert!(
                status == OK || status == WARNING,
                "{what}: refused: {}",
                fmu.last_error()
            ),
            Some(false) => assert_eq!(status, ERROR, "{what}: should be refused"),
            None => {}
        }
        if status == ERROR {
            if let Some(before) = before {
                assert_eq!(
                    observe(&fmu),
                    Some(before),
                    "{what}: a refused call changed something"
                );
            }
        }
    }
}

/// Tokens a mutation of the contract splices in: attribute values and markup that the
/// checker must judge.
const CONTRACT_TOKENS: [&str; 31] = [
    "\"",
    "<",
    ">",
    "/>",
    "</ScalarVariable>",
    "causality=\"output\"",
    "causality=\"input\"",
    "causality=\"parameter\"",
    "variability=\"constant\"",
    "variability=\"continuous\"",
    "initial=\"calculated\"",
    "start=\"1\"",
    "start=\"x\"",
    "index=\"0\"",
    "index=\"1\"",
    "index=\"999\"",
    "dependencies=\"1 2\"",
    "valueReference=\"0\"",
    "valueReference=\"4294967296\"",
    "<Integer/>",
    "<Enumeration/>",
    "<Unknown index=\"2\"/>",
    "&amp;",
    "&bogus;",
    "quantity=\"state\"",
    "quantity=\"x\"",
    "dependsOn=\"zg speed\"",
    "dependsOn=\"nonesuch\"",
    "initiallyDependsOn=\"m1 m1\"",
    "field=\"zg_m\"",
    "<ModelStructure/>",
];

/// The independent check of an accepted contract: rules stated again, apart from the checker.
fn assert_valid(text: &str) {
    let contract = quartercar_contract::parse(text).expect("accepted, so it parses");
    let n = contract.variables.len();
    let mut names = std::collections::HashSet::new();
    let mut references = std::collections::HashSet::new();
    for v in &contract.variables {
        assert!(
            names.insert(&v.name),
            "accepted a duplicate name {}",
            v.name
        );
        assert!(
            references.insert(v.value_reference),
            "accepted a duplicate value reference {}",
            v.value_reference
        );
        if matches!(v.causality.as_str(), "parameter" | "input") {
            assert!(v.start.is_some(), "accepted {} without a start", v.name);
        }
        if let Some(start) = &v.start {
            if v.value_type == "Real" {
                assert!(start.parse::<f64>().is_ok(), "accepted Real start {start}");
            }
            if v.value_type == "Integer" {
                assert!(
                    start.parse::<i32>().is_ok(),
                    "accepted Integer start {start}"
                );
            }
        }
        assert!(
            matches!(
                v.value_type.as_str(),
                "Real" | "Integer" | "Boolean" | "String"
            ),
            "accepted type {:?}",
            v.value_type
        );
    }
    let outputs: Vec<usize> = contract.outputs.iter().map(|u| u.index).collect();
    let declared: Vec<usize> = contract
        .variables
        .iter()
        .filter(|v| v.causality == "output")
        .map(|v| v.index)
        .collect();
    assert_eq!(
        outputs, declared,
        "accepted Outputs that are not exactly the outputs"
    );
    for u in contract.outputs.iter().chain(&contract.initial_unknowns) {
        assert!((1..=n).contains(&u.index), "accepted index {}", u.index);
        for d in u.dependencies.iter().flatten() {
            assert!((1..=n).contains(d), "accepted dependency {d}");
        }
    }
    assert_eq!(contract.model_identifier.as_deref(), Some("QuarterCar"));
}

/// Target 3: the contract checker of `build.rs` on arbitrary text (first byte 0) or on the
/// real contract with edits (splices of the tokens above, removals, duplications). It must
/// refuse with a message or accept a valid contract; it never panics.
pub fn contract_checker(data: &[u8]) {
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let text = if mode % 2 == 0 {
        String::from_utf8_lossy(rest).into_owned()
    } else {
        let mut text = REAL_CONTRACT.to_string();
        let mut u = Unstructured::new(rest);
        let edits: Vec<(u16, u16, u8)> = u.arbitrary().unwrap_or_default();
        for &(at, length, token) in edits.iter().take(16) {
            let at = floor_boundary(&text, usize::from(at) * text.len() / 65536);
            let end = floor_boundary(&text, (at + usize::from(length % 256)).min(text.len()));
            let replacement = match token % 3 {
                0 => CONTRACT_TOKENS[usize::from(token / 3) % CONTRACT_TOKENS.len()].to_string(),
                1 => String::new(),
                _ => text[at..end].repeat(2),
            };
            text.replace_range(at..end, &replacement);
        }
        text
    };
    match quartercar_contract::parse(&text)
        .and_then(|c| quartercar_contract::check(&c, "QuarterCar"))
    {
        Ok(()) => assert_valid(&text),
        Err(message) => assert!(!message.trim().is_empty(), "refused without a message"),
    }
}

fn floor_boundary(text: &str, mut at: usize) -> usize {
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    at
}

/// The contract as in the repository (the GUID placeholder is part of it).
pub const REAL_CONTRACT: &str = include_str!("../../modelDescription/QuarterCar.xml");

/// `build.rs`'s parser and checker, compiled here as they are there.
#[path = "../../build/contract.rs"]
#[allow(dead_code, unreachable_pub)]
pub mod quartercar_contract;

/// One call on a VehicleBody, with any value reference and value from the input.
#[derive(Debug, Clone, Arbitrary)]
enum BodyOp {
    Setup,
    Enter,
    Exit,
    Terminate,
    Reset,
    Step {
        h: u8,
        tiny: bool,
    },
    SetReal {
        reference: u8,
        any: Option<u32>,
        value: Real,
    },
    SetInteger {
        reference: u32,
        value: i32,
    },
    Derivative {
        corner: u8,
        order: i8,
        value: Real,
    },
    GetReal {
        reference: u8,
        any: Option<u32>,
    },
    OutputDerivative {
        reference: u8,
        order: i8,
    },
    Directional {
        unknown: u8,
        known: u8,
        seed: Real,
    },
    SaveStepRestore {
        h: u8,
    },
    SerializeRoundTrip,
}

/// A value reference of VehicleBody's contract (or any number).
fn body_reference(index: u8, any: Option<u32>) -> u32 {
    any.unwrap_or_else(|| {
        let variables = vehicle_body::VARIABLES;
        variables[usize::from(index) % variables.len()].value_reference
    })
}

/// Target 4: up to 200 calls of a VehicleBody in any order with any value references and
/// values. Every call answers with a status (never fmi2Fatal); a refusal logs a message and
/// changes no readable Real; a saved state steps again bit-identically after a restore; a
/// serialized state decodes to a state that serializes to the same bytes.
pub fn body_calls(data: &[u8]) {
    let mut u = Unstructured::new(data);
    let ops: Vec<BodyOp> = match u.arbitrary() {
        Ok(ops) => ops,
        Err(_) => return,
    };
    let a = api();
    let fmu = Fmu::of(vehicle_body::GUID);
    let c = fmu.component;
    let model = &vehicle_body::CONTRACT;
    let mut time = 0.0;
    for (index, op) in ops.iter().take(200).enumerate() {
        let before = observe_of(&fmu, model);
        let errors = fmu.error_count();
        let what = format!("op {index} {op:?}");
        let status = match *op {
            BodyOp::Setup => (a.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
            BodyOp::Enter => (a.fmi2EnterInitializationMode)(c),
            BodyOp::Exit => (a.fmi2ExitInitializationMode)(c),
            BodyOp::Terminate => (a.fmi2Terminate)(c),
            BodyOp::Reset => {
                time = 0.0;
                (a.fmi2Reset)(c)
            }
            BodyOp::Step { h, tiny } => {
                let h = if tiny {
                    1e-9 * f64::from(h)
                } else {
                    MAX_STEP_S * f64::from(h) / 255.0
                };
                let status = (a.fmi2DoStep)(c, time, h, 1);
                if status == OK {
                    time += h;
                }
                status
            }
            BodyOp::SetReal {
                reference,
                any,
                value,
            } => {
                let (reference, value) = (body_reference(reference, any), value.value());
                (a.fmi2SetReal)(c, &reference, 1, &value)
            }
            BodyOp::SetInteger { reference, value } => (a.fmi2SetInteger)(c, &reference, 1, &value),
            BodyOp::Derivative {
                corner,
                order,
                value,
            } => {
                let reference = 20 + u32::from(corner % 6);
                let (order, value) = (c_int::from(order), value.value());
                (a.fmi2SetRealInputDerivatives)(c, &reference, 1, &order, &value)
            }
            BodyOp::GetReal { reference, any } => {
                let reference = body_reference(reference, any);
                let mut value = 0.0;
                let status = (a.fmi2GetReal)(c, &reference, 1, &mut value);
                assert!(
                    status != OK || value.is_finite(),
                    "{what}: {value} reported"
                );
                status
            }
            BodyOp::OutputDerivative { reference, order } => {
                let reference = body_reference(reference, None);
                let (order, mut value) = (c_int::from(order), 0.0);
                let status = (a.fmi2GetRealOutputDerivatives)(c, &reference, 1, &order, &mut value);
                assert!(status != OK || !value.is_nan(), "{what}: NaN reported");
                status
            }
            BodyOp::Directional {
                unknown,
                known,
                seed,
            } => {
                let (unknown, known) = (body_reference(unknown, None), body_reference(known, None));
                let (seed, mut out) = (seed.value(), 0.0);
                (a.fmi2GetDirectionalDerivative)(c, &unknown, 1, &known, 1, &seed, &mut out)
            }
            BodyOp::SaveStepRestore { h } => {
                let mut state: *mut c_void = std::ptr::null_mut();
                let status = (a.fmi2GetFMUstate)(c, &mut state);
                if status == OK {
                    let h = 0.001 * f64::from(h.max(1));
                    let first = (a.fmi2DoStep)(c, time, h, 1);
                    let after = observe_of(&fmu, model);
                    assert_eq!((a.fmi2SetFMUstate)(c, state), OK, "{what}: restore");
                    let again = (a.fmi2DoStep)(c, time, h, 1);
                    assert_eq!(first, again, "{what}: the repeated step's status");
                    assert_eq!(
                        observe_of(&fmu, model),
                        after,
                        "{what}: a restored state stepped otherwise"
                    );
                    assert_eq!((a.fmi2SetFMUstate)(c, state), OK, "{what}: restore");
                    assert_eq!((a.fmi2FreeFMUstate)(c, &mut state), OK);
                }
                status
            }
            BodyOp::SerializeRoundTrip => serialize_round_trip(&fmu, &what),
        };
        check_status(&fmu, &what, status, errors);
        if status == ERROR && !matches!(op, BodyOp::Step { .. } | BodyOp::Reset) {
            assert_eq!(
                observe_of(&fmu, model),
                before,
                "{what}: a refused call changed a Real"
            );
        }
    }
}

/// Saves the instance's state, serializes it and reads the bytes back: its own bytes are
/// accepted and serialize to the same bytes. Returns fmi2GetFMUstate's status.
fn serialize_round_trip(fmu: &Fmu, what: &str) -> Status {
    let (a, c) = (api(), fmu.component);
    let mut state: *mut c_void = std::ptr::null_mut();
    let status = (a.fmi2GetFMUstate)(c, &mut state);
    if status == OK {
        let bytes = serialize(fmu, state);
        let mut decoded: *mut c_void = std::ptr::null_mut();
        let status = (a.fmi2DeSerializeFMUstate)(
            c,
            bytes.as_ptr() as *const c_char,
            bytes.len(),
            &mut decoded,
        );
        assert_eq!(
            status,
            OK,
            "{what}: its own bytes refused: {}",
            fmu.last_error()
        );
        assert_eq!(
            serialize(fmu, decoded),
            bytes,
            "{what}: the round trip changed the bytes"
        );
        assert_eq!((a.fmi2FreeFMUstate)(c, &mut decoded), OK);
        assert_eq!((a.fmi2FreeFMUstate)(c, &mut state), OK);
    }
    status
}

/// One Model Exchange call, for [`model_exchange_calls`].
#[derive(Debug, Clone, Arbitrary)]
enum ExchangeOp {
    Setup,
    Enter,
    Exit,
    Terminate,
    Reset,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime {
        forward: u8,
        back: bool,
    },
    SetState {
        which: u8,
        value: Real,
    },
    SetReal {
        reference: Reference,
        value: Real,
    },
    SetInteger {
        reference: Reference,
        value: i32,
    },
    GetStates {
        length: u8,
    },
    GetDerivatives {
        length: u8,
    },
    GetIndicators {
        length: u8,
    },
    GetReal {
        reference: Reference,
    },
    Directional {
        unknown: Reference,
        known: Reference,
        seed: Real,
    },
    DoStep,
    SaveRestore,
    SerializeRoundTrip,
}

/// The continuous states of an instance (`None` where the state does not allow reading them).
fn continuous_states_of(fmu: &Fmu) -> Option<Vec<u64>> {
    let mut x = [0.0; 15];
    let status = (api().fmi2GetContinuousStates)(fmu.component, x.as_mut_ptr(), x.len());
    (status == OK).then(|| x.iter().map(|v| v.to_bits()).collect())
}

/// Target 5: up to 200 Model Exchange calls of a QuarterCar in any order with any values and
/// lengths. Every call answers with a status (never fmi2Fatal); a refusal logs a message and
/// changes neither a readable Real nor a continuous state; a value reported is finite; a saved
/// state restores the states and derivatives bit for bit; a serialized state decodes to a
/// state that serializes to the same bytes.
pub fn model_exchange_calls(data: &[u8]) {
    let mut u = Unstructured::new(data);
    let ops: Vec<ExchangeOp> = match u.arbitrary() {
        Ok(ops) => ops,
        Err(_) => return,
    };
    let a = api();
    let fmu = Fmu::model_exchange();
    let c = fmu.component;
    let mut time = 0.0f64;
    let derivatives_of = |fmu: &Fmu| -> (Status, Vec<u64>) {
        let mut dx = [0.0; 15];
        let status = (api().fmi2GetDerivatives)(fmu.component, dx.as_mut_ptr(), dx.len());
        (status, dx.iter().map(|v| v.to_bits()).collect())
    };
    for (index, op) in ops.iter().take(200).enumerate() {
        let before = (observe(&fmu), continuous_states_of(&fmu));
        let errors = fmu.error_count();
        let what = format!("op {index} {op:?}");
        let finite = |status: Status, values: &[f64]| {
            assert!(
                status != OK || values.iter().all(|v| v.is_finite()),
                "{what}: {values:?} reported"
            );
        };
        // An array getter asked for `length % 17` values (any length, right or wrong): what it
        // reports must be finite.
        let read = |get: extern "C" fn(Component, *mut f64, usize) -> Status, length: u8| {
            let mut values = [0.0; 16];
            let n = usize::from(length % 17);
            let status = get(c, values.as_mut_ptr(), n);
            finite(status, &values[..n]);
            status
        };
        let status = match *op {
            ExchangeOp::Setup => (a.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
            ExchangeOp::Enter => (a.fmi2EnterInitializationMode)(c),
            ExchangeOp::Exit => (a.fmi2ExitInitializationMode)(c),
            ExchangeOp::Terminate => (a.fmi2Terminate)(c),
            ExchangeOp::Reset => {
                time = 0.0;
                (a.fmi2Reset)(c)
            }
            ExchangeOp::EnterEventMode => (a.fmi2EnterEventMode)(c),
            ExchangeOp::NewDiscreteStates => {
                let mut info = EventInfo::default();
                let status = (a.fmi2NewDiscreteStates)(c, &mut info);
                assert!(
                    status > WARNING
                        || info.next_event_time_defined == 0
                        || info.next_event_time >= time,
                    "{what}: the next event {} is before the time {time}",
                    info.next_event_time
                );
                status
            }
            ExchangeOp::EnterContinuousTimeMode => (a.fmi2EnterContinuousTimeMode)(c),
            ExchangeOp::CompletedIntegratorStep => {
                let (mut enter, mut stop) = (0, 0);
                (a.fmi2CompletedIntegratorStep)(c, 1, &mut enter, &mut stop)
            }
            ExchangeOp::SetTime { forward, back } => {
                let to = time + if back { -1e-3 } else { 1e-3 } * f64::from(forward);
                let status = (a.fmi2SetTime)(c, to);
                if status == OK {
                    time = to;
                }
                status
            }
            ExchangeOp::SetState { which, value } => {
                let mut x = [0.0; 15];
                (a.fmi2GetContinuousStates)(c, x.as_mut_ptr(), x.len());
                x[usize::from(which) % x.len()] = value.value();
                (a.fmi2SetContinuousStates)(c, x.as_ptr(), x.len())
            }
            ExchangeOp::SetReal { reference, value } => {
                let (reference, value) = (reference.get(), value.value());
                (a.fmi2SetReal)(c, &reference, 1, &value)
            }
            ExchangeOp::SetInteger { reference, value } => {
                let reference = reference.get();
                (a.fmi2SetInteger)(c, &reference, 1, &value)
            }
            ExchangeOp::GetStates { length } => read(a.fmi2GetContinuousStates, length),
            ExchangeOp::GetDerivatives { length } => read(a.fmi2GetDerivatives, length),
            ExchangeOp::GetIndicators { length } => read(a.fmi2GetEventIndicators, length),
            ExchangeOp::GetReal { reference } => {
                let reference = reference.get();
                let mut value = 0.0;
                let status = (a.fmi2GetReal)(c, &reference, 1, &mut value);
                finite(status, &[value]);
                status
            }
            ExchangeOp::Directional {
                unknown,
                known,
                seed,
            } => {
                let (unknown, known) = (unknown.get(), known.get());
                let (seed, mut out) = (seed.value(), 0.0);
                (a.fmi2GetDirectionalDerivative)(c, &unknown, 1, &known, 1, &seed, &mut out)
            }
            ExchangeOp::DoStep => (a.fmi2DoStep)(c, time, 0.001, 1),
            ExchangeOp::SaveRestore => {
                let mut state: *mut c_void = std::ptr::null_mut();
                let status = (a.fmi2GetFMUstate)(c, &mut state);
                if status == OK {
                    let saved = (continuous_states_of(&fmu), derivatives_of(&fmu));
                    let mut x = [0.0; 15];
                    if (a.fmi2GetContinuousStates)(c, x.as_mut_ptr(), x.len()) == OK {
                        x[0] += 1.0;
                        (a.fmi2SetContinuousStates)(c, x.as_ptr(), x.len());
                    }
                    assert_eq!((a.fmi2SetFMUstate)(c, state), OK, "{what}: restore");
                    assert_eq!(
                        (continuous_states_of(&fmu), derivatives_of(&fmu)),
                        saved,
                        "{what}: the restored state differs"
                    );
                    assert_eq!((a.fmi2FreeFMUstate)(c, &mut state), OK);
                }
                status
            }
            ExchangeOp::SerializeRoundTrip => serialize_round_trip(&fmu, &what),
        };
        check_status(&fmu, &what, status, errors);
        if status == ERROR && !matches!(op, ExchangeOp::Reset) {
            assert_eq!(
                (observe(&fmu), continuous_states_of(&fmu)),
                before,
                "{what}: a refused call changed a Real or a state"
            );
        }
    }
}
