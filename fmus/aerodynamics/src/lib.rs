//! The `aerodynamics` FMU: the FMI 2.0 co-simulation face of [`arcc::aero`]. This crate only
//! declares the variables and maps them onto the physics core.
//!
//! Every output depends directly on the inputs of the same instant (direct feedthrough, no
//! state): `update_outputs` evaluates the core, `do_step` has nothing to advance.

use arcc::aero::{friction, Aerodynamics, FlightCondition, Vehicle};
use arcc::fmi2::{Model, ModelError, Values};
use serde::{Deserialize, Serialize};

arcc::fmi2_variables! {
    mach: Real, Input, Continuous, "", start Some(0.0), min 0.0, max 40.0, "Free-stream Mach number";
    dynamic_pressure_pa: Real, Input, Continuous, "Pa", start Some(0.0), min 0.0, "Free-stream dynamic pressure";
    ambient_density_kg_m3: Real, Input, Continuous, "kg/m3", start Some(1.225), min 0.0, "Free-stream density, for the Reynolds number";
    ambient_temperature_k: Real, Input, Continuous, "K", start Some(288.15), min 1.0, "Free-stream static temperature, for viscosity and the skin-friction reference temperature";
    speed_m_s: Real, Input, Continuous, "m/s", start Some(0.0), min 0.0, "Earth-relative airspeed, for the Reynolds number";
    alpha_rad: Real, Input, Continuous, "rad", start Some(0.0), min -std::f64::consts::FRAC_PI_2, max std::f64::consts::FRAC_PI_2, "Angle of attack";
    elevon_rad: Real, Input, Continuous, "rad", start Some(0.0), min -arcc::aero::ELEVON_MAX_RAD, max arcc::aero::ELEVON_MAX_RAD, "Elevon deflection, trailing edge down positive";
    nozzle_exit_pressure_ratio: Real, Input, Continuous, "", start Some(0.0), min 0.0, "Nozzle exit static pressure over ambient pressure (0: engine off)";
    nozzle_exit_mach: Real, Input, Continuous, "", start Some(0.0), min 0.0, "Nozzle exit Mach number (below 1: no plume)";
    lift_n: Real, Output, Continuous, "N", start None, "Lift, normal to the free stream in the pitch plane, upward positive", deps [mach, dynamic_pressure_pa, ambient_density_kg_m3, ambient_temperature_k, speed_m_s, alpha_rad, elevon_rad, nozzle_exit_pressure_ratio, nozzle_exit_mach];
    drag_n: Real, Output, Continuous, "N", start None, "Drag, along the free stream, rearward positive", deps [mach, dynamic_pressure_pa, ambient_density_kg_m3, ambient_temperature_k, speed_m_s, alpha_rad, elevon_rad, nozzle_exit_pressure_ratio, nozzle_exit_mach];
    aero_moment_nm: Real, Output, Continuous, "N.m", start None, "Aerodynamic pitching moment about the centre of gravity, nose-up positive", deps [mach, dynamic_pressure_pa, ambient_density_kg_m3, ambient_temperature_k, speed_m_s, alpha_rad, elevon_rad, nozzle_exit_pressure_ratio, nozzle_exit_mach];
    lift_coefficient: Real, Output, Continuous, "", start None, "Lift coefficient on reference_area_m2", deps [mach, ambient_density_kg_m3, ambient_temperature_k, speed_m_s, alpha_rad, elevon_rad, nozzle_exit_pressure_ratio, nozzle_exit_mach];
    drag_coefficient: Real, Output, Continuous, "", start None, "Drag coefficient on reference_area_m2", deps [mach, ambient_density_kg_m3, ambient_temperature_k, speed_m_s, alpha_rad, elevon_rad, nozzle_exit_pressure_ratio, nozzle_exit_mach];
    moment_coefficient: Real, Output, Continuous, "", start None, "Pitching-moment coefficient about the cg on reference_area_m2 and reference_length_m", deps [mach, ambient_density_kg_m3, ambient_temperature_k, speed_m_s, alpha_rad, elevon_rad, nozzle_exit_pressure_ratio, nozzle_exit_mach];
    lift_to_drag: Real, Output, Continuous, "", start None, "Lift over drag", deps [mach, ambient_density_kg_m3, ambient_temperature_k, speed_m_s, alpha_rad, elevon_rad, nozzle_exit_pressure_ratio, nozzle_exit_mach];
    reference_area_m2: Real, Parameter, Fixed, "m2", start Some(780.0), min 1.0, "Reference (planform) area of the delta with body";
    reference_length_m: Real, Parameter, Fixed, "m", start Some(65.0), min 1.0, "Body length: reference length of Cm and of the Reynolds number";
    span_m: Real, Parameter, Fixed, "m", start Some(30.0), min 0.1, "Wing span (root chord 2 S / b ends at the base)";
    volume_m3: Real, Parameter, Fixed, "m3", start Some(2400.0), min 0.0, "Internal volume, for the supersonic thickness wave drag";
    wave_drag_factor: Real, Parameter, Fixed, "", start Some(1.4), min 0.1, "Wave drag over the Sears-Haack body's";
    wetted_area_ratio: Real, Parameter, Fixed, "", start Some(2.4), min 0.1, "Wetted area over reference area";
    friction_form_factor: Real, Parameter, Fixed, "", start Some(1.25), min 0.1, "Form factor and excrescence allowance on skin friction";
    base_area_m2: Real, Parameter, Fixed, "m2", start Some(15.0), min 0.0, "Base area";
    nose_radius_m: Real, Parameter, Fixed, "m", start Some(0.5), min 0.0, "Nose-cap radius";
    ramp_angle_rad: Real, Parameter, Fixed, "rad", start Some(0.10471975511965977), min 0.0, max 0.6, "Forebody (inlet) compression-ramp angle";
    ramp_area_fraction: Real, Parameter, Fixed, "", start Some(0.25), min 0.0, max 1.0, "Fraction of the planform under the forebody ramp";
    nozzle_ramp_angle_rad: Real, Parameter, Fixed, "rad", start Some(0.2792526803190927), min 0.0, max 0.6, "External-nozzle ramp angle of the aft underbody";
    nozzle_area_fraction: Real, Parameter, Fixed, "", start Some(0.2), min 0.0, max 1.0, "Fraction of the planform under the external nozzle ramp";
    elevon_area_m2: Real, Parameter, Fixed, "m2", start Some(60.0), min 0.0, "Total elevon area, both sides";
    elevon_span_m: Real, Parameter, Fixed, "m", start Some(15.0), min 0.0, "Total elevon span, both sides (hinge line one chord ahead of the base)";
    elevon_chord_ratio: Real, Parameter, Fixed, "", start Some(0.25), min 0.0, max 1.0, "Elevon chord over local wing chord (subsonic flap effectiveness)";
    jet_interference_factor: Real, Parameter, Fixed, "", start Some(0.5), min 0.0, "Share of the plume boundary pressure felt on the nozzle ramp";
    wall_temperature_max_k: Real, Parameter, Fixed, "K", start Some(1500.0), min 1.0, "Highest wall temperature of the radiation-cooled skin";
    cg_m: Real, Parameter, Fixed, "m", start Some(41.5), min 0.0, "Centre of gravity, aft of the nose";
}

/// The aerodynamics model behind the FMU.
#[derive(Clone, Serialize, Deserialize)]
pub struct AeroModel {
    /// The evaluated vehicle, built from the parameters at initialization.
    aero: Option<Aerodynamics>,
}

fn vehicle_from(v: &Values) -> Vehicle {
    Vehicle {
        reference_area_m2: v.real(Vr::reference_area_m2),
        reference_length_m: v.real(Vr::reference_length_m),
        span_m: v.real(Vr::span_m),
        volume_m3: v.real(Vr::volume_m3),
        wave_drag_factor: v.real(Vr::wave_drag_factor),
        wetted_area_ratio: v.real(Vr::wetted_area_ratio),
        friction_form_factor: v.real(Vr::friction_form_factor),
        base_area_m2: v.real(Vr::base_area_m2),
        nose_radius_m: v.real(Vr::nose_radius_m),
        ramp_angle_rad: v.real(Vr::ramp_angle_rad),
        ramp_area_fraction: v.real(Vr::ramp_area_fraction),
        nozzle_ramp_angle_rad: v.real(Vr::nozzle_ramp_angle_rad),
        nozzle_area_fraction: v.real(Vr::nozzle_area_fraction),
        elevon_area_m2: v.real(Vr::elevon_area_m2),
        elevon_span_m: v.real(Vr::elevon_span_m),
        elevon_chord_ratio: v.real(Vr::elevon_chord_ratio),
        jet_interference_factor: v.real(Vr::jet_interference_factor),
        wall_temperature_max_k: v.real(Vr::wall_temperature_max_k),
        cg_m: v.real(Vr::cg_m),
    }
}

impl Model for AeroModel {
    const MODEL_IDENTIFIER: &'static str = "aerodynamics";
    const GUID: &'static str = "{5d1c3a52-7f0e-4b8e-9a57-ae20d9a3c004}";
    const DESCRIPTION: &'static str = "Aerodynamics of the ARCC propulsive lifting body from subsonic to hypersonic flow (Polhamus, Ackeret, tangent wedge), with turbulent compressible skin friction, base drag, elevon and nozzle jet interference";
    const DEFAULT_EXPERIMENT: (f64, f64) = (10.0, 0.1);

    fn variables() -> &'static [arcc::fmi2::Variable] {
        VARIABLES
    }

    fn new() -> Self {
        Self { aero: None }
    }

    fn initialize(&mut self, values: &Values, _start_time_s: f64) -> Result<(), ModelError> {
        let aero = Aerodynamics::new(vehicle_from(values))
            .map_err(|e| ModelError::Error(e.to_string()))?;
        self.aero = Some(aero);
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        let Some(aero) = self.aero else {
            return Err(ModelError::Error(
                "aerodynamics evaluated before initialization".into(),
            ));
        };
        let length_m = aero.vehicle().reference_length_m;
        let te = v.real(Vr::ambient_temperature_k);
        let re = friction::reynolds_number(
            v.real(Vr::ambient_density_kg_m3),
            v.real(Vr::speed_m_s),
            length_m,
            te,
        );
        let cond = FlightCondition {
            mach: v.real(Vr::mach),
            alpha_rad: v.real(Vr::alpha_rad),
            elevon_rad: v.real(Vr::elevon_rad),
            ambient_temperature_k: te,
            reynolds_number: re,
            nozzle_exit_pressure_ratio: v.real(Vr::nozzle_exit_pressure_ratio),
            nozzle_exit_mach: v.real(Vr::nozzle_exit_mach),
        };
        let err = |e: arcc::aero::AeroError| ModelError::Error(e.to_string());
        let k = aero.evaluate(&cond).map_err(err)?;
        let f = aero
            .forces(&k, v.real(Vr::dynamic_pressure_pa))
            .map_err(err)?;
        v.set_real(Vr::lift_n, f.lift_n);
        v.set_real(Vr::drag_n, f.drag_n);
        v.set_real(Vr::aero_moment_nm, f.moment_nm);
        v.set_real(Vr::lift_coefficient, k.cl);
        v.set_real(Vr::drag_coefficient, k.cd);
        v.set_real(Vr::moment_coefficient, k.cm);
        v.set_real(Vr::lift_to_drag, k.lift_to_drag());
        Ok(())
    }

    fn do_step(&mut self, _values: &Values, _time_s: f64, _step_s: f64) -> Result<(), ModelError> {
        Ok(())
    }
}

arcc::export_fmi2!(AeroModel);
