//! Packages QuarterCar.fmu and VehicleBody.fmu: each the generated modelDescription.xml (GUID
//! filled in), the library as `binaries/linux64/<model>.so` (one library serves both models:
//! the GUID an importer passes to fmi2Instantiate chooses), optionally the same library built
//! for Windows and macOS as `binaries/win64/<model>.dll` and `binaries/darwin64/<model>.dylib`,
//! and `documentation/index.html`, written with the zip crate; beside each, its
//! `<model>_OspModelDescription.xml`.
//!
//! With `--systems <folder> --ssp <folder>` it also packs each `<system>/SystemStructure.ssd`
//! of the systems folder as `<system>.ssp` (SSP 1.0): the SSD with the FMUs it names under
//! `resources/` and their OSP model descriptions beside them (libcosim reads those).
//!
//! Usage: `build-fmu <libquartercar.so> <output folder> [--win64 <dll>] [--darwin64 <dylib>]
//! [--systems <folder> --ssp <folder>]`

use quartercar::contract::{quarter_car, vehicle_body, Contract, Start};
use quartercar::model::{
    BumpParameters, Inputs, RoadParameters, SamplingPlan, Simulation, SuspensionParameters,
};
use std::io::Write;
use std::path::Path;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

/// One platform's binary: FMI 2.0's folder under `binaries/`, the file name's extension, and
/// the systems it runs on and how this repository tests it (for the documentation's table).
struct Platform {
    folder: &'static str,
    extension: &'static str,
    runs_on: &'static str,
    tested: &'static str,
}

const LINUX64: Platform = Platform {
    folder: "linux64",
    extension: "so",
    runs_on: "Linux on x86_64 with glibc 2.17 or later (manylinux2014: RHEL/CentOS 7, Ubuntu 14.04, Debian 8 and later)",
    tested: "the whole test suite (fmpy, libcosim, Ecos, the C ABI under valgrind, fuzzing)",
};
const WIN64: Platform = Platform {
    folder: "win64",
    extension: "dll",
    runs_on: "Windows 10 or later on x86_64",
    tested: "under wine, bit for bit against linux64: the default experiment, the external road with input derivatives, saved states carried between the platforms both ways, a refused value's message, two instances, VehicleBody",
};
const DARWIN64: Platform = Platform {
    folder: "darwin64",
    extension: "dylib",
    runs_on: "macOS, one universal binary: macOS 10.12 or later on Intel (x86_64), macOS 11 or later on Apple silicon (arm64)",
    tested: "inspected, not run (no Mac in the build): both slices, exactly the fmi2 exports, only libSystem linked, the minimum OS of each slice",
};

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
                fail(format!(
                    "the OSP port variable {name} is not in the contract"
                ))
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

/// The documentation's section on the binaries inside this FMU (the same for both models).
fn platforms_section(contract: &Contract, binaries: &[(&Platform, Vec<u8>)]) -> String {
    let rows: String = binaries
        .iter()
        .map(|(platform, _)| {
            format!(
                "<tr><td><code>{}</code></td><td><code>binaries/{}/{}.{}</code></td><td>{}</td><td>{}</td></tr>\n",
                platform.folder,
                platform.folder,
                contract.model_identifier,
                platform.extension,
                escape(platform.runs_on),
                escape(platform.tested)
            )
        })
        .collect();
    format!(
        "<h2>Platforms</h2>\n<p>This FMU carries the binaries below, all built from the same sources; one library serves\nQuarterCar and VehicleBody.</p>\n<table>\n<tr><th>platform</th><th>binary</th><th>runs on</th><th>tested</th></tr>\n{rows}</table>\n"
    )
}

/// The documentation's table of the physical ports, from the same list as the OSP description.
fn port_rows(package: &Package) -> String {
    package
        .ports
        .iter()
        .map(|(port, force, velocity)| {
            format!("<tr><td><code>{port}</code></td><td><code>{force}</code></td><td><code>{velocity}</code></td></tr>\n")
        })
        .collect()
}

fn documentation(package: &Package, binaries: &[(&Platform, Vec<u8>)]) -> String {
    let contract = package.contract;
    package
        .documentation
        .replace("@GUID@", contract.guid)
        .replace("@PORT_TABLE@", &port_rows(package))
        .replace("@PLATFORMS@", &platforms_section(contract, binaries))
        .replace("@VARIABLE_COUNT@", &contract.variables.len().to_string())
        .replace("@VARIABLE_TABLE@", &variable_table(contract))
        .replace("@RESPONSE_PLOT@", &response_plot())
}

/// The documentation's plot of the default experiment (class B road, seed 1, 20 m/s, the
/// bump at 1.0-1.5 s, 5 ms steps over 5 s), computed by the model this FMU carries: the body's
/// acceleration and the tire's dynamic load, as an inline SVG.
fn response_plot() -> String {
    let suspension = SuspensionParameters::PAPER;
    let mut run = Simulation::generated(
        suspension,
        RoadParameters::PAPER,
        BumpParameters::PAPER,
        0.0,
        SamplingPlan::paper(&suspension),
    );
    let (step_s, steps) = (0.005, 1000);
    let mut acceleration = vec![(0.0, run.outputs(0.0).body_acceleration)];
    let mut load = vec![(0.0, run.outputs(0.0).tire_dynamic_load)];
    for k in 1..=steps {
        run.step(step_s, 20.0, Inputs::default());
        let outputs = run.outputs(0.0);
        let t = f64::from(k) * step_s;
        acceleration.push((t, outputs.body_acceleration));
        load.push((t, outputs.tire_dynamic_load));
    }
    let panel = |top: f64, series: &[(f64, f64)], label: &str, colour: &str| {
        let (width, height, left) = (620.0, 120.0, 80.0);
        let peak = series.iter().fold(0.0_f64, |m, &(_, v)| m.max(v.abs())) * 1.05;
        // The axis' end to four significant digits.
        let decimals = (3 - peak.log10().floor() as i32).max(0) as usize;
        let shown = format!("{peak:.decimals$}");
        let x = |t: f64| left + t / 5.0 * width;
        let y = |v: f64| top + height / 2.0 - v / peak * height / 2.0;
        let points: Vec<String> = series
            .iter()
            .map(|&(t, v)| format!("{:.1},{:.1}", x(t), y(v)))
            .collect();
        format!(
            "<rect x=\"{left}\" y=\"{top}\" width=\"{width}\" height=\"{height}\" fill=\"none\" stroke=\"#999\"/>\n\
             <line x1=\"{left}\" y1=\"{mid}\" x2=\"{right}\" y2=\"{mid}\" stroke=\"#ccc\"/>\n\
             <text x=\"{text_x}\" y=\"{label_y}\" font-size=\"13\">{label}</text>\n\
             <text x=\"{tick_x}\" y=\"{top_tick}\" font-size=\"11\" text-anchor=\"end\">{shown}</text>\n\
             <text x=\"{tick_x}\" y=\"{bottom_tick}\" font-size=\"11\" text-anchor=\"end\">-{shown}</text>\n\
             <polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"1\" points=\"{points}\"/>\n",
            mid = top + height / 2.0,
            right = left + width,
            text_x = left + 6.0,
            label_y = top + 15.0,
            tick_x = left - 4.0,
            top_tick = top + 10.0,
            bottom_tick = top + height,
            points = points.join(" "),
        )
    };
    let mut svg = String::from(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"720\" height=\"310\" viewBox=\"0 0 720 310\" role=\"img\" aria-label=\"The default experiment's response\">\n",
    );
    svg += &panel(10.0, &acceleration, "bodyAcceleration, m/s²", "#1f5fa8");
    svg += &panel(150.0, &load, "tireDynamicLoad, N", "#b3472d");
    for second in 0..=5 {
        let x = 80.0 + f64::from(second) / 5.0 * 620.0;
        svg += &format!(
            "<text x=\"{x}\" y=\"290\" font-size=\"11\" text-anchor=\"middle\">{second}</text>\n"
        );
    }
    svg += "<text x=\"390\" y=\"306\" font-size=\"12\" text-anchor=\"middle\">time, s (the bump: 1.0 to 1.5 s)</text>\n</svg>";
    svg
}

const USAGE: &str = "usage: build-fmu <libquartercar.so> <output folder> [--win64 <dll>] \
     [--darwin64 <dylib>] [--systems <folder> --ssp <folder>]";

fn fail(message: String) -> ! {
    eprintln!("build-fmu: {message}");
    std::process::exit(1);
}

fn read(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| fail(format!("cannot read {}: {e}", path.display())))
}

fn write(path: &Path, bytes: &[u8]) {
    std::fs::write(path, bytes)
        .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", path.display())));
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 2 || !args.len().is_multiple_of(2) {
        eprintln!("{USAGE}");
        std::process::exit(2);
    }
    let mut binaries = vec![(&LINUX64, read(Path::new(&args[0])))];
    let (mut systems, mut ssp) = (None, None);
    for option in args[2..].chunks(2) {
        let platform = match option[0].as_str() {
            "--win64" => &WIN64,
            "--darwin64" => &DARWIN64,
            "--systems" => {
                systems = Some(Path::new(&option[1]).to_path_buf());
                continue;
            }
            "--ssp" => {
                ssp = Some(Path::new(&option[1]).to_path_buf());
                continue;
            }
            _ => {
                eprintln!("{USAGE}");
                std::process::exit(2);
            }
        };
        binaries.push((platform, read(Path::new(&option[1]))));
    }
    let folder = Path::new(&args[1]);
    std::fs::create_dir_all(folder).expect("create the output folder");
    let packaged: Vec<(String, Vec<u8>)> = PACKAGES
        .iter()
        .flat_map(|package| write_fmu(package, &binaries, folder))
        .collect();
    match (systems, ssp) {
        (Some(systems), Some(ssp)) => write_ssps(&systems, &packaged, &ssp),
        (None, None) => {}
        _ => {
            eprintln!("{USAGE}");
            std::process::exit(2);
        }
    }
}

/// A zip archive of `entries` (name, bytes, deflated or stored); files under `binaries/` are
/// marked executable.
fn zip_archive(entries: &[(String, &[u8], bool)]) -> Vec<u8> {
    let mut zip = ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for (name, bytes, deflate) in entries {
        let method = if *deflate {
            CompressionMethod::Deflated
        } else {
            CompressionMethod::Stored
        };
        let mode = if name.starts_with("binaries/") {
            0o755
        } else {
            0o644
        };
        let options = SimpleFileOptions::default()
            .compression_method(method)
            .unix_permissions(mode);
        zip.start_file(name.as_str(), options)
            .and_then(|_| zip.write_all(bytes).map_err(Into::into))
            .unwrap_or_else(|e| fail(format!("cannot zip {name}: {e}")));
    }
    zip.finish()
        .unwrap_or_else(|e| fail(format!("cannot finish a zip archive: {e}")))
        .into_inner()
}

/// Packs each `<system>/SystemStructure.ssd` under `systems` as `ssp/<system>.ssp`, with the
/// packaged files of the FMUs it names (`<model>.fmu`, stored: it is an archive already, and
/// its OSP model description) under `resources/`.
fn write_ssps(systems: &Path, packaged: &[(String, Vec<u8>)], ssp: &Path) {
    std::fs::create_dir_all(ssp)
        .unwrap_or_else(|e| fail(format!("cannot create {}: {e}", ssp.display())));
    let mut folders: Vec<_> = std::fs::read_dir(systems)
        .unwrap_or_else(|e| fail(format!("cannot read {}: {e}", systems.display())))
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|path| path.join("SystemStructure.ssd").is_file())
        .collect();
    folders.sort();
    for folder in folders {
        let ssd_path = folder.join("SystemStructure.ssd");
        let ssd = read(&ssd_path);
        let text = String::from_utf8_lossy(&ssd);
        let mut entries = vec![("SystemStructure.ssd".to_string(), ssd.as_slice(), true)];
        for package in &PACKAGES {
            let model = package.contract.model_identifier;
            if !text.contains(&format!("source=\"resources/{model}.fmu\"")) {
                continue;
            }
            for (name, bytes) in packaged {
                if name
                    .strip_prefix(model)
                    .is_some_and(|rest| rest == ".fmu" || rest == "_OspModelDescription.xml")
                {
                    entries.push((format!("resources/{name}"), bytes, !name.ends_with(".fmu")));
                }
            }
        }
        if entries.len() == 1 {
            fail(format!("{} names no FMU of this build", ssd_path.display()));
        }
        let name = folder
            .file_name()
            .expect("a system folder")
            .to_string_lossy();
        let output = ssp.join(format!("{name}.ssp"));
        write(&output, &zip_archive(&entries));
        println!("build-fmu: wrote {}", output.display());
    }
}

/// Writes `<model>.fmu` and `<model>_OspModelDescription.xml` into `folder`, and returns both
/// files (name, bytes) for the SSP packages.
fn write_fmu(
    package: &Package,
    binaries: &[(&Platform, Vec<u8>)],
    folder: &Path,
) -> [(String, Vec<u8>); 2] {
    let contract = package.contract;
    let model = contract.model_identifier;
    let documentation = documentation(package, binaries);
    let mut entries: Vec<(String, &[u8], bool)> = vec![(
        "modelDescription.xml".to_string(),
        contract.model_description_xml.as_bytes(),
        true,
    )];
    // The binaries are stored, not deflated: every importer that runs the FMU unzips it first
    // (fmpy on every simulate_fmu, all of its binaries), and inflating 0.7 MB took 4 ms of a
    // 10 ms run.
    for (platform, library) in binaries {
        let name = format!(
            "binaries/{}/{model}.{}",
            platform.folder, platform.extension
        );
        entries.push((name, library, false));
    }
    entries.push((
        "documentation/index.html".to_string(),
        documentation.as_bytes(),
        true,
    ));
    let fmu = (format!("{model}.fmu"), zip_archive(&entries));
    // libcosim reads `<name>_OspModelDescription.xml` beside the FMU.
    let osp = (
        format!("{model}_OspModelDescription.xml"),
        osp_model_description(package).into_bytes(),
    );
    for (name, bytes) in [&fmu, &osp] {
        write(&folder.join(name), bytes);
    }
    let sizes: Vec<String> = binaries
        .iter()
        .map(|(platform, library)| format!("{} {} bytes", platform.folder, library.len()))
        .collect();
    println!(
        "build-fmu: wrote {} (GUID {}; {})",
        folder.join(&fmu.0).display(),
        contract.guid,
        sizes.join(", ")
    );
    [fmu, osp]
}
