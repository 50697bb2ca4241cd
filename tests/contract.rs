//! The contract checker of `build.rs` (build/contract.rs) on malformed contracts, each one
//! edit away from the real one: every edit is refused with a message naming what is wrong.
//! The real contract is accepted, and its packaged form reads back as the same structure.

#[path = "../build/contract.rs"]
#[allow(dead_code, unreachable_pub)]
mod contract;

const REAL: &str = include_str!("../modelDescription/QuarterCar.xml");

fn refusal(text: &str) -> String {
    match contract::parse(text).and_then(|c| contract::check(&c, "QuarterCar")) {
        Ok(()) => panic!("accepted a malformed contract"),
        Err(message) => message,
    }
}

/// The real contract with the first `from` replaced by `to` (which must occur).
fn edited(from: &str, to: &str) -> String {
    assert!(REAL.contains(from), "the contract has no {from:?}");
    REAL.replacen(from, to, 1)
}

#[test]
fn the_real_contract_is_accepted_and_its_packaged_form_reads_back() {
    let parsed = contract::parse(REAL).expect("parses");
    contract::check(&parsed, "QuarterCar").expect("valid");
    let packaged = contract::packaged(REAL, &parsed).expect("packages");
    for attribute in contract::OWN_ATTRIBUTES {
        assert!(
            !packaged.contains(&format!(" {attribute}=\"")),
            "{attribute} reached the packaged file"
        );
    }
    let reread = contract::parse(&packaged).expect("the packaged file parses");
    assert_eq!(reread.outputs, parsed.outputs);
    assert_eq!(reread.derivatives, parsed.derivatives);
    assert_eq!(reread.initial_unknowns, parsed.initial_unknowns);
    // By index: tireDynamicLoad depends on zg and the states of the wheel and the road, as
    // declared by name; der(state.wheelDisplacement) names its state by FMI's index.
    let index_of = |name: &str| {
        parsed
            .variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.index)
            .unwrap()
    };
    let load = parsed
        .outputs
        .iter()
        .find(|u| u.index == index_of("tireDynamicLoad"))
        .unwrap();
    let expected = [
        "zg",
        "state.wheelDisplacement",
        "state.roadNoise",
        "state.roadDisplacement",
        "state.roadPosition",
    ]
    .map(index_of);
    assert_eq!(load.dependencies, Some(expected.to_vec()));
    let derivative = reread
        .variables
        .iter()
        .find(|v| v.name == "der(state.wheelDisplacement)")
        .unwrap();
    assert_eq!(
        derivative.derivative,
        Some(index_of("state.wheelDisplacement"))
    );
    assert_eq!(reread.event_indicators, 6);
}

#[test]
fn inserting_a_variable_shifts_no_dependency() {
    // A new parameter before every other variable moves every index by one.
    let inserted = edited(
        "  <ModelVariables>\n",
        "  <ModelVariables>\n    <ScalarVariable name=\"extra\" valueReference=\"999\" causality=\"parameter\" variability=\"fixed\" field=\"zg_m\"><Real start=\"0\"/></ScalarVariable>\n",
    );
    let before = contract::parse(REAL).unwrap();
    let after = contract::parse(&inserted).unwrap();
    contract::check(&after, "QuarterCar").expect("still valid");
    let names = |c: &contract::Contract, deps: &Option<Vec<usize>>| -> Vec<String> {
        deps.iter()
            .flatten()
            .map(|&i| c.variables[i - 1].name.clone())
            .collect()
    };
    let pairs = before
        .initial_unknowns
        .iter()
        .zip(&after.initial_unknowns)
        .chain(before.outputs.iter().zip(&after.outputs))
        .chain(before.derivatives.iter().zip(&after.derivatives));
    for (old, new) in pairs {
        assert_eq!(new.index, old.index + 1);
        assert_eq!(
            names(&after, &new.dependencies),
            names(&before, &old.dependencies)
        );
    }
    // Each derivative still names its own state.
    for v in after.variables.iter().filter(|v| v.derivative.is_some()) {
        let state = &after.variables[v.derivative.unwrap() - 1];
        assert_eq!(v.name, format!("der({})", state.name));
    }
}

#[test]
fn malformed_structure_declarations_are_refused_by_name() {
    const LOAD: &str = "dependsOn=\"zg state.wheelDisplacement state.roadNoise state.roadDisplacement state.roadPosition\" ";
    let cases: [(&str, &str, &str); 14] = [
        (
            "dependsOn=\"zg state.wheelDisplacement",
            "dependsOn=\"zgg state.wheelDisplacement",
            "dependsOn names zgg, which is not a variable",
        ),
        (
            LOAD,
            "",
            "tireDynamicLoad: an output or a derivative must say dependsOn",
        ),
        (
            "dependsOnKind=\"discrete discrete discrete discrete dependent\"",
            "dependsOnKind=\"fixed fixed\"",
            "not one entry per dependency",
        ),
        (
            "initiallyDependsOn=\"road.class road.GqCustom\"",
            "",
            "road.Gq: an output or calculatedParameter must say initiallyDependsOn",
        ),
        (
            "dependsOn=\"zg state.wheelDisplacement",
            "dependsOn=\"m1 state.wheelDisplacement",
            "tireDynamicLoad depends on m1, which is not a known there",
        ),
        // Model Exchange: derivatives by name, depending on states and inputs only.
        (
            "name=\"der(state.roadNoise)\"",
            "name=\"der(state.roadNoyse)\"",
            "der(state.roadNoyse): there is no variable state.roadNoyse to be its state",
        ),
        (
            "dependsOn=\"state.roadNoise speed\"",
            "dependsOn=\"state.roadNoise road.dx\"",
            "der(state.roadNoise) depends on road.dx, which is not a known there",
        ),
        (
            "name=\"der(state.roadNoise)\"",
            "name=\"der(m1)\"",
            "m1: a state or derivative is a continuous Real local or output with initial=\"calculated\"",
        ),
        (
            "<Real unit=\"m\" nominal=\"0.01\"/></ScalarVariable>\n    <ScalarVariable name=\"state.wheelVelocity\"",
            "<Real unit=\"m\" derivative=\"3\" nominal=\"0.01\"/></ScalarVariable>\n    <ScalarVariable name=\"state.wheelVelocity\"",
            "leave derivative out",
        ),
        (
            "numberOfEventIndicators=\"6\"",
            "numberOfEventIndicators=\"two\"",
            "numberOfEventIndicators = two",
        ),
        (
            "quantity=\"analytic\"",
            "quantity=\"guess\"",
            "quantity guess is none of",
        ),
        (
            "field=\"suspension.unsprung_mass_kg\"",
            "",
            "m1: a parameter must say its field",
        ),
        (
            "field=\"suspension.unsprung_mass_kg\"",
            "field=\"suspension.1kg\"",
            "is not a Rust field path",
        ),
        (
            "<ModelStructure/>",
            "<ModelStructure><Outputs><Unknown index=\"20\"/></Outputs></ModelStructure>",
            "leave it empty",
        ),
    ];
    for (from, to, expected) in cases {
        let message = refusal(&edited(from, to));
        assert!(
            message.contains(expected),
            "{from:?} -> {to:?}: {message:?} does not say {expected:?}"
        );
    }
    // Own attributes where they do not belong.
    let on_parameter = edited(
        "name=\"m1\" valueReference=\"1\"",
        "name=\"m1\" quantity=\"state\" valueReference=\"1\"",
    );
    assert!(refusal(&on_parameter).contains("m1: only outputs have a quantity"));
    let depends = edited(
        "name=\"m1\" valueReference=\"1\"",
        "name=\"m1\" dependsOn=\"\" valueReference=\"1\"",
    );
    assert!(refusal(&depends).contains("m1: only outputs and derivatives have dependsOn"));
    // Model Exchange declared without states, or states without Model Exchange.
    let cs_only = REAL.replacen("<ModelExchange", "<Other", 1);
    assert!(refusal(&cs_only).contains("is a derivative, but ModelExchange is not declared"));
    let me_identifier = edited(
        "<ModelExchange\n    modelIdentifier=\"QuarterCar\"",
        "<ModelExchange\n    modelIdentifier=\"Other\"",
    );
    assert!(refusal(&me_identifier)
        .contains("ModelExchange modelIdentifier \"Other\" must be the model's name"));
}

/// The fuzzer's finding (`fuzz/corpus/contract_checker/dfb5741b…`): a contract whose
/// modelIdentifier is a valid C identifier but not the model's name passed the checker the
/// fuzz target runs, while the build refused it. One checker now holds the rule.
#[test]
fn a_model_identifier_other_than_the_models_name_is_refused() {
    let message = refusal(&edited(
        "<CoSimulation\n    modelIdentifier=\"QuarterCar\"",
        "<CoSimulation\n    modelIdentifier=\"Qua\"",
    ));
    assert!(
        message.contains("modelIdentifier \"Qua\" must be the model's name, QuarterCar"),
        "{message}"
    );
}

/// Every Real input declares its physical range: the one rule its values are checked by.
#[test]
fn an_input_without_its_range_is_refused() {
    let message = refusal(&edited(
        "<Real unit=\"m\" start=\"0\" min=\"-10000\" max=\"10000\"/>",
        "<Real unit=\"m\" start=\"0\" max=\"10000\"/>",
    ));
    assert!(
        message.contains("zg: an input must declare its min"),
        "{message}"
    );
    let message = refusal(&edited(
        "<Real unit=\"m\" start=\"0\" min=\"-10000\" max=\"10000\"/>",
        "<Real unit=\"m\" start=\"0\" min=\"1\" max=\"10000\"/>",
    ));
    assert!(
        message.contains("must be non-empty and hold the start"),
        "{message}"
    );
}

#[test]
fn the_contract_starts_the_corner_with_the_assumed_stops_and_the_unilateral_tire() {
    use quartercar::fmi2::quarter_car::settings::Settings;
    use quartercar::model::StopParameters;
    let suspension = Settings::default().model_suspension();
    assert_eq!(suspension.stops, StopParameters::ASSUMED);
    assert!(suspension.unilateral_tire);
    assert!(suspension.has_bump_stop() && suspension.has_rebound_stop());
}
