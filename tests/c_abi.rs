//! The C ABI as an importer calls it: the built `libquartercar.so` is loaded with `dlopen`
//! and driven through its `fmi2*` symbols, legal and illegal call sequences, NULL pointers and
//! bad values included. Every refusal must return `fmi2Error` and log a message naming what
//! was refused; nothing may crash.

use quartercar::contract::{self, vr};
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::sync::Mutex;

const OK: c_int = 0;
const DISCARD: c_int = 2;
const ERROR: c_int = 3;

type Component = *mut c_void;

#[repr(C)]
struct Callbacks {
    logger: *const c_void,
    allocate: *const c_void,
    free: *const c_void,
    step_finished: *const c_void,
    environment: *mut c_void,
}

/// One logged message.
#[derive(Debug, Clone)]
struct Message {
    status: c_int,
    category: String,
    text: String,
}

/// Where the logger puts messages: the component environment points to one of these.
struct Log(Mutex<Vec<Message>>);

// The logger is variadic in C; a non-variadic callee is what ctypes-based importers install too.
extern "C" fn logger(
    environment: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let log = unsafe { &*(environment as *const Log) };
    let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    log.0.lock().unwrap().push(Message {
        status,
        category: text(category),
        text: text(message),
    });
}

macro_rules! symbols {
    ($($name:ident : $ty:ty),* $(,)?) => {
        #[allow(non_snake_case, dead_code)]
        struct Api { $($name: $ty,)* }
        impl Api {
            fn load(handle: *mut c_void) -> Api {
                Api { $($name: unsafe {
                    let name = CString::new(stringify!($name)).unwrap();
                    let pointer = libc::dlsym(handle, name.as_ptr());
                    assert!(!pointer.is_null(), "symbol {} is not exported", stringify!($name));
                    std::mem::transmute::<*mut c_void, $ty>(pointer)
                },)* }
            }
        }
        const SYMBOL_COUNT: usize = [$(stringify!($name)),*].len();
    };
}

type Status = c_int;
symbols! {
    fmi2GetTypesPlatform: extern "C" fn() -> *const c_char,
    fmi2GetVersion: extern "C" fn() -> *const c_char,
    fmi2SetDebugLogging: extern "C" fn(Component, c_int, usize, *const *const c_char) -> Status,
    fmi2Instantiate: extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const Callbacks, c_int, c_int) -> Component,
    fmi2FreeInstance: extern "C" fn(Component),
    fmi2SetupExperiment: extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status,
    fmi2EnterInitializationMode: extern "C" fn(Component) -> Status,
    fmi2ExitInitializationMode: extern "C" fn(Component) -> Status,
    fmi2Terminate: extern "C" fn(Component) -> Status,
    fmi2Reset: extern "C" fn(Component) -> Status,
    fmi2GetReal: extern "C" fn(Component, *const c_uint, usize, *mut f64) -> Status,
    fmi2GetInteger: extern "C" fn(Component, *const c_uint, usize, *mut c_int) -> Status,
    fmi2GetBoolean: extern "C" fn(Component, *const c_uint, usize, *mut c_int) -> Status,
    fmi2GetString: extern "C" fn(Component, *const c_uint, usize, *mut *const c_char) -> Status,
    fmi2SetReal: extern "C" fn(Component, *const c_uint, usize, *const f64) -> Status,
    fmi2SetInteger: extern "C" fn(Component, *const c_uint, usize, *const c_int) -> Status,
    fmi2SetBoolean: extern "C" fn(Component, *const c_uint, usize, *const c_int) -> Status,
    fmi2SetString: extern "C" fn(Component, *const c_uint, usize, *const *const c_char) -> Status,
    fmi2GetFMUstate: extern "C" fn(Component, *mut *mut c_void) -> Status,
    fmi2SetFMUstate: extern "C" fn(Component, *mut c_void) -> Status,
    fmi2FreeFMUstate: extern "C" fn(Component, *mut *mut c_void) -> Status,
    fmi2SerializedFMUstateSize: extern "C" fn(Component, *mut c_void, *mut usize) -> Status,
    fmi2SerializeFMUstate: extern "C" fn(Component, *mut c_void, *mut c_char, usize) -> Status,
    fmi2DeSerializeFMUstate: extern "C" fn(Component, *const c_char, usize, *mut *mut c_void) -> Status,
    fmi2GetDirectionalDerivative: extern "C" fn(Component, *const c_uint, usize, *const c_uint, usize, *const f64, *mut f64) -> Status,
    fmi2SetRealInputDerivatives: extern "C" fn(Component, *const c_uint, usize, *const c_int, *const f64) -> Status,
    fmi2GetRealOutputDerivatives: extern "C" fn(Component, *const c_uint, usize, *const c_int, *mut f64) -> Status,
    fmi2DoStep: extern "C" fn(Component, f64, f64, c_int) -> Status,
    fmi2CancelStep: extern "C" fn(Component) -> Status,
    fmi2GetStatus: extern "C" fn(Component, c_int, *mut c_int) -> Status,
    fmi2GetRealStatus: extern "C" fn(Component, c_int, *mut f64) -> Status,
    fmi2GetIntegerStatus: extern "C" fn(Component, c_int, *mut c_int) -> Status,
    fmi2GetBooleanStatus: extern "C" fn(Component, c_int, *mut c_int) -> Status,
    fmi2GetStringStatus: extern "C" fn(Component, c_int, *mut *const c_char) -> Status,
}

fn library_path() -> std::path::PathBuf {
    if let Ok(path) = std::env::var("QUARTERCAR_LIBRARY") {
        return path.into();
    }
    // target/<profile>/deps/c_abi-… → target/<profile>/libquartercar.so
    let exe = std::env::current_exe().unwrap();
    exe.parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("libquartercar.so")
}

fn api() -> &'static Api {
    static API: std::sync::OnceLock<Api> = std::sync::OnceLock::new();
    API.get_or_init(|| {
        let path = CString::new(library_path().to_str().unwrap()).unwrap();
        let handle = unsafe { libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        assert!(!handle.is_null(), "cannot dlopen {:?}", library_path());
        Api::load(handle)
    })
}

/// One instance with its own log.
struct Fmu {
    component: Component,
    log: Box<Log>,
    _callbacks: Box<Callbacks>,
}

impl Fmu {
    fn try_new(
        name: &str,
        guid: &str,
        fmu_type: c_int,
        logging_on: bool,
    ) -> (Component, Box<Log>, Box<Callbacks>) {
        let log = Box::new(Log(Mutex::new(Vec::new())));
        let callbacks = Box::new(Callbacks {
            logger: logger as *const c_void,
            allocate: std::ptr::null(),
            free: std::ptr::null(),
            step_finished: std::ptr::null(),
            environment: &*log as *const Log as *mut c_void,
        });
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        let resources = c"file:///tmp/Quarter%20Car/resources";
        let component = (api().fmi2Instantiate)(
            name.as_ptr(),
            fmu_type,
            guid.as_ptr(),
            resources.as_ptr(),
            &*callbacks,
            0,
            c_int::from(logging_on),
        );
        (component, log, callbacks)
    }

    fn new() -> Fmu {
        let (component, log, callbacks) = Fmu::try_new("car", contract::GUID, 1, false);
        assert!(
            !component.is_null(),
            "{:?} refused this build's GUID: the library is stale, run ./scripts/build-fmu first ({:?})",
            library_path(),
            log.0.lock().unwrap()
        );
        Fmu {
            component,
            log,
            _callbacks: callbacks,
        }
    }

    fn messages(&self) -> Vec<Message> {
        self.log.0.lock().unwrap().clone()
    }

    fn take_messages(&self) -> Vec<Message> {
        std::mem::take(&mut *self.log.0.lock().unwrap())
    }

    fn last_error(&self) -> String {
        self.messages()
            .iter()
            .rev()
            .find(|m| m.status >= ERROR)
            .map(|m| m.text.clone())
            .unwrap_or_default()
    }

    fn set_real(&self, reference: u32, value: f64) -> Status {
        (api().fmi2SetReal)(self.component, &reference, 1, &value)
    }

    fn set_integer(&self, reference: u32, value: i32) -> Status {
        (api().fmi2SetInteger)(self.component, &reference, 1, &value)
    }

    fn real(&self, reference: u32) -> (Status, f64) {
        let mut value = f64::NAN;
        let status = (api().fmi2GetReal)(self.component, &reference, 1, &mut value);
        (status, value)
    }

    fn get(&self, reference: u32) -> f64 {
        let (status, value) = self.real(reference);
        assert_eq!(status, OK, "{}", self.last_error());
        value
    }

    fn initialize(&self, stop: Option<f64>) {
        let a = api();
        assert_eq!(
            (a.fmi2SetupExperiment)(
                self.component,
                0,
                0.0,
                0.0,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0)
            ),
            OK
        );
        assert_eq!((a.fmi2EnterInitializationMode)(self.component), OK);
        assert_eq!(
            (a.fmi2ExitInitializationMode)(self.component),
            OK,
            "{}",
            self.last_error()
        );
    }

    /// Asserts the last call was refused with fmi2Error and a message containing `needles`.
    fn assert_refused(&self, status: Status, needles: &[&str]) {
        assert_eq!(status, ERROR, "expected fmi2Error");
        let message = self.last_error();
        for needle in needles {
            assert!(
                message.contains(needle),
                "message {message:?} lacks {needle:?}"
            );
        }
        assert!(
            !message.contains('%'),
            "message contains a percent sign: {message:?}"
        );
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        (api().fmi2FreeInstance)(self.component);
    }
}

#[test]
fn exports_all_34_functions() {
    assert_eq!(SYMBOL_COUNT, 34);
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
    let (c, log, _cb) = Fmu::try_new("x", contract::GUID, 0, false);
    assert!(c.is_null());
    assert!(log
        .0
        .lock()
        .unwrap()
        .iter()
        .any(|m| m.text.contains("fmuType = 0")));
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
    let cases: [(u32, f64, &[&str]); 9] = [
        (vr::M1, f64::NAN, &["m1", "NaN"]),
        (vr::M2, -435.0, &["m2", "-435"]),
        (vr::KW, 0.0, &["kw", "0"]),
        (vr::KS, f64::INFINITY, &["ks", "inf"]),
        (vr::C, -1.0, &["c = -1"]),
        (vr::ROAD_N1, 0.0005, &["road.n1", "0.0005"]),
        (vr::ROAD_DX, 0.0, &["road.dx"]),
        (vr::SPEED, -3.0, &["speed", "-3"]),
        (vr::ZG, f64::NAN, &["zg", "NaN"]),
    ];
    assert_eq!((api().fmi2EnterInitializationMode)(fmu.component), OK);
    for (reference, value, needles) in cases {
        let before = fmu.get(reference);
        fmu.assert_refused(fmu.set_real(reference, value), needles);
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
    fmu.assert_refused(fmu.set_integer(vr::ROAD_SOURCE, 3), &["roadSource", "3"]);
    fmu.assert_refused(fmu.set_integer(vr::ROAD_CLASS, 0), &["road.class", "0"]);
    fmu.assert_refused(fmu.set_real(9999, 1.0), &["unknown value reference 9999"]);
    fmu.assert_refused(
        fmu.set_real(vr::ROAD_SOURCE, 1.0),
        &["roadSource", "Integer"],
    );
    let mut flag = 0;
    fmu.assert_refused(
        (api().fmi2GetBoolean)(fmu.component, &vr::M1, 1, &mut flag),
        &["m1"],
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
