//! The committed `modeldescriptions/aerodynamics.xml` must equal the one the code renders
//! (`ARCC_BLESS=1` rewrites it); the documentation page is written for packaging.

use aerodynamics::AeroModel;
use arcc::fmi2::description::{documentation_html, model_description};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .parent()
        .unwrap()
}

#[test]
fn regress_model_description_matches_code() {
    let xml = model_description::<AeroModel>();
    let path = root().join("modeldescriptions").join("aerodynamics.xml");
    if std::env::var("ARCC_BLESS").as_deref() == Ok("1") {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &xml).unwrap();
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (run with ARCC_BLESS=1 to write it)",
            path.display()
        )
    });
    assert_eq!(
        committed, xml,
        "modeldescriptions/aerodynamics.xml is stale: run with ARCC_BLESS=1"
    );
}

#[test]
fn documentation_page_is_written() {
    let doc = arcc::packaging::doc_path(root(), "aerodynamics");
    std::fs::create_dir_all(doc.parent().unwrap()).unwrap();
    std::fs::write(&doc, documentation_html::<AeroModel>()).unwrap();
    assert!(doc.is_file());
}
