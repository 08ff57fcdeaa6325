//! The committed `modeldescriptions/aerodynamics.xml` must agree with the code
//! (`ARCC_BLESS=1` rewrites it); the documentation page lists every variable; the parameter
//! starts are the core's defaults; the table's ranges and the core's validation agree.

arcc::standard_tests!(
    aerodynamics::Mapping,
    "aerodynamics",
    defaults = arcc::aero::Vehicle::DEFAULT,
    ranges coupled [reference_area_m2, reference_length_m, span_m, elevon_span_m, ramp_area_fraction, nozzle_area_fraction],
);
