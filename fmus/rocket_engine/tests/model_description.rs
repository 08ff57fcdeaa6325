//! The committed modelDescription.xml agrees with the code; the parameter starts are the
//! core's defaults; the documentation page lists every variable.

use arcc::engine::RocketEngineParams;
use arcc::fmi2::{description, Model, Values};
use rocket_engine::RocketEngineFmu as M;

#[test]
fn model_description_matches_code() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    description::check_committed::<M>(&root, "rocket_engine");
}

#[test]
fn parameter_starts_are_the_core_defaults() {
    let values = Values::from_table(M::variables());
    assert_eq!(
        rocket_engine::params(&values),
        RocketEngineParams::default()
    );
}

#[test]
fn documentation_page_lists_every_variable() {
    let html = description::documentation_html::<M>();
    for v in rocket_engine::VARIABLES {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
}
