//! `road.file`, the contract's String, through the C ABI as an importer calls it: set and read
//! back, NULL pointers and wrong types refused by name with the previous value kept, a fixed
//! parameter refused after initialization, and a relative path found in the resources folder
//! that `fmuResourceLocation` names (the test harness passes `file:///tmp/Quarter%20Car/resources`,
//! percent-encoded).

mod common;

use common::*;
use quartercar::contract::quarter_car::vr;
use std::ffi::{c_char, CStr, CString};
use std::path::PathBuf;

fn sample(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("vendor/opencrg/samples")
        .join(name)
}

fn set_string(fmu: &Fmu, reference: u32, value: *const c_char) -> Status {
    (api().fmi2SetString)(fmu.component, &reference, 1, &value)
}

fn get_string(fmu: &Fmu, reference: u32) -> (Status, Option<String>) {
    let mut value: *const c_char = std::ptr::null();
    let status = (api().fmi2GetString)(fmu.component, &reference, 1, &mut value);
    let text = (!value.is_null()).then(|| {
        unsafe { CStr::from_ptr(value) }
            .to_string_lossy()
            .into_owned()
    });
    (status, text)
}

#[test]
fn road_file_is_set_read_back_and_refused_where_the_standard_refuses_it() {
    let fmu = Fmu::new();
    // Values are read from initialization mode on (FMI 2.0's state machine).
    let (status, _) = get_string(&fmu, vr::ROAD_FILE);
    fmu.assert_refused(status, &["fmi2GetString"]);
    let a = api();
    assert_eq!(
        (a.fmi2SetupExperiment)(fmu.component, 0, 0.0, 0.0, 0, 0.0),
        OK
    );
    assert_eq!((a.fmi2EnterInitializationMode)(fmu.component), OK);
    // The start value: a road packed in the FMU.
    assert_eq!(
        get_string(&fmu, vr::ROAD_FILE),
        (OK, Some("road.crg".into()))
    );
    let path = CString::new(sample("belgian_block.crg").to_str().unwrap()).unwrap();
    assert_eq!(set_string(&fmu, vr::ROAD_FILE, path.as_ptr()), OK);
    drop(path); // The FMU keeps its own copy.
    let expected = sample("belgian_block.crg").to_string_lossy().into_owned();
    assert_eq!(
        get_string(&fmu, vr::ROAD_FILE),
        (OK, Some(expected.clone()))
    );

    // A NULL string, a NULL array, a Real's reference, an unknown one: refused, nothing taken.
    let status = set_string(&fmu, vr::ROAD_FILE, std::ptr::null());
    fmu.assert_refused(status, &["fmi2SetString", "value[0] is a NULL pointer"]);
    let status = (api().fmi2SetString)(fmu.component, &vr::ROAD_FILE, 1, std::ptr::null());
    fmu.assert_refused(status, &["fmi2SetString", "NULL"]);
    let other = c"x.crg";
    let status = set_string(&fmu, vr::ROAD_V, other.as_ptr());
    fmu.assert_refused(status, &["road.v", "Real", "String"]);
    let status = set_string(&fmu, 999_999, other.as_ptr());
    fmu.assert_refused(status, &["999999"]);
    let (status, _) = get_string(&fmu, vr::SPEED);
    fmu.assert_refused(status, &["speed", "String"]);
    assert_eq!(get_string(&fmu, vr::ROAD_FILE), (OK, Some(expected)));

    // Initialized on it; a fixed parameter is not set afterwards.
    assert_eq!(fmu.set_integer(vr::ROAD_SOURCE, 4), OK);
    assert_eq!(fmu.set_real(vr::ROAD_V, 0.7), OK);
    assert_eq!(
        (a.fmi2ExitInitializationMode)(fmu.component),
        OK,
        "{}",
        fmu.last_error()
    );
    let status = set_string(&fmu, vr::ROAD_FILE, other.as_ptr());
    fmu.assert_refused(status, &["road.file", "fixed"]);
}

#[test]
fn a_relative_road_file_is_found_in_the_resources_folder_the_importer_names() {
    // The harness's fmuResourceLocation, percent-decoded.
    let resources = PathBuf::from("/tmp/Quarter Car/resources/roads");
    std::fs::create_dir_all(&resources).unwrap();
    std::fs::copy(sample("handmade_curved.crg"), resources.join("curved.crg")).unwrap();
    let fmu = Fmu::new();
    assert_eq!(
        set_string(&fmu, vr::ROAD_FILE, c"roads/curved.crg".as_ptr()),
        OK
    );
    assert_eq!(fmu.set_integer(vr::ROAD_SOURCE, 4), OK);
    fmu.initialize(None);
    let first = fmu.get(vr::ROAD_DISPLACEMENT);
    assert!(first.is_finite());
    // Another name there is refused by the path it was looked for at.
    let missing = Fmu::new();
    assert_eq!(
        set_string(&missing, vr::ROAD_FILE, c"roads/none.crg".as_ptr()),
        OK
    );
    assert_eq!(missing.set_integer(vr::ROAD_SOURCE, 4), OK);
    let a = api();
    assert_eq!(
        (a.fmi2SetupExperiment)(missing.component, 0, 0.0, 0.0, 0, 0.0),
        OK
    );
    assert_eq!((a.fmi2EnterInitializationMode)(missing.component), OK);
    let status = (a.fmi2ExitInitializationMode)(missing.component);
    missing.assert_refused(
        status,
        &[
            "road.file = \"roads/none.crg\"",
            "/tmp/Quarter Car/resources/roads/none.crg",
            "still in initialization mode",
        ],
    );
}
