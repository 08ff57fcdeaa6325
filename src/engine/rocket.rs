//! The ARCC engine's pure-rocket mode: `strut_count` LO2/LH2 rocket engines with shifting-
//! equilibrium nozzles (c* and vacuum Cf from [`crate::thermo::rocket_performance`]).
//!
//! At construction the performance is tabulated over O/F 3–8 (step 0.25) and five chamber
//! pressures between the minimum and the maximum, evenly in ln pc (the ARCC engine's rocket
//! table, [`crate::engine::arcc::primary::Primary`]); a step interpolates it bilinearly in O/F
//! and ln pc. Against full equilibrium evaluations at 12 random (pc, O/F, p∞) points the flow
//! and the thrust are within 0.2 % (`tests/engine_rocket_val.rs`; measured worst: flow
//! 1.7e-4, thrust 6.7e-5).
//!
//! Throttle sets the chamber pressure, pc = max(τ pc_max, pc_min) for τ > 0 (the floor rule
//! of [`crate::engine::throttle`]: below τ_min = pc_min/pc_max the engine holds pc_min); the flow is
//! ṁ = pc A*/c*, the thrust F = Cf,vac pc A* − p∞ Ae (Sutton & Biblarz, *Rocket Propulsion
//! Elements*, 9th ed., eq. 3-30 and 3-32), floored at zero. Past the Summerfield criterion
//! (p_e < 0.4 p∞, [`SEPARATION_PRESSURE_RATIO`]) the flow has separated, and the thrust is
//! that of the nozzle cut where the pressure is 0.4 p∞: higher than the attached value, as the
//! book (§2.2) remarks of ground tests.

use crate::constants::G0_M_S2;
use crate::engine::arcc::primary::{Primary, OF_MAX, OF_MIN};

/// The Summerfield separation criterion: the flow leaves an over-expanded nozzle's wall where
/// its pressure falls to this share of the ambient (Summerfield, Foster & Swan, *Jet
/// Propulsion* 24, 1954; Sutton & Biblarz, *Rocket Propulsion Elements*, 9th ed., §3.3, give
/// 0.25–0.40; the upper value, as the `rocket_expansion_ratio` default's reason uses).
pub const SEPARATION_PRESSURE_RATIO: f64 = 0.4;
use serde::{Deserialize, Serialize};

/// Parameters of the rocket engines.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RocketEngineParams {
    /// Number of struts, one rocket engine each. Default 8.
    pub strut_count: i32,
    /// Throat area of one rocket engine (m²). Default 0.035: 8 engines give 5.6 MN in vacuum
    /// at 100 bar.
    pub rocket_throat_area_m2: f64,
    /// Chamber pressure at full throttle (Pa). Default 100 bar.
    pub chamber_pressure_max_pa: f64,
    /// Lowest chamber pressure when running (Pa). Default 10 bar (deep throttling).
    pub chamber_pressure_min_pa: f64,
    /// Nozzle area ratio Ae/A*. Default 20 (kept moderate so that the sea-level exit pressure
    /// stays above about 0.4 p∞, the Summerfield separation limit).
    pub rocket_expansion_ratio: f64,
    /// Distance of the thrust line below the centre of gravity (m), giving a nose-up moment
    /// for positive thrust. Default 0.
    pub thrust_offset_m: f64,
}

impl RocketEngineParams {
    /// The defaults, each with its reason on its field. The FMU's start values are these.
    pub const DEFAULT: Self = Self {
        strut_count: 8,
        rocket_throat_area_m2: 0.035,
        chamber_pressure_max_pa: 100.0e5,
        chamber_pressure_min_pa: 10.0e5,
        rocket_expansion_ratio: 20.0,
        thrust_offset_m: 0.0,
    };
}

impl Default for RocketEngineParams {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// What can go wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RocketEngineError {
    /// A parameter or input outside its range.
    #[error(transparent)]
    Invalid(#[from] crate::validation::InvalidValue),
    /// The thermochemistry failed while tabulating.
    #[error("rocket performance table: {0}")]
    Table(crate::engine::arcc::ArccError),
}

impl crate::validation::ErrorClass for RocketEngineError {
    /// Bad parameters or inputs: no; a thermochemistry failure: as the table's error says.
    fn may_succeed_with_smaller_step(&self) -> bool {
        match self {
            RocketEngineError::Invalid(_) => false,
            RocketEngineError::Table(e) => e.may_succeed_with_smaller_step(),
        }
    }
}

/// The engines with their tabulated performance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RocketEngine {
    /// Parameters.
    pub params: RocketEngineParams,
    table: Primary,
}

/// The engine's outputs for one operating point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct RocketEngineOutputs {
    /// Thrust along body x (N).
    pub thrust_axial_n: f64,
    /// Thrust along body z (N): zero, the nozzles fire along x.
    pub thrust_normal_n: f64,
    /// Thrust pitching moment about the c.g. (N·m).
    pub thrust_moment_nm: f64,
    /// Total propellant flow (kg/s).
    pub propellant_flow_kg_s: f64,
    /// Oxygen flow (kg/s).
    pub lox_flow_kg_s: f64,
    /// Hydrogen flow (kg/s).
    pub lh2_flow_kg_s: f64,
    /// Specific impulse at the ambient pressure (s); 0 when off.
    pub specific_impulse_s: f64,
    /// Chamber pressure (Pa); 0 when off.
    pub chamber_pressure_pa: f64,
    /// Nozzle exit pressure over the ambient pressure (capped at 1e6 in vacuum); 0 when off.
    pub nozzle_exit_pressure_ratio: f64,
    /// Nozzle exit Mach number (at the separation point when separated); 0 when off.
    pub nozzle_exit_mach: f64,
    /// The flow has separated from the nozzle wall (Summerfield criterion).
    pub nozzle_separated: bool,
}

use crate::validation::require as invalid;

impl RocketEngine {
    /// The lowest running throttle, pc_min / pc_max (the floor rule, [`super::throttle`]).
    pub fn min_throttle(&self) -> f64 {
        super::throttle::min_throttle(
            self.params.chamber_pressure_min_pa,
            self.params.chamber_pressure_max_pa,
        )
    }

    /// Checks the parameters and tabulates the performance (about 20 equilibrium expansions).
    pub fn new(params: RocketEngineParams) -> Result<Self, RocketEngineError> {
        let p = &params;
        crate::rule!(p.strut_count, p.strut_count >= 1, "must be at least 1");
        crate::rule!(
            p.rocket_throat_area_m2,
            p.rocket_throat_area_m2 > 0.0,
            "must be positive"
        );
        crate::rule!(
            p.chamber_pressure_max_pa,
            p.chamber_pressure_max_pa > 1e5,
            "must exceed 1 bar"
        );
        crate::rule!(
            p.chamber_pressure_min_pa,
            p.chamber_pressure_min_pa > 0.0
                && p.chamber_pressure_min_pa <= p.chamber_pressure_max_pa,
            "must be positive and at most chamber_pressure_max_pa"
        );
        crate::rule!(
            p.rocket_expansion_ratio,
            p.rocket_expansion_ratio > 1.0,
            "must exceed 1"
        );
        crate::rule!(p.thrust_offset_m, true, "must be finite");
        let table = Primary::new(
            p.chamber_pressure_min_pa,
            p.chamber_pressure_max_pa,
            p.rocket_expansion_ratio,
            p.rocket_expansion_ratio,
        )
        .map_err(RocketEngineError::Table)?;
        Ok(Self { params, table })
    }

    /// The engines at throttle `throttle` (0–1), mixture ratio `mixture_ratio` (3–8) and
    /// ambient pressure `ambient_pressure_pa`.
    pub fn evaluate(
        &self,
        throttle: f64,
        mixture_ratio: f64,
        ambient_pressure_pa: f64,
    ) -> Result<RocketEngineOutputs, RocketEngineError> {
        invalid(
            "throttle",
            throttle,
            (0.0..=1.0).contains(&throttle),
            "must be within 0..1",
        )?;
        invalid(
            "mixture_ratio",
            mixture_ratio,
            (OF_MIN..=OF_MAX).contains(&mixture_ratio),
            "must be within 3..8",
        )?;
        invalid(
            "ambient_pressure_pa",
            ambient_pressure_pa,
            ambient_pressure_pa >= 0.0,
            "must not be negative",
        )?;
        if throttle <= 0.0 {
            return Ok(RocketEngineOutputs::default());
        }
        let p = &self.params;
        let pc = super::throttle::chamber_pressure_pa(
            throttle,
            p.chamber_pressure_min_pa,
            p.chamber_pressure_max_pa,
        );
        let throat = p.rocket_throat_area_m2 * f64::from(p.strut_count);
        let exit = throat * p.rocket_expansion_ratio;
        let r = self.table.at(pc, mixture_ratio, throat);
        let mdot = r.mass_flow_kg_s;
        let attached = (r.cf_vac * pc * throat - ambient_pressure_pa * exit).max(0.0);
        let (mut thrust, mut pe, mut mach, mut separated) =
            (attached, r.exit.p_pa, r.exit_mach, false);
        // Summerfield: past p_e < 0.4 p∞ the jet leaves the wall where its pressure is 0.4 p∞,
        // and the wall beyond sees about p∞: the nozzle acts as one cut at that point (frozen
        // from the tabulated exit state back to that pressure).
        let p_sep = SEPARATION_PRESSURE_RATIO * ambient_pressure_pa;
        if r.exit.p_pa < p_sep {
            if let Ok(s) = r.exit.isentropic_to(p_sep) {
                let cut = mdot * s.v_m_s + (p_sep - ambient_pressure_pa) * s.area_m2();
                if cut > attached {
                    (thrust, pe, mach, separated) = (cut, p_sep, s.mach(), true);
                }
            }
        }
        Ok(RocketEngineOutputs {
            thrust_axial_n: thrust,
            thrust_normal_n: 0.0,
            thrust_moment_nm: thrust * p.thrust_offset_m,
            propellant_flow_kg_s: mdot,
            lox_flow_kg_s: mdot * mixture_ratio / (1.0 + mixture_ratio),
            lh2_flow_kg_s: mdot / (1.0 + mixture_ratio),
            specific_impulse_s: thrust / (mdot * G0_M_S2),
            chamber_pressure_pa: pc,
            nozzle_exit_pressure_ratio: (pe / ambient_pressure_pa.max(pe * 1e-6)).min(1e6),
            nozzle_exit_mach: mach,
            nozzle_separated: separated,
        })
    }
}
