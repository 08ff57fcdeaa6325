//! The committed modelDescription.xml must agree with the code's variable table, value
//! references, causality, variability, types, units, starts and GUID; the parameter starts
//! are the core's defaults; the table's ranges and the core's validation agree.

arcc::standard_tests!(
    vehicle_dynamics::Mapping,
    "vehicle_dynamics",
    defaults = arcc::dynamics::VehicleParams::DEFAULT,
    ranges coupled [],
);
