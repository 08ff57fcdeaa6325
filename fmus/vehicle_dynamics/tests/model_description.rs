//! The committed modelDescription.xml must agree with the code's variable table, value
//! references, causality, variability, types, units, starts and GUID. Writes the
//! documentation page that packaging puts into the FMU.

use arcc::fmi2::description;
use vehicle_dynamics::VehicleDynamics as M;

const ID: &str = "vehicle_dynamics";

#[test]
fn model_description_matches_code() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    arcc::fmi2::description::check_committed::<M>(&root, ID);
}

#[test]
fn documentation_page_is_written() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let path = arcc::packaging::doc_path(&root, ID);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let html = description::documentation_html::<M>();
    assert!(html.contains("thrust_axial_n"));
    std::fs::write(&path, html).unwrap();
}
