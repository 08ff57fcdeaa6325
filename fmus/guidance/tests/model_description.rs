//! The committed modelDescription.xml must agree with the code's variable table, value
//! references, causality, variability, types, units, starts and GUID; the parameter starts
//! must be the core's defaults.

use arcc::fmi2::{description, Model, Values};
use arcc::guidance::GuidanceParams;
use guidance::GuidanceFmu as M;

const ID: &str = "guidance";

#[test]
fn model_description_matches_code() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    arcc::fmi2::description::check_committed::<M>(&root, ID);
}

#[test]
fn parameter_starts_are_the_core_defaults() {
    let values = Values::from_table(M::variables());
    assert_eq!(guidance::params(&values), GuidanceParams::default());
}

#[test]
fn documentation_page_lists_every_variable() {
    let html = description::documentation_html::<M>();
    for v in guidance::VARIABLES {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
}

#[test]
fn impossible_target_fails_initialization_naming_the_parameter() {
    use arcc::fmi2::ModelError;
    let mut values = Values::from_table(M::variables());
    values.set_real(guidance::Vr::target_periapsis_altitude_m, 500e3);
    let Err(err) = M::new().initialize(&values, 0.0) else {
        panic!("must fail")
    };
    assert!(
        matches!(&err, ModelError::Error(m) if m.contains("target_periapsis_altitude_m")),
        "{err:?}"
    );
    let mut values = Values::from_table(M::variables());
    values.set_real(guidance::Vr::target_inclination_rad, 0.2);
    let Err(err) = M::new().initialize(&values, 0.0) else {
        panic!("must fail")
    };
    assert!(
        matches!(&err, ModelError::Error(m) if m.contains("target_inclination_rad")),
        "{err:?}"
    );
}
