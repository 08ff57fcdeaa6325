//! The committed modelDescription.xml agrees with the code; the parameter starts are the
//! core's defaults; the documentation page lists every variable; the table's ranges and the
//! core's validation agree (the strut passage couples the duct, strut and rocket sizes; A_e/A* ≤ 400 couples the
//! nozzle ramp with the rockets).

arcc::standard_tests!(
    arcc_engine::Mapping,
    "arcc_engine",
    defaults = arcc::engine::ArccParams::DEFAULT,
    ranges coupled [
        chamber_pressure_max_pa, chamber_pressure_min_pa, capture_width_m, capture_height_m,
        strut_count, strut_blockage_m2, rocket_throat_area_m2, rocket_expansion_ratio,
        nozzle_ramp_angle_rad, nozzle_ramp_length_m,
    ],
);
