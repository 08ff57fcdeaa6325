//! The ARCC engine's fixed geometry and operating limits: one set for the whole flight (the
//! book's point: no variable geometry from sea-level static to orbit).
//!
//! The defaults are a numerical vehicle sized for the 65 m, 780 m² lifting body of
//! [`crate::aero`] (ENGINE-DESIGN.md §5): at M 6 and q = 50 kPa a 6° ramp captures about
//! 95 kg/s per m² of A1 (eq. 2.3.4), so A1 = 18 m² takes about 1.7 t/s of air, which at roughly
//! 1 kN per kg/s of air carries the drag of the airframe at that q (about 0.8 MN) with margin
//! to accelerate. Each value's reason is on its field.

use crate::validation::{require, InvalidValue};
use serde::{Deserialize, Serialize};

/// Smallest heat-release shape θ: 1 is the linear release η = χ (Heiser & Pratt's range 1–10).
pub const HEAT_RELEASE_SHAPE_MIN: f64 = 1.0;
/// Largest heat-release shape θ: 10, nearly all the heat at the head.
pub const HEAT_RELEASE_SHAPE_MAX: f64 = 10.0;
/// Largest A_e/A* the rockets' table is built for: at 400 the shifting-equilibrium exhaust of
/// O/F 3–8 at 10 bar stays above the species data's 200 K.
pub const MAX_TOTAL_AREA_RATIO: f64 = 400.0;

/// The engine's geometry and limits.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArccParams {
    /// Forebody compression-ramp angle δb (rad). 6°: the `aerodynamics` forebody ramp.
    pub ramp_angle_rad: f64,
    /// Forebody ramp length, from the nose to the inlet lip (m). 25 m of the 65 m body puts
    /// the lip on the ramp shock near M 10 (full capture above it).
    pub ramp_length_m: f64,
    /// Capture (duct) width b (m). 12 m: the flat underbody between the chines.
    pub capture_width_m: f64,
    /// Capture (duct) height h (m); A1 = b h = 18 m², and the duct keeps that area to station
    /// 5 (the constant-area duct of §2.3).
    pub capture_height_m: f64,
    /// Number of struts, one rocket engine each. 8, as `rocket_engine`.
    pub strut_count: i32,
    /// Strut frontal area besides the rocket exits (m², all struts). 1.0 m²: 8 struts 0.08 m
    /// thick over the 1.5 m duct height.
    pub strut_blockage_m2: f64,
    /// Strut drag coefficient on its frontal area and the station-1 dynamic pressure. 0.1: a
    /// slender wedge in subsonic flow (Hoerner, *Fluid-Dynamic Drag*, ch. 3).
    pub strut_drag_coefficient: f64,
    /// Throat area of one rocket engine (m²). 0.035, as `rocket_engine` (5.2 MN in vacuum).
    pub rocket_throat_area_m2: f64,
    /// Rocket nozzle area ratio Ae/A* (inside the strut). 10: under-expanded into the duct at
    /// sea level, the ejector's driving condition.
    pub rocket_expansion_ratio: f64,
    /// Chamber pressure at full throttle (Pa). 100 bar.
    pub chamber_pressure_max_pa: f64,
    /// Lowest running chamber pressure (Pa). 10 bar, as `rocket_engine`.
    pub chamber_pressure_min_pa: f64,
    /// Mixing length, stations 3 to 4 (m). 6 m: 4 duct heights (Heiser & Pratt 1994, §5.3:
    /// shear-layer mixing of two supersonic streams completes in a few heights).
    pub mixing_length_m: f64,
    /// Combustor length, stations 4 to 5 (m). 10 m.
    pub combustor_length_m: f64,
    /// External-nozzle ramp angle of the aft underbody (rad). 16°: `aerodynamics`' nozzle ramp.
    pub nozzle_ramp_angle_rad: f64,
    /// External-nozzle ramp length (m). 18 m: A_e = A1 + b L tan θ = 80 m².
    pub nozzle_ramp_length_m: f64,
    /// Start of the external-nozzle ramp aft of the centre of gravity (m), for the moment.
    pub nozzle_ramp_start_aft_of_cg_m: f64,
    /// Distance of the thrust line below the centre of gravity (m), nose-up for positive
    /// thrust, as `rocket_engine`.
    pub thrust_offset_m: f64,
    /// Equivalent sand roughness of the duct walls (m). 20 µm: machined refractory metal.
    pub wall_roughness_m: f64,
    /// Duct wall temperature (K). 1000 K: a hydrogen-cooled wall.
    pub wall_temperature_k: f64,
    /// The burner's heat-release shape θ of the mixing efficiency η(χ) = θχ/(1 + (θ−1)χ)
    /// (Heiser & Pratt 1994, ch. 6; [`super::burner`]), within [`HEAT_RELEASE_SHAPE_MIN`] and
    /// [`HEAT_RELEASE_SHAPE_MAX`]. 5: front-loaded as the rockets' plumes hold the flame at
    /// the head, half the heat released in the first 1/(1 + θ) = 17 % of the length.
    pub heat_release_shape: f64,
    /// Total-pressure recovery of the subsonic inlet (spillage and lip losses). 0.97.
    pub inlet_subsonic_recovery: f64,
    /// In supersonic flight below this dynamic pressure the duct takes no air and the engine is a
    /// rocket (Pa). 1 kPa: the top of the book's airbreathing corridor (§2.3, q∞ limits).
    pub airbreathing_q_min_pa: f64,
}

impl ArccParams {
    /// The default numerical vehicle (the reasons are on each field).
    pub const DEFAULT: Self = Self {
        ramp_angle_rad: 0.104_719_755_119_659_77,
        ramp_length_m: 25.0,
        capture_width_m: 12.0,
        capture_height_m: 1.5,
        strut_count: 8,
        strut_blockage_m2: 1.0,
        strut_drag_coefficient: 0.1,
        rocket_throat_area_m2: 0.035,
        rocket_expansion_ratio: 10.0,
        chamber_pressure_max_pa: 100.0e5,
        chamber_pressure_min_pa: 10.0e5,
        mixing_length_m: 6.0,
        combustor_length_m: 10.0,
        nozzle_ramp_angle_rad: 0.279_252_680_319_092_7,
        nozzle_ramp_length_m: 18.0,
        nozzle_ramp_start_aft_of_cg_m: 5.5,
        thrust_offset_m: 0.0,
        wall_roughness_m: 20e-6,
        wall_temperature_k: 1000.0,
        heat_release_shape: 5.0,
        inlet_subsonic_recovery: 0.97,
        airbreathing_q_min_pa: 1000.0,
    };

    /// Capture area A1 = b h (m²), also the duct's constant area.
    pub fn duct_area_m2(&self) -> f64 {
        self.capture_width_m * self.capture_height_m
    }

    /// Total rocket throat area (m²).
    pub fn throat_area_m2(&self) -> f64 {
        self.rocket_throat_area_m2 * f64::from(self.strut_count)
    }

    /// Total rocket exit area (m²).
    pub fn rocket_exit_area_m2(&self) -> f64 {
        self.throat_area_m2() * self.rocket_expansion_ratio
    }

    /// Air passage area beside the struts at station 2 (m²).
    pub fn strut_passage_area_m2(&self) -> f64 {
        self.duct_area_m2() - self.rocket_exit_area_m2() - self.strut_blockage_m2
    }

    /// Area at the end of the external-nozzle ramp (m²).
    pub fn nozzle_exit_area_m2(&self) -> f64 {
        self.duct_area_m2()
            + self.capture_width_m * self.nozzle_ramp_length_m * self.nozzle_ramp_angle_rad.tan()
    }

    /// Station 1 (the lip and strut heads) aft of the c.g. (m, negative ahead of it): the
    /// ramp's start less the mixing and combustor lengths (the struts' own length is not a
    /// parameter and is taken as zero).
    pub fn station_1_aft_of_cg_m(&self) -> f64 {
        self.nozzle_ramp_start_aft_of_cg_m - self.mixing_length_m - self.combustor_length_m
    }

    /// Hydraulic diameter of the duct, 4A/perimeter (m).
    pub fn hydraulic_diameter_m(&self) -> f64 {
        2.0 * self.capture_width_m * self.capture_height_m
            / (self.capture_width_m + self.capture_height_m)
    }

    /// Checks every value and the rules between them.
    pub fn validate(&self) -> Result<(), InvalidValue> {
        let positive = [
            ("ramp_length_m", self.ramp_length_m),
            ("capture_width_m", self.capture_width_m),
            ("capture_height_m", self.capture_height_m),
            ("rocket_throat_area_m2", self.rocket_throat_area_m2),
            ("chamber_pressure_min_pa", self.chamber_pressure_min_pa),
            ("mixing_length_m", self.mixing_length_m),
            ("combustor_length_m", self.combustor_length_m),
            ("nozzle_ramp_length_m", self.nozzle_ramp_length_m),
            ("wall_temperature_k", self.wall_temperature_k),
            ("inlet_subsonic_recovery", self.inlet_subsonic_recovery),
        ];
        for (name, v) in positive {
            require(name, v, v > 0.0, "must be positive")?;
        }
        let non_negative = [
            ("ramp_angle_rad", self.ramp_angle_rad),
            ("strut_blockage_m2", self.strut_blockage_m2),
            ("strut_drag_coefficient", self.strut_drag_coefficient),
            ("nozzle_ramp_angle_rad", self.nozzle_ramp_angle_rad),
            ("wall_roughness_m", self.wall_roughness_m),
            ("airbreathing_q_min_pa", self.airbreathing_q_min_pa),
        ];
        for (name, v) in non_negative {
            require(name, v, v >= 0.0, "must not be negative")?;
        }
        require(
            "strut_count",
            f64::from(self.strut_count),
            self.strut_count >= 1,
            "must be at least 1",
        )?;
        require(
            "rocket_expansion_ratio",
            self.rocket_expansion_ratio,
            self.rocket_expansion_ratio > 1.0,
            "must exceed 1",
        )?;
        require(
            "chamber_pressure_max_pa",
            self.chamber_pressure_max_pa,
            self.chamber_pressure_max_pa > 1e5
                && self.chamber_pressure_max_pa >= self.chamber_pressure_min_pa,
            "must exceed 1 bar and chamber_pressure_min_pa",
        )?;
        require(
            "strut_blockage_m2",
            self.strut_passage_area_m2(),
            self.strut_passage_area_m2() > 0.05 * self.duct_area_m2(),
            "the struts and rocket exits must leave at least 5 % of the duct to the air",
        )?;
        require(
            "heat_release_shape",
            self.heat_release_shape,
            (HEAT_RELEASE_SHAPE_MIN..=HEAT_RELEASE_SHAPE_MAX).contains(&self.heat_release_shape),
            "must be within 1..10",
        )?;
        require(
            "inlet_subsonic_recovery",
            self.inlet_subsonic_recovery,
            self.inlet_subsonic_recovery <= 1.0,
            "must be at most 1",
        )?;
        require(
            "nozzle_ramp_start_aft_of_cg_m",
            self.nozzle_ramp_start_aft_of_cg_m,
            true,
            "must be finite",
        )?;
        require(
            "thrust_offset_m",
            self.thrust_offset_m,
            true,
            "must be finite",
        )
    }
}

impl Default for ArccParams {
    fn default() -> Self {
        Self::DEFAULT
    }
}
