//! Packages QuarterCar.fmu: the generated modelDescription.xml (GUID filled in),
//! `binaries/linux64/QuarterCar.so` and `documentation/index.html`, written with the zip crate.
//!
//! Usage: `build-fmu <path to libquartercar.so> <output .fmu>`

use quartercar::contract::{self, Start, VARIABLES};
use std::io::Write;
use std::path::Path;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

const DOCUMENTATION_TEMPLATE: &str = include_str!("../../modelDescription/documentation.html");

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The variable table of the documentation, from the contract itself.
fn variable_table() -> String {
    let mut rows = String::new();
    for v in VARIABLES {
        let start = match v.start {
            Some(Start::Real(x)) => format!("{x}"),
            Some(Start::Integer(n)) => format!("{n}"),
            Some(Start::Boolean(b)) => format!("{b}"),
            Some(Start::String(s)) => s.to_string(),
            None => String::new(),
        };
        let range = match (v.min, v.max) {
            (Some(lo), Some(hi)) => format!("{lo} .. {hi}"),
            (Some(lo), None) => format!("&ge; {lo}"),
            (None, Some(hi)) => format!("&le; {hi}"),
            (None, None) => String::new(),
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{:?}, {:?}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(v.name),
            v.value_reference,
            v.causality,
            v.variability,
            v.value_type,
            escape(v.unit),
            escape(&start),
            range,
            escape(v.description)
        ));
    }
    rows
}

/// The physical ports, as the Open Simulation Platform's `LinearMechanicalPort`s: (port, the
/// force it gives, the velocity it takes). Power flows as force times velocity at each.
const OSP_PORTS: [(&str, &str, &str); 2] = [
    // The strut's force on the body; the body's velocity at the top mount (body.source = 2).
    ("strut", "strut.force", "strut.topVelocity"),
    // The tire's dynamic load on the ground; the ground's vertical velocity (roadSource = 3).
    ("road", "tireDynamicLoad", "road.velocity"),
];

/// `QuarterCar_OspModelDescription.xml`: the ports, with the units the contract gives their
/// variables (a port naming a variable the contract lacks stops the packaging).
fn osp_model_description() -> String {
    let unit_of = |name: &str| {
        VARIABLES
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.unit)
            .unwrap_or_else(|| {
                eprintln!("build-fmu: the OSP port variable {name} is not in the contract");
                std::process::exit(1);
            })
    };
    let mut groups = String::new();
    for (port, force, velocity) in OSP_PORTS {
        groups.push_str(&format!(
            "        <LinearMechanicalPort name=\"{port}\">\n            <Force name=\"{port}.force\">\n                <Variable ref=\"{force}\" unit=\"{}\"/>\n            </Force>\n            <LinearVelocity name=\"{port}.velocity\">\n                <Variable ref=\"{velocity}\" unit=\"{}\"/>\n            </LinearVelocity>\n        </LinearMechanicalPort>\n",
            unit_of(force),
            unit_of(velocity)
        ));
    }
    format!(
        "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<OspModelDescription xmlns=\"https://open-simulation-platform.com/OspModelDescription/1.0.1\" version=\"1.0\">\n    <UnitDefinitions>\n        <Unit name=\"m/s\">\n            <BaseUnit kg=\"0\" m=\"1\" s=\"-1\" A=\"0\" K=\"0\" mol=\"0\" cd=\"0\" rad=\"0\" factor=\"1.0\" offset=\"0.0\"/>\n        </Unit>\n        <Unit name=\"N\">\n            <BaseUnit kg=\"1\" m=\"1\" s=\"-2\" A=\"0\" K=\"0\" mol=\"0\" cd=\"0\" rad=\"0\" factor=\"1.0\" offset=\"0.0\"/>\n        </Unit>\n    </UnitDefinitions>\n    <VariableGroups>\n{groups}    </VariableGroups>\n</OspModelDescription>\n"
    )
}

fn documentation() -> String {
    DOCUMENTATION_TEMPLATE
        .replace("@GUID@", contract::GUID)
        .replace("@VARIABLE_COUNT@", &VARIABLES.len().to_string())
        .replace("@VARIABLE_TABLE@", &variable_table())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        eprintln!("usage: build-fmu <libquartercar.so> <QuarterCar.fmu>");
        std::process::exit(2);
    }
    let library = std::fs::read(&args[1]).unwrap_or_else(|e| {
        eprintln!("build-fmu: cannot read the library {}: {e}", args[1]);
        std::process::exit(1);
    });
    let output = Path::new(&args[2]);
    if let Some(dir) = output.parent() {
        std::fs::create_dir_all(dir).expect("create the output folder");
    }
    let file = std::fs::File::create(output).unwrap_or_else(|e| {
        eprintln!("build-fmu: cannot create {}: {e}", output.display());
        std::process::exit(1);
    });
    let mut zip = ZipWriter::new(file);
    let deflated = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
    // The binary is stored, not deflated: every importer that runs the FMU unzips it first
    // (fmpy on every simulate_fmu), and inflating 0.7 MB took 4 ms of a 10 ms run.
    let stored = SimpleFileOptions::default().compression_method(CompressionMethod::Stored);
    let binary = format!("binaries/linux64/{}.so", contract::MODEL_IDENTIFIER);
    let entries: [(&str, &[u8], SimpleFileOptions, u32); 3] = [
        (
            "modelDescription.xml",
            contract::MODEL_DESCRIPTION_XML.as_bytes(),
            deflated,
            0o644,
        ),
        (&binary, &library, stored, 0o755),
        (
            "documentation/index.html",
            documentation().leak().as_bytes(),
            deflated,
            0o644,
        ),
    ];
    for (name, bytes, options, mode) in entries {
        zip.start_file(name, options.unix_permissions(mode))
            .and_then(|_| zip.write_all(bytes).map_err(Into::into))
            .unwrap_or_else(|e| {
                eprintln!("build-fmu: cannot write {name}: {e}");
                std::process::exit(1);
            });
    }
    zip.finish().expect("finish the zip archive");
    // libcosim reads `<name>_OspModelDescription.xml` beside the FMU.
    let osp = output.with_file_name(format!(
        "{}_OspModelDescription.xml",
        contract::MODEL_IDENTIFIER
    ));
    std::fs::write(&osp, osp_model_description()).unwrap_or_else(|e| {
        eprintln!("build-fmu: cannot write {}: {e}", osp.display());
        std::process::exit(1);
    });
    println!(
        "build-fmu: wrote {} (GUID {}, {} bytes of binary)",
        output.display(),
        contract::GUID,
        library.len()
    );
}
