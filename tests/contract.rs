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
    assert_eq!(reread.initial_unknowns, parsed.initial_unknowns);
    // By index: tireDynamicLoad depends on zg, as declared by name.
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
    assert_eq!(load.dependencies, Some(vec![index_of("zg")]));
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
    for (old, new) in before.initial_unknowns.iter().zip(&after.initial_unknowns) {
        assert_eq!(new.index, old.index + 1);
        assert_eq!(
            names(&after, &new.dependencies),
            names(&before, &old.dependencies)
        );
    }
}

#[test]
fn malformed_structure_declarations_are_refused_by_name() {
    let cases: [(&str, &str, &str); 9] = [
        (
            "dependsOn=\"zg\" dependsOnKind=\"fixed\"",
            "dependsOn=\"zgg\" dependsOnKind=\"fixed\"",
            "dependsOn names zgg, which is not a variable",
        ),
        (
            "dependsOn=\"zg\" dependsOnKind=\"fixed\"",
            "dependsOnKind=\"fixed\"",
            "tireDynamicLoad: an output must say dependsOn",
        ),
        (
            "dependsOn=\"zg\" dependsOnKind=\"fixed\"",
            "dependsOn=\"zg\" dependsOnKind=\"fixed fixed\"",
            "not one entry per dependency",
        ),
        (
            "initiallyDependsOn=\"road.class road.GqCustom\"",
            "",
            "road.Gq: an output or calculatedParameter must say initiallyDependsOn",
        ),
        (
            "dependsOn=\"zg\" dependsOnKind=\"fixed\"",
            "dependsOn=\"m1\" dependsOnKind=\"fixed\"",
            "tireDynamicLoad depends on m1, which is not a known there",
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
    assert!(refusal(&depends).contains("m1: only outputs have dependsOn"));
}

/// The fuzzer's finding (`fuzz/corpus/contract_checker/dfb5741b…`): a contract whose
/// modelIdentifier is a valid C identifier but not the model's name passed the checker the
/// fuzz target runs, while the build refused it. One checker now holds the rule.
#[test]
fn a_model_identifier_other_than_the_models_name_is_refused() {
    let message = refusal(&edited(
        "modelIdentifier=\"QuarterCar\"",
        "modelIdentifier=\"Qua\"",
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
