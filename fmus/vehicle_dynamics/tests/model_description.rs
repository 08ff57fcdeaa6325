//! The committed modelDescription.xml must agree with the code's variable table, value
//! references, causality, variability, types, units, starts and GUID.

use arcc::fmi2::description;
use vehicle_dynamics::VehicleDynamics as M;

const ID: &str = "vehicle_dynamics";

#[test]
fn model_description_matches_code() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    arcc::fmi2::description::check_committed::<M>(&root, ID);
}

#[test]
fn documentation_page_lists_every_variable_with_its_unit() {
    let html = description::documentation_html::<M>();
    for v in vehicle_dynamics::VARIABLES {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
    assert!(html.contains("<td>kg.m2</td>"));
}
