//! The committed modelDescription.xml agrees with the code; the parameter starts are the
//! core's defaults; the documentation page lists every variable; the table's ranges and the
//! core's validation agree.

arcc::standard_tests!(
    rocket_engine::Mapping,
    "rocket_engine",
    defaults = arcc::engine::RocketEngineParams::DEFAULT,
    ranges coupled [chamber_pressure_max_pa, chamber_pressure_min_pa],
);
