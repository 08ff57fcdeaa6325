//! The committed `modeldescriptions/aerodynamics.xml` must agree with the code
//! (`ARCC_BLESS=1` rewrites it), and the documentation page lists every variable.

use aerodynamics::AeroModel;
use arcc::fmi2::description::{check_committed, documentation_html};
use std::path::Path;

#[test]
fn model_description_matches_code() {
    check_committed::<AeroModel>(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../.."),
        "aerodynamics",
    );
}

#[test]
fn documentation_page_lists_every_variable() {
    let html = documentation_html::<AeroModel>();
    for v in aerodynamics::VARIABLES {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
}
