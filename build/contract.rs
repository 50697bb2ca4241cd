//! The variable contract as read from `modelDescription/modelDescription.xml`, and the rules it
//! must follow: shared by `build.rs` (which refuses a malformed contract with a build error),
//! the contract fuzz target and its replay test (which feed it malformed ones).

use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};
use std::collections::{BTreeMap, BTreeSet};

/// One `ScalarVariable` as read from the contract.
#[derive(Debug, Default, Clone)]
pub struct ScalarVariable {
    pub index: usize,
    pub name: String,
    pub value_reference: u32,
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub value_type: String,
    pub start: Option<String>,
    pub min: Option<String>,
    pub max: Option<String>,
    pub unit: Option<String>,
    pub description: String,
    /// How an output is computed (`quantity`: state, sampled or analytic).
    pub quantity: Option<String>,
    /// The direct dependencies of an output, by name (`dependsOn`).
    pub depends_on: Option<String>,
    /// Their kinds (`dependsOnKind`), one per dependency.
    pub depends_on_kind: Option<String>,
    /// The dependencies of an initial unknown, by name (`initiallyDependsOn`).
    pub initially_depends_on: Option<String>,
    /// Where a parameter or input is kept in the FMU's `Settings` (`field`), a Rust field path.
    pub field: Option<String>,
    /// The index of the state whose derivative this is (FMI's `derivative` of `Real`).
    pub derivative: Option<usize>,
}

/// The attributes of `ScalarVariable` that are this project's, not FMI's: the packaged
/// modelDescription.xml carries what they say as its ModelStructure instead.
pub const OWN_ATTRIBUTES: [&str; 5] = [
    "quantity",
    "dependsOn",
    "dependsOnKind",
    "initiallyDependsOn",
    "field",
];

/// The ways an output is computed, and what each needs of the variable.
pub const QUANTITIES: [&str; 3] = ["state", "sampled", "analytic"];

/// One `Unknown` of `ModelStructure`.
#[derive(Debug, Clone, PartialEq)]
pub struct Unknown {
    pub index: usize,
    pub dependencies: Option<Vec<usize>>,
    pub dependencies_kind: Option<String>,
}

impl Unknown {
    /// Whether `dependenciesKind`, where given, has one entry per dependency.
    fn kinds_match(&self) -> bool {
        match (&self.dependencies, &self.dependencies_kind) {
            (Some(deps), Some(kinds)) => kinds.split_whitespace().count() == deps.len(),
            _ => true,
        }
    }
}

#[derive(Debug, Default)]
pub struct Contract {
    pub model_identifier: Option<String>,
    pub capabilities: BTreeMap<String, String>,
    /// The ModelExchange element's attributes, if the FMU declares that interface.
    pub model_exchange: Option<BTreeMap<String, String>>,
    /// `numberOfEventIndicators`.
    pub event_indicators: usize,
    pub log_categories: Vec<String>,
    pub variables: Vec<ScalarVariable>,
    pub outputs: Vec<Unknown>,
    /// The state derivatives, in the order of the continuous-state vector.
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
    pub has_default_experiment: bool,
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
    let unknown = Unknown {
        index,
        dependencies,
        dependencies_kind: attrs.get("dependenciesKind").cloned(),
    };
    if !unknown.kinds_match() {
        return Err(format!(
            "Unknown {index}: dependenciesKind has not one entry per dependency"
        ));
    }
    Ok(unknown)
}

/// Reads the contract; malformed XML or an element in the wrong place is the error.
pub fn parse(text: &str) -> Result<Contract, String> {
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
        if name == "fmiModelDescription" {
            contract.event_indicators = match attrs.get("numberOfEventIndicators") {
                None => 0,
                Some(n) => n
                    .parse::<usize>()
                    .map_err(|e| format!("numberOfEventIndicators = {n}: {e}"))?,
            };
        }
        match (parent, name.as_str()) {
            ("fmiModelDescription", "CoSimulation") => {
                contract.model_identifier = attrs.get("modelIdentifier").cloned();
                contract.capabilities = attrs.clone();
            }
            ("fmiModelDescription", "ModelExchange") => {
                contract.model_exchange = Some(attrs.clone());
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
                    quantity: get("quantity"),
                    depends_on: get("dependsOn"),
                    depends_on_kind: get("dependsOnKind"),
                    initially_depends_on: get("initiallyDependsOn"),
                    field: get("field"),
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
                variable.derivative = match attrs.get("derivative") {
                    None => None,
                    Some(d) => Some(
                        d.parse::<usize>()
                            .map_err(|e| format!("{}: derivative {d}: {e}", variable.name))?,
                    ),
                };
            }
            ("Outputs", "Unknown") => contract.outputs.push(parse_unknown(&attrs)?),
            ("InitialUnknowns", "Unknown") => {
                contract.initial_unknowns.push(parse_unknown(&attrs)?)
            }
            ("Derivatives", "Unknown") => contract.derivatives.push(parse_unknown(&attrs)?),
            _ => {}
        }
        if !is_empty {
            path.push(name);
        }
    }
    let declares_by_name = contract.variables.iter().any(|v| {
        v.depends_on.is_some() || v.initially_depends_on.is_some() || v.quantity.is_some()
    });
    if declares_by_name {
        if !contract.outputs.is_empty()
            || !contract.derivatives.is_empty()
            || !contract.initial_unknowns.is_empty()
        {
            return Err(
                "ModelStructure is generated from the variables' dependsOn and initiallyDependsOn: leave it empty (<ModelStructure/>)"
                    .into(),
            );
        }
        derivatives_from_names(&mut contract)?;
        structure_from_names(&mut contract)?;
    }
    Ok(contract)
}

/// A variable named `der(x)` is the derivative of the variable `x`: the contract says it by
/// the name alone, and the packaged file gets FMI's `derivative` index from it, so inserting a
/// variable cannot shift one.
fn derivatives_from_names(contract: &mut Contract) -> Result<(), String> {
    let index_of: BTreeMap<String, usize> = contract
        .variables
        .iter()
        .map(|v| (v.name.clone(), v.index))
        .collect();
    for v in &mut contract.variables {
        if v.derivative.is_some() {
            return Err(format!(
                "{}: leave derivative out; build.rs writes it from the name der(x)",
                v.name
            ));
        }
        if let Some(state) = v
            .name
            .strip_prefix("der(")
            .and_then(|n| n.strip_suffix(')'))
        {
            let index = index_of.get(state).copied().ok_or_else(|| {
                format!("{}: there is no variable {state} to be its state", v.name)
            })?;
            v.derivative = Some(index);
        }
    }
    Ok(())
}

/// The ModelStructure that the variables declare by name: Outputs are the outputs,
/// Derivatives the variables with a `derivative` (in the order of ModelVariables, which is the
/// order of the continuous-state vector), InitialUnknowns the outputs, calculated parameters,
/// states and derivatives, so inserting a variable cannot shift an index. Dependencies are
/// listed in ascending index order, their kinds with them.
fn structure_from_names(contract: &mut Contract) -> Result<(), String> {
    let index_of: BTreeMap<&str, usize> = contract
        .variables
        .iter()
        .map(|v| (v.name.as_str(), v.index))
        .collect();
    let resolve = |owner: &str, attribute: &str, list: &str| -> Result<Vec<usize>, String> {
        list.split_whitespace()
            .map(|name| {
                index_of.get(name).copied().ok_or_else(|| {
                    format!("{owner}: {attribute} names {name}, which is not a variable")
                })
            })
            .collect()
    };
    // An unknown's dependencies by name, sorted by index with their kinds.
    let direct = |v: &ScalarVariable| -> Result<Unknown, String> {
        let list = v.depends_on.as_deref().ok_or_else(|| {
            format!(
                "{}: an output or a derivative must say dependsOn (\"\" for none)",
                v.name
            )
        })?;
        let indices = resolve(&v.name, "dependsOn", list)?;
        let kinds: Option<Vec<&str>> = v
            .depends_on_kind
            .as_deref()
            .map(|k| k.split_whitespace().collect());
        if kinds.as_ref().is_some_and(|k| k.len() != indices.len()) {
            return Err(format!(
                "{}: dependsOnKind has not one entry per dependency",
                v.name
            ));
        }
        let mut pairs: Vec<(usize, Option<&str>)> = indices
            .iter()
            .enumerate()
            .map(|(i, &d)| (d, kinds.as_ref().map(|k| k[i])))
            .collect();
        pairs.sort_by_key(|&(d, _)| d);
        Ok(Unknown {
            index: v.index,
            dependencies: Some(pairs.iter().map(|&(d, _)| d).collect()),
            dependencies_kind: kinds.map(|_| {
                pairs
                    .iter()
                    .map(|&(_, k)| k.unwrap_or_default())
                    .collect::<Vec<_>>()
                    .join(" ")
            }),
        })
    };
    let states: BTreeSet<usize> = contract
        .variables
        .iter()
        .filter_map(|v| v.derivative)
        .collect();
    let mut outputs = Vec::new();
    let mut derivatives = Vec::new();
    let mut initial_unknowns = Vec::new();
    for v in &contract.variables {
        let is_output = v.causality == "output";
        let is_state = states.contains(&v.index);
        let is_derivative = v.derivative.is_some();
        if is_output {
            outputs.push(direct(v)?);
        }
        if is_derivative {
            derivatives.push(direct(v)?);
        }
        if !is_output && !is_derivative && (v.depends_on.is_some() || v.depends_on_kind.is_some()) {
            return Err(format!(
                "{}: only outputs and derivatives have dependsOn",
                v.name
            ));
        }
        let must_say = is_output || v.causality == "calculatedParameter";
        if must_say || is_state || is_derivative {
            let dependencies = match v.initially_depends_on.as_deref() {
                Some(list) => Some(resolve(&v.name, "initiallyDependsOn", list)?),
                // A state or derivative may leave it out: it then depends on every known.
                None if !must_say => None,
                None => {
                    return Err(format!(
                        "{}: an output or calculatedParameter must say initiallyDependsOn (\"\" for none)",
                        v.name
                    ))
                }
            };
            initial_unknowns.push(Unknown {
                index: v.index,
                dependencies,
                dependencies_kind: None,
            });
        } else if v.initially_depends_on.is_some() {
            return Err(format!(
                "{}: only outputs, calculated parameters, states and derivatives have initiallyDependsOn",
                v.name
            ));
        }
    }
    contract.outputs = outputs;
    contract.derivatives = derivatives;
    contract.initial_unknowns = initial_unknowns;
    Ok(())
}

/// The packaged modelDescription.xml: the contract text without this project's own
/// attributes, with the ModelStructure they declare written out by index.
pub fn packaged(text: &str, contract: &Contract) -> Result<String, String> {
    let mut out = text.to_string();
    for attribute in OWN_ATTRIBUTES {
        let pattern = format!(" {attribute}=\"");
        while let Some(at) = out.find(&pattern) {
            let value_end = out[at + pattern.len()..]
                .find('"')
                .ok_or_else(|| format!("an unterminated {attribute} attribute"))?;
            out.replace_range(at..at + pattern.len() + value_end + 1, "");
        }
    }
    for v in contract.variables.iter().filter(|v| v.derivative.is_some()) {
        let declaration = format!("<ScalarVariable name=\"{}\"", v.name);
        let at = out
            .find(&declaration)
            .ok_or_else(|| format!("{}: its declaration is not found", v.name))?;
        let real = out[at..]
            .find("<Real")
            .map(|offset| at + offset + "<Real".len())
            .ok_or_else(|| format!("{}: a derivative is a Real", v.name))?;
        out.insert_str(
            real,
            &format!(" derivative=\"{}\"", v.derivative.unwrap_or_default()),
        );
    }
    let placeholder = "<ModelStructure/>";
    if out.matches(placeholder).count() != 1 {
        return Err(format!(
            "the contract must hold exactly one {placeholder}, where the generated ModelStructure goes"
        ));
    }
    let mut structure = String::from("<ModelStructure>\n    <Outputs>\n");
    let write = |structure: &mut String, u: &Unknown| {
        structure.push_str(&format!("      <Unknown index=\"{}\"", u.index));
        if let Some(deps) = &u.dependencies {
            let list: Vec<String> = deps.iter().map(usize::to_string).collect();
            structure.push_str(&format!(" dependencies=\"{}\"", list.join(" ")));
        }
        if let Some(kinds) = &u.dependencies_kind {
            structure.push_str(&format!(" dependenciesKind=\"{kinds}\""));
        }
        structure.push_str("/>\n");
    };
    for u in &contract.outputs {
        write(&mut structure, u);
    }
    structure.push_str("    </Outputs>\n");
    if !contract.derivatives.is_empty() {
        structure.push_str("    <Derivatives>\n");
        for u in &contract.derivatives {
            write(&mut structure, u);
        }
        structure.push_str("    </Derivatives>\n");
    }
    structure.push_str("    <InitialUnknowns>\n");
    for u in &contract.initial_unknowns {
        write(&mut structure, u);
    }
    structure.push_str("    </InitialUnknowns>\n  </ModelStructure>");
    Ok(out.replace(placeholder, &structure))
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

/// Every rule of the contract of the model `model_name`, each a named check; the first broken
/// one is the error.
pub fn check(contract: &Contract, model_name: &str) -> Result<(), String> {
    check_identity(contract, model_name)?;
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
        check_variable(v)?;
    }
    check_states(contract)?;
    check_unknowns(contract, &contract.outputs, "Outputs")?;
    check_unknowns(contract, &contract.derivatives, "Derivatives")?;
    check_unknowns(contract, &contract.initial_unknowns, "InitialUnknowns")?;
    check_structure_lists(contract)?;
    check_log_categories(contract)
}

/// The indices of the continuous states: the variables a derivative names.
fn state_indices(contract: &Contract) -> BTreeSet<usize> {
    contract
        .variables
        .iter()
        .filter_map(|v| v.derivative)
        .collect()
}

/// Model Exchange: declared exactly when there are continuous states, with the same
/// modelIdentifier; each derivative `der(x)` names the state `x`, once, both continuous Reals
/// computed by the FMU; event indicators only with Model Exchange.
fn check_states(contract: &Contract) -> Result<(), String> {
    let derivatives: Vec<&ScalarVariable> = contract
        .variables
        .iter()
        .filter(|v| v.derivative.is_some())
        .collect();
    match (&contract.model_exchange, derivatives.is_empty()) {
        (Some(_), true) => {
            return Err("ModelExchange is declared but no variable is a derivative (der(x) with derivative=\"index of x\")".into())
        }
        (None, false) => {
            return Err(format!(
                "{} is a derivative, but ModelExchange is not declared",
                derivatives[0].name
            ))
        }
        (None, true) if contract.event_indicators != 0 => {
            return Err("numberOfEventIndicators must be 0 without ModelExchange".into())
        }
        (None, true) => return Ok(()),
        // check_identity holds both identifiers to the model's name: one binary.
        (Some(_), false) => {}
    }
    let mut seen = BTreeSet::new();
    for d in derivatives {
        let index = d.derivative.unwrap_or_default();
        let state = contract
            .variables
            .get(index.wrapping_sub(1))
            .ok_or_else(|| {
                format!(
                    "{}: derivative = {index} is out of 1..{}",
                    d.name,
                    contract.variables.len()
                )
            })?;
        if d.name != format!("der({})", state.name) {
            let right = contract
                .variables
                .iter()
                .find(|v| format!("der({})", v.name) == d.name)
                .map_or("no variable of that name".to_string(), |v| {
                    format!("{} is index {}", v.name, v.index)
                });
            return Err(format!(
                "{}: derivative = {index} names {}, not the state its name says ({right})",
                d.name, state.name
            ));
        }
        if !seen.insert(index) {
            return Err(format!("{}: a second derivative of {}", d.name, state.name));
        }
        for v in [d, state] {
            let computed = matches!(v.causality.as_str(), "local" | "output")
                && v.variability == "continuous"
                && v.value_type == "Real"
                && v.initial.as_deref() == Some("calculated");
            if !computed {
                return Err(format!(
                    "{}: a state or derivative is a continuous Real local or output with initial=\"calculated\"",
                    v.name
                ));
            }
        }
        if state.derivative.is_some() {
            return Err(format!("{}: a state cannot be a derivative", state.name));
        }
    }
    Ok(())
}

/// The model identifier (the model's name, so that the binary's name in the FMU is the one its
/// importers look for) and the default experiment.
fn check_identity(contract: &Contract, model_name: &str) -> Result<(), String> {
    let model_exchange = contract
        .model_exchange
        .as_ref()
        .map(|me| me.get("modelIdentifier").cloned().unwrap_or_default());
    let interfaces = [
        ("CoSimulation", contract.model_identifier.clone()),
        ("ModelExchange", model_exchange),
    ];
    for (interface, identifier) in interfaces {
        let Some(identifier) = identifier.or_else(|| {
            // Co-Simulation is always declared; Model Exchange only where the FMU has it.
            (interface == "CoSimulation").then(String::new)
        }) else {
            continue;
        };
        if identifier.is_empty()
            || !identifier
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_')
        {
            return Err(format!(
                "{interface} modelIdentifier \"{identifier}\" must be a non-empty C identifier"
            ));
        }
        if identifier != model_name {
            return Err(format!(
                "{interface} modelIdentifier \"{identifier}\" must be the model's name, {model_name}"
            ));
        }
    }
    if !contract.has_default_experiment {
        return Err("DefaultExperiment is missing".into());
    }
    Ok(())
}

/// One variable: its type, causality and variability, and its start value.
fn check_variable(v: &ScalarVariable) -> Result<(), String> {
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
    if v.causality == "output" && v.start.is_none() && v.initial.as_deref() != Some("calculated") {
        return Err(format!(
            "{}: an output without start must say initial=\"calculated\"",
            v.name
        ));
    }
    check_quantity(v)?;
    check_field(v)?;
    check_start(v)?;
    check_input_range(v)
}

/// A Real input declares its physical range, `min` and `max`, finite and holding its start:
/// the one rule an input's values are checked by (and what keeps a run inside floating point).
fn check_input_range(v: &ScalarVariable) -> Result<(), String> {
    if v.causality != "input" || v.value_type != "Real" {
        return Ok(());
    }
    let bound = |value: &Option<String>, which: &str| -> Result<f64, String> {
        let text = value.as_deref().ok_or_else(|| {
            format!(
                "{}: an input must declare its {which} (its physical range)",
                v.name
            )
        })?;
        text.parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("{}: {which} = {text} is not a finite number", v.name))
    };
    let (min, max) = (bound(&v.min, "min")?, bound(&v.max, "max")?);
    let start = v.start.as_deref().and_then(|s| s.parse::<f64>().ok());
    if min >= max || start.is_some_and(|start| !(min..=max).contains(&start)) {
        return Err(format!(
            "{}: the range min = {min} to max = {max} must be non-empty and hold the start value",
            v.name
        ));
    }
    Ok(())
}

/// A parameter or input says where it is kept (a Rust field path); nothing else does.
fn check_field(v: &ScalarVariable) -> Result<(), String> {
    let settable = matches!(v.causality.as_str(), "parameter" | "input");
    match (&v.field, settable) {
        (None, true) => Err(format!(
            "{}: a {} must say its field (where Settings keeps it)",
            v.name, v.causality
        )),
        (Some(_), false) => Err(format!(
            "{}: only parameters and inputs have a field",
            v.name
        )),
        (Some(path), true) => {
            let identifier = |part: &str| {
                part.chars()
                    .next()
                    .is_some_and(|c| c.is_ascii_lowercase() || c == '_')
                    && part.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            };
            if path.split('.').all(identifier) {
                Ok(())
            } else {
                Err(format!("{}: field {path} is not a Rust field path", v.name))
            }
        }
        (None, false) => Ok(()),
    }
}

/// An output says how it is computed; nothing else does.
fn check_quantity(v: &ScalarVariable) -> Result<(), String> {
    match (v.causality.as_str(), v.quantity.as_deref()) {
        ("output", None) => Err(format!(
            "{}: an output must say its quantity ({})",
            v.name,
            QUANTITIES.join(", ")
        )),
        ("output", Some(q)) if !QUANTITIES.contains(&q) => Err(format!(
            "{}: quantity {q} is none of {}",
            v.name,
            QUANTITIES.join(", ")
        )),
        ("output", Some("state" | "analytic")) if v.value_type != "Real" => Err(format!(
            "{}: a {} quantity is Real",
            v.name,
            v.quantity.as_deref().unwrap_or_default()
        )),
        ("output", _) => Ok(()),
        (_, Some(_)) => Err(format!("{}: only outputs have a quantity", v.name)),
        (_, None) => Ok(()),
    }
}

/// A start value parses as the variable's type.
fn check_start(v: &ScalarVariable) -> Result<(), String> {
    let Some(start) = &v.start else {
        return Ok(());
    };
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
    Ok(())
}

/// The Unknowns of one ModelStructure section: indices in range, each once, depending only on
/// what may be known there.
fn check_unknowns(contract: &Contract, list: &[Unknown], section: &str) -> Result<(), String> {
    let count = contract.variables.len();
    let by_index = |i: usize| contract.variables.get(i.wrapping_sub(1));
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
                "Outputs" | "Derivatives" => {
                    dv.causality == "input"
                        || dv.causality == "independent"
                        || state_indices(contract).contains(d)
                }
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
}

/// Outputs lists exactly the outputs, InitialUnknowns exactly the outputs and calculated
/// parameters, both in ascending order.
fn check_structure_lists(contract: &Contract) -> Result<(), String> {
    let outputs: BTreeSet<usize> = contract.outputs.iter().map(|u| u.index).collect();
    let derivatives: BTreeSet<usize> = contract.derivatives.iter().map(|u| u.index).collect();
    let states = state_indices(contract);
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
        if v.derivative.is_some() != derivatives.contains(&v.index) {
            return Err(format!(
                "ModelStructure/Derivatives must list exactly the derivatives: {}",
                v.name
            ));
        }
        let must_be_initial = is_output
            || v.causality == "calculatedParameter"
            || v.derivative.is_some()
            || states.contains(&v.index);
        if must_be_initial != initial.contains(&v.index) {
            return Err(format!(
                "ModelStructure/InitialUnknowns must list every output, calculatedParameter, state and derivative, and nothing else: {}",
                v.name
            ));
        }
    }
    let sorted = |list: &[Unknown]| list.windows(2).all(|w| w[0].index < w[1].index);
    if !sorted(&contract.outputs)
        || !sorted(&contract.derivatives)
        || !sorted(&contract.initial_unknowns)
    {
        return Err("ModelStructure Unknowns must be in ascending index order".into());
    }
    Ok(())
}

/// The log categories the FMU logs in.
fn check_log_categories(contract: &Contract) -> Result<(), String> {
    for required in ["logStatusError", "logStatusWarning"] {
        if !contract.log_categories.iter().any(|c| c == required) {
            return Err(format!("LogCategories must declare {required}"));
        }
    }
    Ok(())
}
