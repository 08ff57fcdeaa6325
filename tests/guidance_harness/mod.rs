//! The in-process test harness of guidance: the guidance core flies the vehicle_dynamics
//! core with a constant-Isp rocket and a simple lifting-body aero model (lift-curve slope,
//! parabolic drag, static stability and elevon power). The exchange mimics a Gauss-Seidel
//! co-simulation with guidance after the dynamics: the commands guidance computes from the
//! state at t_k act over [t_{k+1}, t_{k+2}].
#![allow(dead_code)]

use arcc::constants::G0_M_S2;
use arcc::dynamics::{Navigation, Vehicle, VehicleInputs, VehicleParams};
use arcc::guidance::{Guidance, GuidanceInputs, GuidanceOutputs, GuidanceParams, Phase};

/// The test vehicle: a pure rocket with a lifting body.
#[derive(Clone, Copy, Debug)]
pub struct TestVehicle {
    /// Full-throttle thrust (N).
    pub thrust_n: f64,
    /// Specific impulse (s).
    pub isp_s: f64,
    /// Dry mass (kg).
    pub dry_mass_kg: f64,
    /// Propellant (kg).
    pub propellant_kg: f64,
    /// Reference area (m²).
    pub area_m2: f64,
    /// Reference length (m).
    pub length_m: f64,
    /// Lift-curve slope (1/rad).
    pub cl_alpha: f64,
    /// Drag multiplier on the whole polar.
    pub drag_scale: f64,
    /// Static stability Cm_α (1/rad).
    pub cm_alpha: f64,
    /// Elevon power Cm_δ (1/rad).
    pub cm_delta: f64,
}

impl Default for TestVehicle {
    fn default() -> Self {
        // Dry 35 t + 315 t propellant: the mass ratio 10 a pure LOX/LH2 rocket (Isp 440 s,
        // ideal Δv 9.9 km/s) needs to reach orbit; the 100 t dry mass of the VehicleParams
        // default gives only 5.4 km/s without airbreathing. T/W = 1.5 at 350 t.
        Self {
            thrust_n: 1.5 * 350e3 * G0_M_S2,
            isp_s: 440.0,
            dry_mass_kg: 35e3,
            propellant_kg: 315e3,
            area_m2: 700.0,
            length_m: 60.0,
            cl_alpha: 2.5,
            drag_scale: 1.0,
            cm_alpha: -0.02,
            cm_delta: -0.5,
        }
    }
}

impl TestVehicle {
    /// Zero-lift drag coefficient: 0.015 subsonic, a transonic rise to 0.035 at M 1.1, then
    /// falling as 1/√(M² − 1) toward 0.012 hypersonic.
    pub fn cd0(&self, mach: f64) -> f64 {
        if mach < 0.8 {
            0.015
        } else if mach < 1.1 {
            0.015 + 0.02 * (mach - 0.8) / 0.3
        } else {
            0.012 + 0.023 * (0.458 / (mach * mach - 1.0).sqrt()).min(1.0)
        }
    }

    /// Engine thrust and mass flow at `throttle` (0 when the propellant is gone).
    pub fn engine(&self, throttle: f64, nav: &Navigation) -> (f64, f64) {
        if nav.propellant_exhausted {
            return (0.0, 0.0);
        }
        let t = self.thrust_n * throttle.clamp(0.0, 1.0);
        (t, t / (self.isp_s * G0_M_S2))
    }

    /// Lift, drag and pitching moment (N, N, N·m) with the elevon at `elevon_rad`.
    pub fn aero(&self, nav: &Navigation, elevon_rad: f64) -> (f64, f64, f64) {
        let q = nav.dynamic_pressure_pa;
        let a = nav.alpha_rad;
        let cl = self.cl_alpha * a;
        let cd = (self.cd0(nav.mach) + 0.4 / self.cl_alpha * cl * cl) * self.drag_scale;
        let cm = self.cm_alpha * a + self.cm_delta * elevon_rad;
        (
            q * self.area_m2 * cl,
            q * self.area_m2 * cd,
            q * self.area_m2 * self.length_m * cm,
        )
    }

    /// The guidance parameters that describe this vehicle, with the mission defaults.
    pub fn guidance_params(&self) -> GuidanceParams {
        GuidanceParams {
            lift_slope_area_m2_rad: 700.0 * 2.5,
            elevon_moment_m3_rad: 700.0 * 60.0 * -0.5,
            transition_mach: 4.0,
            ..GuidanceParams::default()
        }
    }

    /// Vehicle parameters for a runway start.
    pub fn vehicle_params(&self) -> VehicleParams {
        VehicleParams {
            dry_mass_kg: self.dry_mass_kg,
            propellant_mass_kg: self.propellant_kg,
            max_integration_step_s: 0.05,
            ..VehicleParams::default()
        }
    }
}

/// The guidance inputs from the navigation and the engine.
pub fn guidance_inputs(nav: &Navigation, thrust_n: f64, isp_s: f64) -> GuidanceInputs {
    GuidanceInputs {
        altitude_m: nav.altitude_m,
        speed_m_s: nav.speed_m_s,
        flight_path_angle_rad: nav.flight_path_angle_rad,
        pitch_rad: nav.pitch_rad,
        pitch_rate_rad_s: nav.pitch_rate_rad_s,
        mach: nav.mach,
        dynamic_pressure_pa: nav.dynamic_pressure_pa,
        ambient_temperature_k: nav.ambient_temperature_k,
        mass_kg: nav.mass_kg,
        position_eci_x_m: nav.position_eci_x_m,
        position_eci_y_m: nav.position_eci_y_m,
        position_eci_z_m: nav.position_eci_z_m,
        velocity_eci_x_m_s: nav.velocity_eci_x_m_s,
        velocity_eci_y_m_s: nav.velocity_eci_y_m_s,
        velocity_eci_z_m_s: nav.velocity_eci_z_m_s,
        on_ground: nav.on_ground,
        specific_impulse_s: isp_s,
        thrust_axial_n: thrust_n,
        air_flow_kg_s: 0.0,
        thrust_normal_n: 0.0,
        // The harness's engine is ideal (thrust linear in throttle down to 0): no floor.
        min_throttle: 0.0,
        // Osculating periapsis target (the J2 correction off): both 0.
        periapsis_altitude_m: 0.0,
        j2_periapsis_altitude_m: 0.0,
    }
}

/// One recorded step.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    /// Time (s).
    pub t_s: f64,
    /// Navigation at t.
    pub nav: Navigation,
    /// Commands acting over [t, t + h].
    pub held: GuidanceOutputs,
}

/// The result of a flight.
#[derive(Debug)]
pub struct Flight {
    /// Every step.
    pub samples: Vec<Sample>,
    /// Phases in the order entered, with the entry time.
    pub phases: Vec<(Phase, f64)>,
    /// Navigation when `mission_complete` rose (None if it never did).
    pub final_nav: Option<Navigation>,
    /// Why the run stopped.
    pub stop: String,
}

/// Flies from `vp` with guidance `gp` at macro step `h_s` until `mission_complete`, an error
/// or `t_max_s`.
pub fn fly(
    tv: &TestVehicle,
    vp: VehicleParams,
    gp: GuidanceParams,
    h_s: f64,
    t_max_s: f64,
) -> Flight {
    let mut vehicle = Vehicle::new(vp, 0.0).expect("vehicle parameters");
    let mut guidance = Guidance::new(gp).expect("guidance parameters");
    let mut samples = Vec::new();
    let mut phases: Vec<(Phase, f64)> = Vec::new();
    let n = (t_max_s / h_s).ceil() as usize;
    for k in 0..n {
        let t = k as f64 * h_s;
        let nav = vehicle.navigation().expect("navigation");
        let held = guidance.outputs;
        if held.mission_complete {
            return Flight {
                samples,
                phases,
                final_nav: Some(nav),
                stop: "mission complete".into(),
            };
        }
        let (thrust, flow) = tv.engine(held.throttle, &nav);
        let (lift, drag, moment) = tv.aero(&nav, held.elevon_rad);
        let out = match guidance.step(&guidance_inputs(&nav, thrust, tv.isp_s), t, h_s) {
            Ok(o) => o,
            Err(e) => {
                return Flight {
                    samples,
                    phases,
                    final_nav: None,
                    stop: format!("guidance error {e}"),
                }
            }
        };
        if phases.last().map(|p| p.0) != Some(out.phase) {
            phases.push((out.phase, t));
        }
        samples.push(Sample { t_s: t, nav, held });
        let u = VehicleInputs {
            thrust_axial_n: thrust,
            lift_n: lift,
            drag_n: drag,
            aero_moment_nm: moment,
            control_moment_nm: held.control_moment_nm,
            propellant_flow_kg_s: flow,
            ..VehicleInputs::default()
        };
        if let Err(e) = vehicle.step(&u, t, h_s) {
            return Flight {
                samples,
                phases,
                final_nav: None,
                stop: format!("dynamics error {e}"),
            };
        }
        if !nav.on_ground && nav.altitude_m < 0.0 {
            return Flight {
                samples,
                phases,
                final_nav: None,
                stop: format!("crashed at t = {t}"),
            };
        }
    }
    Flight {
        samples,
        phases,
        final_nav: None,
        stop: "time limit".into(),
    }
}

impl Flight {
    /// A one-line summary per phase (entry time, altitude, Mach, q) for failure messages.
    pub fn summary(&self) -> String {
        let mut s = format!("stop: {}\n", self.stop);
        for (ph, t) in &self.phases {
            if let Some(x) = self.samples.iter().find(|x| x.t_s >= *t) {
                s += &format!(
                    "  {:>6.1} s {:<24} h {:>8.0} m  M {:>5.2}  q {:>7.0} Pa  gamma {:>6.2} deg  m {:>7.0} kg  apo {:>9.0}  peri {:>9.0}\n",
                    t, ph.name(), x.nav.altitude_m, x.nav.mach, x.nav.dynamic_pressure_pa, x.nav.flight_path_angle_rad.to_degrees(), x.nav.mass_kg,
                    x.nav.apoapsis_altitude_m.min(1e9), x.nav.periapsis_altitude_m
                );
            }
        }
        if let Some(f) = &self.final_nav {
            s += &format!(
                "  final: apo {:.0} m  peri {:.0} m  incl {:.3} deg  propellant {:.0} kg\n",
                f.apoapsis_altitude_m,
                f.periapsis_altitude_m,
                f.inclination_rad.to_degrees(),
                f.propellant_remaining_kg
            );
        }
        s
    }
}
