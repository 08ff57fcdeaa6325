//! The `arcc_engine` FMU: maps FMI variables onto [`arcc::engine::ArccEngine`], the book's
//! combined cycle (ejector, ram, scram and rocket phases on one fixed geometry). It has every
//! variable of `rocket_engine` under the same name, so a system swaps one for the other by its
//! `source=` alone.

use arcc::engine::arcc::{ArccInputs, Station, Warm};
use arcc::engine::{ArccEngine, ArccParams};
use arcc::fmi2::{Adapter, CoreModel, ModelError, Values, Variable};

mod variables;
pub use variables::{Vr, VARIABLES};

/// The mapping of the variables onto the engine.
pub struct Mapping;

/// The FMU model.
pub type ArccEngineFmu = Adapter<Mapping>;

impl CoreModel for Mapping {
    type Params = ArccParams;
    type Core = (ArccEngine, Warm);
    const MODEL_IDENTIFIER: &'static str = "arcc_engine";
    const GUID: &'static str = "{8a41c6d2-93b7-4e05-b1f8-2d6e7c90a4b3}";
    const DESCRIPTION: &'static str = "The ARCC engine: LO2/LH2 strut rockets in a constant-area underbody duct as ejector, ram, scram and rocket, on one fixed geometry";
    const DEFAULT_EXPERIMENT: (f64, f64) = (10.0, 0.1);

    fn variables() -> &'static [Variable] {
        VARIABLES
    }

    fn params(v: &Values) -> ArccParams {
        arcc::read_fields! { v, Vr, ArccParams {
            ramp_angle_rad, ramp_length_m, capture_width_m, capture_height_m, strut_count,
            strut_blockage_m2, strut_drag_coefficient, rocket_throat_area_m2,
            rocket_expansion_ratio, chamber_pressure_max_pa, chamber_pressure_min_pa,
            mixing_length_m, combustor_length_m, nozzle_ramp_angle_rad, nozzle_ramp_length_m,
            nozzle_ramp_start_aft_of_cg_m, thrust_offset_m, wall_roughness_m, wall_temperature_k,
            heat_release_shape, inlet_subsonic_recovery, airbreathing_q_min_pa,
        } }
    }

    fn build(p: &ArccParams, _: &Values, _: f64) -> Result<(ArccEngine, Warm), ModelError> {
        // The dispersion factors thrust_scale and isp_scale are FMU-level parameters; their
        // range is the variable table's, which fmi2SetReal enforces.
        Ok((ArccEngine::new(*p)?, Warm::default()))
    }

    fn outputs((engine, warm): &mut (ArccEngine, Warm), v: &mut Values) -> Result<(), ModelError> {
        // Empty tanks (from vehicle_dynamics): the engine gives nothing, whatever the throttle.
        let throttle = if v.boolean(Vr::propellant_exhausted) {
            0.0
        } else {
            v.real(Vr::throttle)
        };
        let x = ArccInputs {
            mach: v.real(Vr::mach),
            ambient_pressure_pa: v.real(Vr::ambient_pressure_pa),
            ambient_temperature_k: v.real(Vr::ambient_temperature_k),
            alpha_rad: v.real(Vr::alpha_rad),
            throttle,
            mixture_ratio: v.real(Vr::mixture_ratio),
            duct_equivalence_ratio: v.real(Vr::duct_equivalence_ratio),
        };
        let o = engine
            .evaluate(&x, warm)?
            .dispersed(v.real(Vr::thrust_scale), v.real(Vr::isp_scale));
        arcc::write_fields! { v, o, Vr, [
            thrust_axial_n, thrust_normal_n, thrust_moment_nm, propellant_flow_kg_s, lox_flow_kg_s,
            lh2_flow_kg_s, air_flow_kg_s, specific_impulse_s, thrust_augmentation,
            chamber_pressure_pa, nozzle_exit_pressure_ratio, nozzle_exit_mach, nozzle_separated,
        ] }
        v.set_integer(Vr::operating_phase, o.operating_phase as i32);
        v.set_real(Vr::min_throttle, engine.min_throttle());
        let st = &o.stations;
        let put = |v: &mut Values, s: &Station, p: Vr, t: Vr, m: Vr| {
            v.set_real(p, s.p_pa);
            v.set_real(t, s.t_k);
            v.set_real(m, s.mach);
        };
        put(
            v,
            &st[0],
            Vr::station_1_pressure_pa,
            Vr::station_1_temperature_k,
            Vr::station_1_mach,
        );
        put(
            v,
            &st[2],
            Vr::station_2_pressure_pa,
            Vr::station_2_temperature_k,
            Vr::station_2_mach,
        );
        put(
            v,
            &st[3],
            Vr::station_3_pressure_pa,
            Vr::station_3_temperature_k,
            Vr::station_3_mach,
        );
        put(
            v,
            &st[5],
            Vr::station_4_pressure_pa,
            Vr::station_4_temperature_k,
            Vr::station_4_mach,
        );
        put(
            v,
            &st[6],
            Vr::station_5_pressure_pa,
            Vr::station_5_temperature_k,
            Vr::station_5_mach,
        );
        put(
            v,
            &st[7],
            Vr::station_e_pressure_pa,
            Vr::station_e_temperature_k,
            Vr::station_e_mach,
        );
        Ok(())
    }
}

arcc::export_fmi2!(ArccEngineFmu);
arcc::export_fmi3!(ArccEngineFmu);
