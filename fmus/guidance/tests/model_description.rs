//! The committed modelDescription.xml must agree with the code's variable table, value
//! references, causality, variability, types, units, starts and GUID; the parameter starts
//! must be the core's defaults; an impossible target fails initialization by name.

use arcc::fmi2::{Model, Values};
use guidance::GuidanceFmu as M;

arcc::standard_tests!(
    guidance::Mapping,
    "guidance",
    defaults = arcc::guidance::GuidanceParams::DEFAULT,
    ranges coupled [],
);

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
