//! What one evaluation of the ARCC engine gives: forces, flows, measures and the station table.

use super::gas::Flow;
use super::EjectorConstraint;
use crate::engine::OperatingPhase;
use serde::Serialize;

/// Lower heating value of hydrogen (J/kg), for the efficiencies of eqs. 2.4.1.49–52: 119.96
/// MJ/kg (NIST Chemistry WebBook, ΔfH° of H2O(g) −241.826 kJ/mol over 2.01588 g/mol).
pub const H2_LOWER_HEATING_VALUE_J_KG: f64 = 119.96e6;

/// One station of the table (p, T, M, V, ṁ, area, major species).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Station {
    /// Station name (Table 2.3.1; "2 air", "3 rocket" for the two streams).
    pub name: &'static str,
    /// Static pressure (Pa).
    pub p_pa: f64,
    /// Static temperature (K).
    pub t_k: f64,
    /// Mach number (frozen speed of sound).
    pub mach: f64,
    /// Axial speed (m/s).
    pub v_m_s: f64,
    /// Mass flow (kg/s).
    pub mass_flow_kg_s: f64,
    /// Flow area (m²).
    pub area_m2: f64,
    /// Mole fractions of the species above 1 %, largest first.
    pub major_species: Vec<(String, f64)>,
}

impl Station {
    /// The station `name` of the stream `f` through `area_m2`.
    pub fn of(name: &'static str, f: &Flow, area_m2: f64) -> Self {
        let n = f.gas.moles_per_kg();
        let sum: f64 = n.iter().sum();
        let mut major: Vec<(String, f64)> = crate::thermo::data::SPECIES
            .iter()
            .zip(n)
            .filter(|(_, &nj)| nj / sum > 0.01)
            .map(|(s, &nj)| (s.name.to_string(), nj / sum))
            .collect();
        major.sort_by(|a, b| b.1.total_cmp(&a.1));
        Self {
            name,
            p_pa: f.p_pa,
            t_k: f.t_k,
            mach: f.mach(),
            v_m_s: f.v_m_s,
            mass_flow_kg_s: f.mass_flow_kg_s,
            area_m2,
            major_species: major,
        }
    }
}

/// The engine at one operating point.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ArccOutputs {
    /// Thrust along body x (N).
    pub thrust_axial_n: f64,
    /// Force along body z (N): the external-nozzle ramp's pressure, upward.
    pub thrust_normal_n: f64,
    /// Pitching moment about the c.g. (N m, nose-up positive).
    pub thrust_moment_nm: f64,
    /// All propellant: LOX, rocket LH2, duct LH2 and coolant (kg/s).
    pub propellant_flow_kg_s: f64,
    /// Oxygen (kg/s).
    pub lox_flow_kg_s: f64,
    /// Hydrogen: rockets, duct injection and transpiration coolant (kg/s).
    pub lh2_flow_kg_s: f64,
    /// Air through the duct (kg/s).
    pub air_flow_kg_s: f64,
    /// Specific impulse on all propellant (s).
    pub specific_impulse_s: f64,
    /// Thrust over the same rockets' thrust alone at the same p∞.
    pub thrust_augmentation: f64,
    /// The phase.
    pub operating_phase: OperatingPhase,
    /// Which constraint set the air flow.
    pub constraint: EjectorConstraint,
    /// Rocket chamber pressure (Pa).
    pub chamber_pressure_pa: f64,
    /// Exit pressure over ambient (capped at 1e6).
    pub nozzle_exit_pressure_ratio: f64,
    /// Exit Mach number.
    pub nozzle_exit_mach: f64,
    /// Rocket phase: the jet has separated from the duct and ramp it cannot fill.
    pub nozzle_separated: bool,
    /// Specific thrust of the air F/ṁ_air (N s/kg; eq. 2.4.1.5 in thrust form).
    pub specific_thrust_air_n_s_kg: f64,
    /// Overall propulsive efficiency ηp, eq. 2.4.1.49 (0 at rest).
    pub propulsive_efficiency: f64,
    /// Thermal efficiency ηth, eq. 2.4.1.51: the jet's kinetic energy gained per unit air over
    /// the heat of its hydrogen (the effective jet speed Vj = F/ṁ_air + V0; at rest too).
    pub thermal_efficiency: f64,
    /// Jet (mechanical) efficiency ηj, eq. 2.4.1.52 (0 at rest).
    pub jet_efficiency: f64,
    /// Strut drag (N), in the thrust.
    pub strut_drag_n: f64,
    /// Duct wall friction (N), in the thrust.
    pub wall_friction_n: f64,
    /// The external ramp's axial pressure force (N), in the thrust.
    pub ramp_axial_n: f64,
    /// The external ramp's normal pressure force (N, up), in `thrust_normal_n`.
    pub ramp_normal_n: f64,
    /// The normal force of turning the captured air from the forebody ramp's direction into
    /// the duct's axis at station 1 (N, up; negative: the shoulder pushes the air up), in
    /// `thrust_normal_n`. Its axial part is in the thrust.
    pub inlet_turning_normal_n: f64,
    /// The capture of eq. 2.3.4 before the lip's cap (kg/s; 0 when not started).
    pub capture_eq_2_3_4_kg_s: f64,
    /// Stations 1, 2 (air, rocket), 3 (air, rocket), 4, 5, e.
    pub stations: [Station; 8],
    /// The burner's march 4 → 5 (docs/engine.md): wall heat, coolant, profile, frozen exit.
    pub burner: BurnerReport,
}

/// The burner's march as reported.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct BurnerReport {
    /// Heat through the burner wall into the transpiration coolant, returned with it (W).
    pub wall_heat_w: f64,
    /// Transpiration coolant (kg/s), in `lh2_flow_kg_s`.
    pub coolant_kg_s: f64,
    /// Coolant over the burner's exit flow.
    pub coolant_fraction: f64,
    /// Duct fuel injected at the burner head (kg/s).
    pub duct_fuel_kg_s: f64,
    /// Burner wall friction (N), in `wall_friction_n`.
    pub friction_n: f64,
    /// Where half the heat is released (m from the head): χ = 1/(1 + θ).
    pub half_heat_x_m: f64,
    /// The marched profile (frozen composition at the local mixing efficiency).
    pub profile: [super::burner::ProfilePoint; 6],
    /// The marched frozen exit's T, p and V over the equilibrium exit's, less 1.
    pub frozen_minus_equilibrium: [f64; 3],
    /// Where the frozen march reached M = 1 before the burner's end (m), if it did: the
    /// exit is the equilibrium control volume's, which decides the choke.
    pub choked_at_m: Option<f64>,
}

impl ArccOutputs {
    /// The outputs of an engine whose thrust is `thrust_scale` and whose specific impulse is
    /// `isp_scale` times this one's (dispersion studies): the forces and moment scale with the
    /// thrust, the propellant flows with thrust over Isp; the states are kept.
    pub fn dispersed(mut self, thrust_scale: f64, isp_scale: f64) -> Self {
        let flow = thrust_scale / isp_scale;
        self.thrust_axial_n *= thrust_scale;
        self.thrust_normal_n *= thrust_scale;
        self.thrust_moment_nm *= thrust_scale;
        self.ramp_axial_n *= thrust_scale;
        self.ramp_normal_n *= thrust_scale;
        self.inlet_turning_normal_n *= thrust_scale;
        self.specific_thrust_air_n_s_kg *= thrust_scale;
        self.thrust_augmentation *= thrust_scale;
        self.propellant_flow_kg_s *= flow;
        self.lox_flow_kg_s *= flow;
        self.lh2_flow_kg_s *= flow;
        self.specific_impulse_s *= isp_scale;
        self
    }

    /// The engine off: no thrust, no flow.
    pub fn off() -> Self {
        Self {
            thrust_axial_n: 0.0,
            thrust_normal_n: 0.0,
            thrust_moment_nm: 0.0,
            propellant_flow_kg_s: 0.0,
            lox_flow_kg_s: 0.0,
            lh2_flow_kg_s: 0.0,
            air_flow_kg_s: 0.0,
            specific_impulse_s: 0.0,
            thrust_augmentation: 1.0,
            operating_phase: OperatingPhase::Rocket,
            constraint: EjectorConstraint::NoAir,
            chamber_pressure_pa: 0.0,
            nozzle_exit_pressure_ratio: 0.0,
            nozzle_exit_mach: 0.0,
            nozzle_separated: false,
            specific_thrust_air_n_s_kg: 0.0,
            propulsive_efficiency: 0.0,
            thermal_efficiency: 0.0,
            jet_efficiency: 0.0,
            strut_drag_n: 0.0,
            wall_friction_n: 0.0,
            ramp_axial_n: 0.0,
            ramp_normal_n: 0.0,
            inlet_turning_normal_n: 0.0,
            capture_eq_2_3_4_kg_s: 0.0,
            stations: Default::default(),
            burner: BurnerReport::default(),
        }
    }
}
