//! Reads the variable contract `modelDescription/modelDescription.xml`, refuses a malformed one
//! with a clear build error, computes the GUID as a digest of it, and generates the Rust table
//! of value references, start values and capability flags (`$OUT_DIR/contract.rs`).

use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};
use sha2::{Digest, Sha256};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::PathBuf;

const CONTRACT: &str = "modelDescription/modelDescription.xml";
const GUID_PLACEHOLDER: &str = "@GUID@";

/// One `ScalarVariable` as read from the contract.
#[derive(Debug, Default, Clone)]
struct ScalarVariable {
    index: usize,
    name: String,
    value_reference: u32,
    causality: String,
    variability: String,
    initial: Option<String>,
    value_type: String,
    start: Option<String>,
    min: Option<String>,
    max: Option<String>,
    unit: Option<String>,
    description: String,
}

/// One `Unknown` of `ModelStructure`.
#[derive(Debug, Clone)]
struct Unknown {
    index: usize,
    dependencies: Option<Vec<usize>>,
}

#[derive(Debug, Default)]
struct Contract {
    model_identifier: Option<String>,
    capabilities: BTreeMap<String, String>,
    log_categories: Vec<String>,
    variables: Vec<ScalarVariable>,
    outputs: Vec<Unknown>,
    initial_unknowns: Vec<Unknown>,
    has_default_experiment: bool,
}

fn main() {
    println!("cargo:rerun-if-changed={CONTRACT}");
    println!("cargo:rerun-if-changed=build.rs");
    let text = std::fs::read_to_string(CONTRACT)
        .unwrap_or_else(|e| fail(&format!("cannot read {CONTRACT}: {e}")));
    if text.matches(GUID_PLACEHOLDER).count() != 1 {
        fail(&format!(
            "{CONTRACT}: the guid attribute must be exactly the placeholder {GUID_PLACEHOLDER}; the build computes it"
        ));
    }
    let contract = parse(&text).unwrap_or_else(|e| fail(&format!("{CONTRACT}: {e}")));
    if let Err(e) = check(&contract) {
        fail(&format!("{CONTRACT}: {e}"));
    }
    let guid = guid_of(&text);
    let filled = text.replace(GUID_PLACEHOLDER, &guid);
    let code = generate(&contract, &guid, &filled);
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR is set by cargo"));
    std::fs::write(out.join("contract.rs"), code).expect("write contract.rs");
    std::fs::write(out.join("modelDescription.xml"), filled).expect("write modelDescription.xml");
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

fn attributes(element: &BytesStart) -> Result<BTreeMap<String, String>, String> {
    let mut map = BTreeMap::new();
    for attribute in element.attributes() {
        let attribute = attribute.map_err(|e| format!("bad attribute: {e}"))?;
        let key: String = AsRef::<str>::as_ref(&attribute.key).to_owned();
        let value = attribute
            .normalized_value(XmlVersion::Implicit1_0)
            .map_err(|e| format!("bad attribute value of {key}: {e}"))?
            .into_owned();
        if map.insert(key.clone(), value).is_some() {
            return Err(format!("duplicate attribute {key}"));
        }
    }
    Ok(map)
}

fn parse_unknown(attrs: &BTreeMap<String, String>) -> Result<Unknown, String> {
    let index = attrs
        .get("index")
        .ok_or("an Unknown without index")?
        .parse::<usize>()
        .map_err(|e| format!("Unknown index: {e}"))?;
    let dependencies = match attrs.get("dependencies") {
        None => None,
        Some(list) => Some(
            list.split_whitespace()
                .map(|d| {
                    d.parse::<usize>()
                        .map_err(|e| format!("Unknown {index}: dependency {d}: {e}"))
                })
                .collect::<Result<Vec<_>, _>>()?,
        ),
    };
    if let (Some(deps), Some(kinds)) = (&dependencies, attrs.get("dependenciesKind")) {
        if kinds.split_whitespace().count() != deps.len() {
            return Err(format!(
                "Unknown {index}: dependenciesKind has not one entry per dependency"
            ));
        }
    }
    Ok(Unknown {
        index,
        dependencies,
    })
}

fn parse(text: &str) -> Result<Contract, String> {
    let mut reader = Reader::from_str(text);
    let mut contract = Contract::default();
    let mut path: Vec<String> = Vec::new();
    let mut current: Option<ScalarVariable> = None;
    loop {
        let event = reader
            .read_event()
            .map_err(|e| format!("XML error at byte {}: {e}", reader.buffer_position()))?;
        let (element, is_empty) = match &event {
            Event::Start(e) => (Some(e.clone()), false),
            Event::Empty(e) => (Some(e.clone()), true),
            Event::End(_) => {
                let closed = path.pop();
                if closed.as_deref() == Some("ScalarVariable") {
                    let variable = current.take().ok_or("unbalanced ScalarVariable")?;
                    contract.variables.push(variable);
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let element = element.expect("start or empty element");
        let name: String = AsRef::<str>::as_ref(&element.name()).to_owned();
        let attrs = attributes(&element)?;
        let parent = path.last().map(String::as_str).unwrap_or("");
        match (parent, name.as_str()) {
            ("fmiModelDescription", "CoSimulation") => {
                contract.model_identifier = attrs.get("modelIdentifier").cloned();
                contract.capabilities = attrs.clone();
            }
            ("fmiModelDescription", "ModelExchange") => {
                return Err("this FMU is Co-Simulation only: remove ModelExchange".into());
            }
            ("fmiModelDescription", "DefaultExperiment") => contract.has_default_experiment = true,
            ("LogCategories", "Category") => contract
                .log_categories
                .push(attrs.get("name").ok_or("a Category without name")?.clone()),
            ("ModelVariables", "ScalarVariable") => {
                let get = |k: &str| attrs.get(k).cloned();
                let name = get("name").ok_or("a ScalarVariable without name")?;
                let value_reference = get("valueReference")
                    .ok_or_else(|| format!("{name}: no valueReference"))?
                    .parse::<u32>()
                    .map_err(|e| format!("{name}: valueReference: {e}"))?;
                current = Some(ScalarVariable {
                    index: contract.variables.len() + 1,
                    name,
                    value_reference,
                    causality: get("causality").unwrap_or_else(|| "local".into()),
                    variability: get("variability").unwrap_or_else(|| "continuous".into()),
                    initial: get("initial"),
                    description: get("description").unwrap_or_default(),
                    ..Default::default()
                });
                if is_empty {
                    return Err("a ScalarVariable without a type element".into());
                }
            }
            ("ScalarVariable", type_name) => {
                let variable = current
                    .as_mut()
                    .ok_or("a type element outside ScalarVariable")?;
                if !variable.value_type.is_empty() {
                    return Err(format!("{}: more than one type element", variable.name));
                }
                if !matches!(type_name, "Real" | "Integer" | "Boolean" | "String") {
                    return Err(format!(
                        "{}: type {type_name} is not supported here (Enumerations are not handled by libcosim or Ecos: use Integer with min/max)",
                        variable.name
                    ));
                }
                variable.value_type = type_name.to_string();
                variable.start = attrs.get("start").cloned();
                variable.min = attrs.get("min").cloned();
                variable.max = attrs.get("max").cloned();
                variable.unit = attrs.get("unit").cloned();
            }
            ("Outputs", "Unknown") => contract.outputs.push(parse_unknown(&attrs)?),
            ("InitialUnknowns", "Unknown") => {
                contract.initial_unknowns.push(parse_unknown(&attrs)?)
            }
            ("ModelStructure", "Derivatives") => {
                return Err("Derivatives make no sense in a Co-Simulation-only FMU".into())
            }
            _ => {}
        }
        if !is_empty {
            path.push(name);
        }
    }
    Ok(contract)
}

fn allowed(causality: &str, variability: &str) -> bool {
    matches!(
        (causality, variability),
        ("parameter", "fixed" | "tunable")
            | ("calculatedParameter", "fixed" | "tunable")
            | ("input", "discrete" | "continuous")
            | ("output", "constant" | "discrete" | "continuous")
            | ("local", _)
            | ("independent", "continuous")
    )
}

fn check(contract: &Contract) -> Result<(), String> {
    if contract.model_identifier.as_deref() != Some("QuarterCar") {
        return Err("CoSimulation modelIdentifier must be QuarterCar".into());
    }
    if !contract.has_default_experiment {
        return Err("DefaultExperiment is missing".into());
    }
    let mut names = BTreeSet::new();
    let mut references = BTreeSet::new();
    for v in &contract.variables {
        if !names.insert(v.name.clone()) {
            return Err(format!("duplicate variable name {}", v.name));
        }
        if !references.insert(v.value_reference) {
            return Err(format!(
                "duplicate value reference {} ({})",
                v.value_reference, v.name
            ));
        }
        if v.value_type.is_empty() {
            return Err(format!("{}: no type element", v.name));
        }
        let valid_causality = [
            "parameter",
            "calculatedParameter",
            "input",
            "output",
            "local",
            "independent",
        ];
        if !valid_causality.contains(&v.causality.as_str()) {
            return Err(format!("{}: unknown causality {}", v.name, v.causality));
        }
        if !allowed(&v.causality, &v.variability) {
            return Err(format!(
                "{}: causality {} with variability {} is forbidden by FMI 2.0",
                v.name, v.causality, v.variability
            ));
        }
        if v.variability == "continuous" && v.value_type != "Real" {
            return Err(format!("{}: only Real variables may be continuous", v.name));
        }
        let needs_start =
            matches!(v.causality.as_str(), "parameter" | "input") || v.variability == "constant";
        if needs_start && v.start.is_none() {
            return Err(format!("{}: a {} needs a start value", v.name, v.causality));
        }
        let calculated =
            v.causality == "calculatedParameter" || v.initial.as_deref() == Some("calculated");
        if calculated && v.start.is_some() {
            return Err(format!(
                "{}: a calculated variable must not have a start value",
                v.name
            ));
        }
        if v.causality == "output"
            && v.start.is_none()
            && v.initial.as_deref() != Some("calculated")
        {
            return Err(format!(
                "{}: an output without start must say initial=\"calculated\"",
                v.name
            ));
        }
        if let Some(start) = &v.start {
            match v.value_type.as_str() {
                "Real" => {
                    start
                        .parse::<f64>()
                        .map_err(|e| format!("{}: start {start}: {e}", v.name))?;
                }
                "Integer" => {
                    start
                        .parse::<i32>()
                        .map_err(|e| format!("{}: start {start}: {e}", v.name))?;
                }
                "Boolean" if !matches!(start.as_str(), "true" | "false" | "1" | "0") => {
                    return Err(format!("{}: Boolean start {start}", v.name));
                }
                _ => {}
            }
        }
    }
    let count = contract.variables.len();
    let by_index = |i: usize| contract.variables.get(i.wrapping_sub(1));
    let check_unknowns = |list: &[Unknown], section: &str| -> Result<(), String> {
        let mut seen = BTreeSet::new();
        for u in list {
            let v = by_index(u.index)
                .ok_or_else(|| format!("{section}: index {} out of 1..{count}", u.index))?;
            if !seen.insert(u.index) {
                return Err(format!("{section}: {} listed twice", v.name));
            }
            for d in u.dependencies.iter().flatten() {
                let dv = by_index(*d).ok_or_else(|| {
                    format!(
                        "{section}: {} depends on index {d}, out of 1..{count}",
                        v.name
                    )
                })?;
                let known = match section {
                    "Outputs" => dv.causality == "input" || dv.causality == "independent",
                    _ => matches!(dv.causality.as_str(), "input" | "parameter" | "independent"),
                };
                if !known {
                    return Err(format!(
                        "{section}: {} depends on {}, which is not a known there",
                        v.name, dv.name
                    ));
                }
            }
        }
        Ok(())
    };
    check_unknowns(&contract.outputs, "Outputs")?;
    check_unknowns(&contract.initial_unknowns, "InitialUnknowns")?;
    let outputs: BTreeSet<usize> = contract.outputs.iter().map(|u| u.index).collect();
    let initial: BTreeSet<usize> = contract.initial_unknowns.iter().map(|u| u.index).collect();
    for v in &contract.variables {
        let is_output = v.causality == "output";
        if is_output != outputs.contains(&v.index) {
            return Err(format!(
                "ModelStructure/Outputs must list exactly the outputs: {} is {}",
                v.name,
                if is_output {
                    "missing"
                } else {
                    "not an output"
                }
            ));
        }
        let must_be_initial = is_output || v.causality == "calculatedParameter";
        if must_be_initial != initial.contains(&v.index) {
            return Err(format!(
                "ModelStructure/InitialUnknowns must list every output and calculatedParameter, and nothing else: {}",
                v.name
            ));
        }
    }
    let sorted = |list: &[Unknown]| list.windows(2).all(|w| w[0].index < w[1].index);
    if !sorted(&contract.outputs) || !sorted(&contract.initial_unknowns) {
        return Err("ModelStructure Unknowns must be in ascending index order".into());
    }
    for required in ["logStatusError", "logStatusWarning"] {
        if !contract.log_categories.iter().any(|c| c == required) {
            return Err(format!("LogCategories must declare {required}"));
        }
    }
    Ok(())
}

/// `road.class` becomes `ROAD_CLASS`, `bodyAcceleration` becomes `BODY_ACCELERATION`.
fn constant_name(name: &str) -> String {
    let mut out = String::new();
    let mut previous_lower = false;
    for ch in name.chars() {
        if ch == '.' || ch == '[' || ch == ']' || ch == ' ' {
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

fn generate(contract: &Contract, guid: &str, filled: &str) -> String {
    let mut code = String::new();
    let _ = writeln!(
        code,
        "// Generated by build.rs from {CONTRACT}. Do not edit: change the contract instead.\n"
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
            v.description.replace('`', "'"),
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
            "    Variable {{ index: {}, name: {:?}, value_reference: {}, value_type: ValueType::{}, causality: Causality::{}, variability: Variability::{}, start: {}, min: {}, max: {}, unit: {:?} }},",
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
    code
}
