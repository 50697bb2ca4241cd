//! Reads each model's variable contract (`modelDescription/QuarterCar.xml`,
//! `modelDescription/VehicleBody.xml`), refuses a malformed one with a clear build error,
//! computes its GUID as a digest of it, and generates its Rust table of value references, start
//! values and capability flags (`$OUT_DIR/<model>/contract.rs`), the enums of its outputs and
//! the slots of its settings.

use sha2::{Digest, Sha256};
use std::fmt::Write as _;
use std::path::PathBuf;

const GUID_PLACEHOLDER: &str = "@GUID@";

#[path = "build/contract.rs"]
mod contract;

use contract::{check, packaged, parse, Contract, ScalarVariable};

/// One model of the library: its contract and the module whose functions evaluate its outputs.
struct Model {
    /// The modelIdentifier: the generated files go to `$OUT_DIR/<name>/`.
    name: &'static str,
    /// The variable contract.
    contract: &'static str,
    /// The Rust module of the output functions (`outputs.rs` of the model's physics).
    outputs_module: &'static str,
}

/// Every model this library serves; each contract is checked and generated alike.
const MODELS: [Model; 2] = [
    Model {
        name: "QuarterCar",
        contract: "modelDescription/QuarterCar.xml",
        outputs_module: "crate::model::outputs",
    },
    Model {
        name: "VehicleBody",
        contract: "modelDescription/VehicleBody.xml",
        outputs_module: "crate::model::vehicle_body::outputs",
    },
];

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=build/contract.rs");
    build_opencrg();
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR is set by cargo"));
    let mut log_categories: Option<Vec<String>> = None;
    for model in &MODELS {
        let contract = generate_model(model, &out.join(model.name));
        // One logger serves every model: they declare the same categories.
        match &log_categories {
            Some(first) if *first != contract.log_categories => fail(&format!(
                "{}: its LogCategories differ from {}'s; every model declares the same",
                model.contract, MODELS[0].contract
            )),
            _ => log_categories = Some(contract.log_categories),
        }
    }
}

/// ASAM's OpenCRG C library (`vendor/opencrg`: its `c-api/baselib`, Apache 2.0), which reads
/// the measured road files (`src/fmi2/road_surface.rs`). Floating-point contraction is off, so
/// that a compiler may not fuse a multiply and an add on one platform and not on another: the
/// heights are the same bits on every platform.
fn build_opencrg() {
    const SOURCES: [&str; 11] = [
        "crgContactPoint",
        "crgEvalpk",
        "crgEvaluv2xy",
        "crgEvalxy2uv",
        "crgEvalz",
        "crgLoader",
        "crgMgr",
        "crgMsg",
        "crgOptionMgmt",
        "crgPortability",
        "crgStatistics",
    ];
    println!("cargo:rerun-if-changed=vendor/opencrg/src");
    println!("cargo:rerun-if-changed=vendor/opencrg/inc");
    let mut build = cc::Build::new();
    build
        .include("vendor/opencrg/inc")
        .flag_if_supported("-ffp-contract=off")
        // The vendored sources are ASAM's as published; their one warning is theirs.
        .warnings(false);
    for source in SOURCES {
        build.file(format!("vendor/opencrg/src/{source}.c"));
    }
    build.compile("opencrg");
}

/// Checks one contract and writes its generated files into `dir`.
fn generate_model(model: &Model, dir: &std::path::Path) -> Contract {
    let path = model.contract;
    println!("cargo:rerun-if-changed={path}");
    let text =
        std::fs::read_to_string(path).unwrap_or_else(|e| fail(&format!("cannot read {path}: {e}")));
    if text.matches(GUID_PLACEHOLDER).count() != 1 {
        fail(&format!(
            "{path}: the guid attribute must be exactly the placeholder {GUID_PLACEHOLDER}; the build computes it"
        ));
    }
    let contract = parse(&text).unwrap_or_else(|e| fail(&format!("{path}: {e}")));
    if let Err(e) = check(&contract, model.name) {
        fail(&format!("{path}: {e}"));
    }
    let guid = guid_of(&text);
    let filled = packaged(&text.replace(GUID_PLACEHOLDER, &guid), &contract)
        .unwrap_or_else(|e| fail(&format!("{path}: {e}")));
    check_packaged(&contract, &filled);
    std::fs::create_dir_all(dir).expect("create the generated folder");
    let write = |name: &str, code: String| {
        std::fs::write(dir.join(name), code).unwrap_or_else(|e| fail(&format!("write {name}: {e}")))
    };
    write("contract.rs", generate(model, &contract, &guid, &filled));
    write("outputs.rs", generate_outputs(model, &contract));
    write("settings.rs", generate_slots(model, &contract));
    write("modelDescription.xml", filled);
    contract
}

/// The packaged text reads back as the same variables and ModelStructure, by index.
fn check_packaged(contract: &Contract, filled: &str) {
    let reread = parse(filled).unwrap_or_else(|e| fail(&format!("the packaged file: {e}")));
    let same = reread.variables.len() == contract.variables.len()
        && reread.outputs == contract.outputs
        && reread.derivatives == contract.derivatives
        && reread.initial_unknowns == contract.initial_unknowns;
    if !same {
        fail("the packaged file's ModelStructure differs from the one the variables declare");
    }
}

fn fail(message: &str) -> ! {
    eprintln!("error: malformed variable contract: {message}");
    panic!("malformed variable contract: {message}");
}

/// The GUID is the SHA-256 digest of the contract text, laid out as a GUID, so it changes
/// exactly when the contract does.
fn guid_of(text: &str) -> String {
    let digest = Sha256::digest(text.as_bytes());
    let hex: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// A description as the text of a generated doc comment: backticks become quotes and brackets
/// are escaped, so that `state.wk[1]` is not read as a link.
fn doc_text(description: &str) -> String {
    description
        .replace('`', "'")
        .replace('[', "\\[")
        .replace(']', "\\]")
}

/// `road.class` becomes `ROAD_CLASS`, `bodyAcceleration` becomes `BODY_ACCELERATION`,
/// `der(state.wk[1])` becomes `DER_STATE_WK_1`.
fn constant_name(name: &str) -> String {
    let mut out = String::new();
    let mut previous_lower = false;
    for ch in name.chars() {
        if matches!(ch, '.' | '[' | ']' | ' ' | '(' | ')') {
            if !out.ends_with('_') {
                out.push('_');
            }
            previous_lower = false;
        } else if ch.is_ascii_uppercase() {
            if previous_lower {
                out.push('_');
            }
            out.push(ch);
            previous_lower = false;
        } else {
            out.push(ch.to_ascii_uppercase());
            previous_lower = ch.is_ascii_lowercase() || ch.is_ascii_digit();
        }
    }
    out.trim_end_matches('_').to_string()
}

fn camel(word: &str) -> String {
    let mut chars = word.chars();
    match chars.next() {
        Some(first) => first.to_ascii_uppercase().to_string() + chars.as_str(),
        None => String::new(),
    }
}

fn option_f64(value: &Option<String>) -> String {
    match value {
        Some(v) => format!("Some({:?}_f64)", v.parse::<f64>().unwrap_or(f64::NAN)),
        None => "None".into(),
    }
}

fn generate(model: &Model, contract: &Contract, guid: &str, filled: &str) -> String {
    let mut code = String::new();
    let _ = writeln!(
        code,
        "// Generated by build.rs from {}. Do not edit: change the contract instead.\n",
        model.contract
    );
    let _ = writeln!(code, "/// The GUID: a digest of the variable contract.");
    let _ = writeln!(code, "pub const GUID: &str = {guid:?};");
    let _ = writeln!(
        code,
        "/// The packaged modelDescription.xml, with the GUID filled in."
    );
    let _ = writeln!(code, "pub const MODEL_DESCRIPTION_XML: &str = {filled:?};");
    let _ = writeln!(code, "/// The modelIdentifier (the binary's name).");
    let _ = writeln!(
        code,
        "pub const MODEL_IDENTIFIER: &str = {:?};",
        contract.model_identifier.clone().unwrap_or_default()
    );
    let _ = writeln!(code, "/// The declared log categories.");
    let _ = writeln!(
        code,
        "pub const LOG_CATEGORIES: &[&str] = &{:?};",
        contract.log_categories
    );
    let _ = writeln!(
        code,
        "\n/// The CoSimulation capability flags as declared.\npub mod capabilities {{"
    );
    for (key, value) in &contract.capabilities {
        if key == "modelIdentifier" {
            continue;
        }
        let rust_value = match value.as_str() {
            "true" => "true".to_string(),
            "false" => "false".to_string(),
            other => match other.parse::<u32>() {
                Ok(n) => n.to_string(),
                Err(_) => continue,
            },
        };
        let rust_type = if rust_value == "true" || rust_value == "false" {
            "bool"
        } else {
            "u32"
        };
        let _ = writeln!(
            code,
            "    /// `{key}` in modelDescription.xml.\n    pub const {}: {rust_type} = {rust_value};",
            constant_name(key)
        );
    }
    let _ = writeln!(code, "}}\n");
    let _ = writeln!(
        code,
        "/// Value references, one constant per variable, named after it.\npub mod vr {{"
    );
    for v in &contract.variables {
        let _ = writeln!(
            code,
            "    /// `{}`: {} {} {} ({}).\n    pub const {}: u32 = {};",
            v.name,
            v.value_type,
            v.causality,
            v.variability,
            doc_text(&v.description),
            constant_name(&v.name),
            v.value_reference
        );
    }
    let _ = writeln!(code, "}}\n");
    let _ = writeln!(
        code,
        "/// Every variable of the contract, in the order of ModelVariables.\npub static VARIABLES: &[Variable] = &["
    );
    for v in &contract.variables {
        let start = match (v.value_type.as_str(), &v.start) {
            (_, None) => "None".to_string(),
            ("Real", Some(s)) => format!("Some(Start::Real({:?}_f64))", s.parse::<f64>().unwrap()),
            ("Integer", Some(s)) => {
                format!("Some(Start::Integer({}))", s.parse::<i32>().unwrap())
            }
            ("Boolean", Some(s)) => format!(
                "Some(Start::Boolean({}))",
                matches!(s.as_str(), "true" | "1")
            ),
            (_, Some(s)) => format!("Some(Start::String({s:?}))"),
        };
        let _ = writeln!(
            code,
            "    Variable {{ index: {}, name: {:?}, value_reference: {}, value_type: ValueType::{}, causality: Causality::{}, variability: Variability::{}, start: {}, min: {}, max: {}, unit: {:?}, description: {:?} }},",
            v.index,
            v.name,
            v.value_reference,
            v.value_type,
            camel(&v.causality),
            camel(&v.variability),
            start,
            option_f64(&v.min),
            option_f64(&v.max),
            v.unit.clone().unwrap_or_default(),
            v.description,
        );
    }
    let _ = writeln!(code, "];\n");
    let _ = writeln!(
        code,
        "/// The position in [`VARIABLES`] of value reference `value_reference` (all are unique).\npub fn variable_index(value_reference: u32) -> Option<usize> {{\n    match value_reference {{"
    );
    for (position, v) in contract.variables.iter().enumerate() {
        let _ = writeln!(code, "        {} => Some({position}),", v.value_reference);
    }
    let _ = writeln!(code, "        _ => None,\n    }}\n}}\n");
    let _ = writeln!(
        code,
        "/// How an output is computed: its binding to the model, generated from its `quantity`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {{
    /// Linear in the state and the inputs: has time derivatives and feedthrough.
    State({0}::Signal),
    /// A Real of the statistics, changing only at samples.
    SampledReal({0}::SampledReal),
    /// An Integer of the statistics, changing only at samples.
    SampledInteger({0}::SampledInteger),
    /// Of the stationary covariance: depends on the parameters and the inputs only.
    Analytic({0}::Analytic),
}}

/// How the output with value reference `value_reference` is computed (`None`: not an output).
pub fn quantity(value_reference: u32) -> Option<Quantity> {{
    #[allow(unused_imports)]
    use {0}::{{Analytic, SampledInteger, SampledReal, Signal}};
    Some(match value_reference {{",
        model.outputs_module
    );
    for v in outputs(contract) {
        let _ = writeln!(
            code,
            "        {} => Quantity::{}({}::{}),",
            v.value_reference,
            quantity_variant(v),
            output_enum(v),
            camel_name(&v.name)
        );
    }
    let _ = writeln!(code, "        _ => return None,\n    }})\n}}\n");
    let value_references = |indices: Vec<usize>| -> Vec<u32> {
        indices
            .iter()
            .map(|&i| contract.variables[i - 1].value_reference)
            .collect()
    };
    let derivative_indices: Vec<usize> = contract.derivatives.iter().map(|u| u.index).collect();
    let state_indices: Vec<usize> = derivative_indices
        .iter()
        .map(|&i| contract.variables[i - 1].derivative.unwrap_or_default())
        .collect();
    let _ = writeln!(
        code,
        "/// Whether the FMU declares Model Exchange.\npub const MODEL_EXCHANGE: bool = {};
/// The continuous states' value references, in the order of the state vector.\npub const STATES: &[u32] = &{:?};
/// Their derivatives' value references, in the same order.\npub const DERIVATIVES: &[u32] = &{:?};
/// `numberOfEventIndicators`.\npub const EVENT_INDICATORS: usize = {};\n",
        contract.model_exchange.is_some(),
        value_references(state_indices),
        value_references(derivative_indices),
        contract.event_indicators
    );
    let _ = writeln!(
        code,
        "/// The contract as one value, for the FMI layer that serves every model.
pub static CONTRACT: Contract = Contract {{
    model_identifier: MODEL_IDENTIFIER,
    guid: GUID,
    model_description_xml: MODEL_DESCRIPTION_XML,
    variables: VARIABLES,
    variable_index,
    model_exchange: MODEL_EXCHANGE,
    states: STATES,
    derivatives: DERIVATIVES,
    event_indicators: EVENT_INDICATORS,
}};"
    );
    code
}

fn outputs(contract: &Contract) -> impl Iterator<Item = &ScalarVariable> {
    contract
        .variables
        .iter()
        .filter(|v| v.causality == "output")
}

/// The Rust enum an output's quantity lives in.
fn output_enum(v: &ScalarVariable) -> &'static str {
    match (v.quantity.as_deref(), v.value_type.as_str()) {
        (Some("state"), _) => "Signal",
        (Some("analytic"), _) => "Analytic",
        (_, "Integer") => "SampledInteger",
        _ => "SampledReal",
    }
}

/// The variant of `Quantity` for an output.
fn quantity_variant(v: &ScalarVariable) -> &'static str {
    match output_enum(v) {
        "Signal" => "State",
        other => other,
    }
}

/// `stats.bodyAcceleration.mean` becomes `StatsBodyAccelerationMean`.
fn camel_name(name: &str) -> String {
    name.split(['.', '[', ']', ' '])
        .filter(|part| !part.is_empty())
        .map(camel)
        .collect()
}

/// `stats.bodyAcceleration.mean` becomes `stats_body_acceleration_mean`.
fn snake_name(name: &str) -> String {
    constant_name(name).to_ascii_lowercase()
}

/// Where `Settings` keeps each parameter and input (its `SettingSlots`): a `match` from value
/// reference to field, one to write and one to read per base type, from the variables' `field`
/// attributes.
fn generate_slots(model: &Model, contract: &Contract) -> String {
    let mut code = String::new();
    let _ = writeln!(
        code,
        "// Generated by build.rs from {}. Do not edit: change the contract instead.\n\nimpl crate::fmi2::model::SettingSlots for Settings {{",
        model.contract
    );
    let types = [
        ("Real", "f64", "f64"),
        ("Integer", "i32", "i32"),
        ("Boolean", "bool", "bool"),
        (
            "String",
            "crate::fmi2::model::Text",
            "&crate::fmi2::model::Text",
        ),
    ];
    for (value_type, rust_type, read_type) in types {
        let name = value_type.to_ascii_lowercase();
        let fields: Vec<(&String, u32, &String)> = contract
            .variables
            .iter()
            .filter(|v| v.value_type == value_type)
            .filter_map(|v| v.field.as_ref().map(|f| (f, v.value_reference, &v.name)))
            .collect();
        let read = if value_type == "String" { "&" } else { "" };
        for (function, receiver, returned, borrow) in [
            ("slot", "&mut self", format!("&mut {rust_type}"), "&mut "),
            ("value", "&self", read_type.to_string(), read),
        ] {
            if fields.is_empty() {
                let _ = writeln!(
                    code,
                    "    fn {name}_{function}({receiver}, _value_reference: u32) -> Option<{returned}> {{\n        None\n    }}\n"
                );
                continue;
            }
            let _ = writeln!(
                code,
                "    fn {name}_{function}({receiver}, value_reference: u32) -> Option<{returned}> {{\n        Some(match value_reference {{"
            );
            for (field, value_reference, variable) in &fields {
                let _ = writeln!(
                    code,
                    "            {value_reference} => {borrow}self.{field}, // {variable}"
                );
            }
            let _ = writeln!(code, "            _ => return None,\n        }})\n    }}\n");
        }
    }
    let _ = writeln!(code, "}}");
    code
}

/// The enums of `src/model/outputs.rs`, one variant per output, each evaluated by the function
/// of that module named after the variable.
fn generate_outputs(model: &Model, contract: &Contract) -> String {
    let mut code = String::new();
    let _ = writeln!(
        code,
        "// Generated by build.rs from {}. Do not edit: change the contract instead.\n",
        model.contract
    );
    let groups = [
        (
            "Signal",
            "An output linear in the model's state (quantity \"state\").",
            "view: &View",
            "f64",
            "view",
        ),
        (
            "SampledReal",
            "A Real output of the statistics (quantity \"sampled\").",
            "statistics: &Statistics",
            "f64",
            "statistics",
        ),
        (
            "SampledInteger",
            "An Integer output of the statistics (quantity \"sampled\").",
            "statistics: &Statistics",
            "i32",
            "statistics",
        ),
        (
            "Analytic",
            "An output of the stationary covariance (quantity \"analytic\").",
            "rms: &StationaryRms",
            "f64",
            "rms",
        ),
    ];
    for (name, doc, argument, value, pass) in groups {
        let members: Vec<&ScalarVariable> = outputs(contract)
            .filter(|v| output_enum(v) == name)
            .collect();
        let _ = writeln!(
            code,
            "/// {doc}\n#[derive(Debug, Clone, Copy, PartialEq, Eq)]\npub enum {name} {{"
        );
        for v in &members {
            let _ = writeln!(code, "    /// `{}`: {}.", v.name, doc_text(&v.description));
            let _ = writeln!(code, "    {},", camel_name(&v.name));
        }
        // An empty enum's value is never computed: its argument goes unused.
        let argument = if members.is_empty() {
            format!("_{argument}")
        } else {
            argument.to_string()
        };
        let _ = writeln!(code, "}}\n\nimpl {name} {{\n    /// Its value, by the function of the same name.\n    #[inline]\n    pub fn of(self, {argument}) -> {value} {{\n        match self {{");
        for v in &members {
            let _ = writeln!(
                code,
                "            Self::{} => {}({pass}),",
                camel_name(&v.name),
                snake_name(&v.name)
            );
        }
        let _ = writeln!(code, "        }}\n    }}\n}}\n");
    }
    code
}
