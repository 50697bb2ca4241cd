//! The importer's side of the C ABI for the Rust tests: the built `libquartercar.so` loaded
//! with `dlopen`, its 34 symbols, a logger that keeps every message, and a small instance
//! wrapper.
#![allow(dead_code)]

use quartercar::contract::quarter_car as contract;
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::sync::Mutex;

pub const OK: c_int = 0;
pub const WARNING: c_int = 1;
pub const DISCARD: c_int = 2;
pub const ERROR: c_int = 3;

pub type Component = *mut c_void;

#[repr(C)]
pub struct Callbacks {
    pub logger: *const c_void,
    pub allocate: *const c_void,
    pub free: *const c_void,
    pub step_finished: *const c_void,
    pub environment: *mut c_void,
}

/// One logged message.
#[derive(Debug, Clone)]
pub struct Message {
    pub status: c_int,
    pub category: String,
    pub text: String,
}

/// Where the logger puts messages: the component environment points to one of these.
pub struct Log(pub Mutex<Vec<Message>>);

// The logger is variadic in C; a non-variadic callee is what ctypes-based importers install too.
pub extern "C" fn logger(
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
        pub struct Api { $(pub $name: $ty,)* }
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
        impl Api {
            /// The exports linked into this binary instead of a loaded library: the fuzz
            /// targets call them in-process, so that their coverage and sanitizers see the code.
            #[cfg(fuzzing)]
            fn linked() -> Api {
                use quartercar::fmi2::exports as linked;
                // SAFETY: each export has exactly the C signature named in the table (the
                // loaded library's symbols are transmuted to the same types above).
                Api { $($name: unsafe {
                    std::mem::transmute::<*const (), $ty>(linked::$name as *const ())
                },)* }
            }
        }
        pub const SYMBOL_COUNT: usize = [$(stringify!($name)),*].len();
    };
}

pub type Status = c_int;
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
    fmi2EnterEventMode: extern "C" fn(Component) -> Status,
    fmi2NewDiscreteStates: extern "C" fn(Component, *mut EventInfo) -> Status,
    fmi2EnterContinuousTimeMode: extern "C" fn(Component) -> Status,
    fmi2CompletedIntegratorStep: extern "C" fn(Component, c_int, *mut c_int, *mut c_int) -> Status,
    fmi2SetTime: extern "C" fn(Component, f64) -> Status,
    fmi2SetContinuousStates: extern "C" fn(Component, *const f64, usize) -> Status,
    fmi2GetDerivatives: extern "C" fn(Component, *mut f64, usize) -> Status,
    fmi2GetEventIndicators: extern "C" fn(Component, *mut f64, usize) -> Status,
    fmi2GetContinuousStates: extern "C" fn(Component, *mut f64, usize) -> Status,
    fmi2GetNominalsOfContinuousStates: extern "C" fn(Component, *mut f64, usize) -> Status,
}

/// `fmi2EventInfo`.
pub type EventInfo = quartercar::fmi2::types::fmi2EventInfo;

pub fn library_path() -> std::path::PathBuf {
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

pub fn api() -> &'static Api {
    static API: std::sync::OnceLock<Api> = std::sync::OnceLock::new();
    #[cfg(fuzzing)]
    return API.get_or_init(Api::linked);
    #[allow(unreachable_code)]
    API.get_or_init(|| {
        let path = CString::new(library_path().to_str().unwrap()).unwrap();
        let handle = unsafe { libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        assert!(!handle.is_null(), "cannot dlopen {:?}", library_path());
        Api::load(handle)
    })
}

/// One instance with its own log.
pub struct Fmu {
    pub component: Component,
    pub log: Box<Log>,
    pub _callbacks: Box<Callbacks>,
}

impl Fmu {
    pub fn try_new(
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

    pub fn new() -> Fmu {
        Fmu::of(contract::GUID)
    }

    /// A QuarterCar instance for Model Exchange.
    pub fn model_exchange() -> Fmu {
        let (component, log, callbacks) = Fmu::try_new("me", contract::GUID, 0, false);
        assert!(!component.is_null(), "{:?}", log.0.lock().unwrap());
        Fmu {
            component,
            log,
            _callbacks: callbacks,
        }
    }

    /// An instance of the model whose GUID is `guid` (the library serves QuarterCar and
    /// VehicleBody).
    pub fn of(guid: &str) -> Fmu {
        let (component, log, callbacks) = Fmu::try_new("car", guid, 1, false);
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

    /// How many errors (and worse) the instance has logged.
    pub fn error_count(&self) -> usize {
        self.messages().iter().filter(|m| m.status >= ERROR).count()
    }

    pub fn messages(&self) -> Vec<Message> {
        self.log.0.lock().unwrap().clone()
    }

    pub fn take_messages(&self) -> Vec<Message> {
        std::mem::take(&mut *self.log.0.lock().unwrap())
    }

    pub fn last_error(&self) -> String {
        self.messages()
            .iter()
            .rev()
            .find(|m| m.status >= ERROR)
            .map(|m| m.text.clone())
            .unwrap_or_default()
    }

    pub fn set_real(&self, reference: u32, value: f64) -> Status {
        (api().fmi2SetReal)(self.component, &reference, 1, &value)
    }

    pub fn set_integer(&self, reference: u32, value: i32) -> Status {
        (api().fmi2SetInteger)(self.component, &reference, 1, &value)
    }

    pub fn real(&self, reference: u32) -> (Status, f64) {
        let mut value = f64::NAN;
        let status = (api().fmi2GetReal)(self.component, &reference, 1, &mut value);
        (status, value)
    }

    pub fn get(&self, reference: u32) -> f64 {
        let (status, value) = self.real(reference);
        assert_eq!(status, OK, "{}", self.last_error());
        value
    }

    pub fn initialize(&self, stop: Option<f64>) {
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
    pub fn assert_refused(&self, status: Status, needles: &[&str]) {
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

/// The result of one call of a call-sequence test, which expects it to succeed
/// (`expected_ok`: fmi2OK) or to be refused (fmi2Error with a new message in the log, and
/// nothing changed: `after()` equals `before` where that could be read). No message ever
/// carries a `%` (it would reach the importer's printf-style logger).
pub fn check_outcome<T: PartialEq + std::fmt::Debug>(
    fmu: &Fmu,
    what: &str,
    (status, expected_ok): (Status, bool),
    errors_before: usize,
    before: Option<T>,
    after: impl Fn() -> T,
) -> Result<(), String> {
    let fail = |message: String| Err(format!("{what}: {message}"));
    if expected_ok && status != OK {
        return fail(format!("status {status}, not fmi2OK: {}", fmu.last_error()));
    }
    if !expected_ok {
        if status != ERROR {
            return fail(format!("status {status}: it should be refused"));
        }
        if fmu.error_count() <= errors_before {
            return fail("refused without a message".into());
        }
        if let Some(before) = before {
            let now = after();
            if now != before {
                return fail(format!(
                    "a refused call changed something: {before:?} -> {now:?}"
                ));
            }
        }
    }
    if fmu.messages().iter().any(|m| m.text.contains('%')) {
        return fail("a message carries a %".into());
    }
    Ok(())
}
