//! Packages QuarterCar.fmu and VehicleBody.fmu: each the generated modelDescription.xml (GUID
//! filled in), the library as `binaries/linux64/<model>.so` (one library serves both models:
//! the GUID an importer passes to fmi2Instantiate chooses) and `documentation/index.html`,
//! written with the zip crate; beside each, its `<model>_OspModelDescription.xml`.
//!
//! Usage: `build-fmu <path to libquartercar.so> <output folder>`

use quartercar::contract::{quarter_car, vehicle_body, Contract, Start};
use std::io::Write;
use std::path::Path;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

/// One FMU to package.
struct Package {
    contract: &'static Contract,
    /// Its documentation, with `@GUID@`, `@VARIABLE_COUNT@` and `@VARIABLE_TABLE@` filled in.
    documentation: &'static str,
    /// Its physical ports, as the Open Simulation Platform's `LinearMechanicalPort`s: (port,
    /// the force it gives, the velocity it takes). Power flows as force times velocity at each.
    ports: &'static [(&'static str, &'static str, &'static str)],
}

const PACKAGES: [Package; 2] = [
    Package {
        contract: &quarter_car::CONTRACT,
        documentation: include_str!("../../modelDescription/QuarterCar.html"),
        ports: &[
            // The strut's force on the body; the body's velocity at the top mount (body.source = 2).
            ("strut", "strut.force", "strut.topVelocity"),
            // The tire's dynamic load on the ground; the ground's vertical velocity (roadSource = 3).
            ("road", "tireDynamicLoad", "road.velocity"),
        ],
    },
    Package {
        contract: &vehicle_body::CONTRACT,
        documentation: include_str!("../../modelDescription/VehicleBody.html"),
        ports: &[
            // Each corner: the strut's force it takes, the top mount's velocity it gives; the
            // counterpart of a QuarterCar's "strut".
            ("frontLeft", "frontLeft.force", "frontLeft.velocity"),
            ("frontRight", "frontRight.force", "frontRight.velocity"),
            ("rearLeft", "rearLeft.force", "rearLeft.velocity"),
            ("rearRight", "rearRight.force", "rearRight.velocity"),
        ],
    },
];

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The variable table of the documentation, from the contract itself.
fn variable_table(contract: &Contract) -> String {
    let mut rows = String::new();
    for v in contract.variables {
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

/// `<model>_OspModelDescription.xml`: the ports, with the units the contract gives their
/// variables (a port naming a variable the contract lacks stops the packaging).
fn osp_model_description(package: &Package) -> String {
    let unit_of = |name: &str| {
        package
            .contract
            .variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.unit)
            .unwrap_or_else(|| {
                eprintln!("build-fmu: the OSP port variable {name} is not in the contract");
                std::process::exit(1);
            })
    };
    let mut groups = String::new();
    for &(port, force, velocity) in package.ports {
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

fn documentation(package: &Package) -> String {
    let contract = package.contract;
    package
        .documentation
        .replace("@GUID@", contract.guid)
        .replace("@VARIABLE_COUNT@", &contract.variables.len().to_string())
        .replace("@VARIABLE_TABLE@", &variable_table(contract))
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        eprintln!("usage: build-fmu <libquartercar.so> <output folder>");
        std::process::exit(2);
    }
    let library = std::fs::read(&args[1]).unwrap_or_else(|e| {
        eprintln!("build-fmu: cannot read the library {}: {e}", args[1]);
        std::process::exit(1);
    });
    let folder = Path::new(&args[2]);
    std::fs::create_dir_all(folder).expect("create the output folder");
    for package in &PACKAGES {
        write_fmu(package, &library, folder);
    }
}

/// Writes `<model>.fmu` and `<model>_OspModelDescription.xml` into `folder`.
fn write_fmu(package: &Package, library: &[u8], folder: &Path) {
    let contract = package.contract;
    let output = folder.join(format!("{}.fmu", contract.model_identifier));
    let file = std::fs::File::create(&output).unwrap_or_else(|e| {
        eprintln!("build-fmu: cannot create {}: {e}", output.display());
        std::process::exit(1);
    });
    let mut zip = ZipWriter::new(file);
    let deflated = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
    // The binary is stored, not deflated: every importer that runs the FMU unzips it first
    // (fmpy on every simulate_fmu), and inflating 0.7 MB took 4 ms of a 10 ms run.
    let stored = SimpleFileOptions::default().compression_method(CompressionMethod::Stored);
    let binary = format!("binaries/linux64/{}.so", contract.model_identifier);
    let documentation = documentation(package);
    let entries: [(&str, &[u8], SimpleFileOptions, u32); 3] = [
        (
            "modelDescription.xml",
            contract.model_description_xml.as_bytes(),
            deflated,
            0o644,
        ),
        (&binary, library, stored, 0o755),
        (
            "documentation/index.html",
            documentation.as_bytes(),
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
        contract.model_identifier
    ));
    std::fs::write(&osp, osp_model_description(package)).unwrap_or_else(|e| {
        eprintln!("build-fmu: cannot write {}: {e}", osp.display());
        std::process::exit(1);
    });
    println!(
        "build-fmu: wrote {} (GUID {}, {} bytes of binary)",
        output.display(),
        contract.guid,
        library.len()
    );
}
