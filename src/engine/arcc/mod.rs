//! The ARCC engine (Yamanaka & Maita, ch. 2): LO2/LH2 rockets in struts inside a constant-area
//! duct on the underbody. Run fuel-rich, they are the ejector that pumps air in, the hydrogen
//! injector and the flame holder; the air mixes with the plume, burns with its excess hydrogen
//! (and duct fuel), and expands on the single-sided external nozzle of the aft underbody. One
//! fixed geometry ([`ArccParams`]) from sea-level static to orbit.
//!
//! Stations (Table 2.3.1): ∞ free stream, 1 inlet and strut heads, 2 rocket exits, 3 start of
//! mixing, 4 start of burning, 5 burner exit, e end of the external nozzle. One pure function
//! per process, wired by [`ArccEngine::evaluate`]:
//! [`inlet`] (∞ → 1), [`primary`] (rockets → 2), [`duct`] (1 → 5: struts, ejector, mixing,
//! burning, on [`control_volume`] and [`gas`]), [`nozzle`] (5 → e), closed per phase by
//! [`cycle`]. `docs/engine.md` traces each formula to the book's equations or its source.
//!
//! Thrust is the stream thrust of the internal flow from station 1 to the end of the
//! expansion (eq. 2.2.1 with gauge pressures, the control volume of §2.4.1.e):
//! F = [ṁ_e V_e + (p_e − p∞) A_e] − [ṁ1 V1 + (p1 − p∞) A1], so the ramp's pressure integral
//! and the inlet's suction are in it, and eq. 2.2.4 (ṁ5 V_e − ṁ1 V1) is its matched-exit
//! limit. The forebody ahead of station 1 is the aerodynamics' (docs/interfaces.md).

pub mod burner;
pub mod control_volume;
pub mod cycle;
pub mod duct;
mod error;
pub mod gas;
pub mod inlet;
mod inputs;
mod isentrope;
mod limits;
pub mod nozzle;
mod outputs;
pub mod params;
pub mod primary;
mod rocket_phase;
mod warm_start;

pub use error::ArccError;
pub use inputs::DESIGN_MIXTURE_RATIO;
pub use outputs::{ArccOutputs, BurnerReport, Station, H2_LOWER_HEATING_VALUE_J_KG};
pub use params::ArccParams;

use crate::constants::G0_M_S2;
use crate::engine::OperatingPhase;
use control_volume::ExitWarm;
use gas::Gas;
use serde::{Deserialize, Serialize};

/// Which constraint set the air flow (or the fuel) of the closed cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EjectorConstraint {
    /// Ejector, or ram with its inlet unstarted: the burned flow leaves at p∞ with M5 < 1.
    PressureMatch,
    /// Ejector, or ram with its inlet unstarted: the burned flow leaves the duct at M5 = 1.
    ExitChoked,
    /// Ejector, or ram with its inlet unstarted: the air reaches M = 1 in the aerodynamic
    /// throat the plume forms (Fabri's supersonic regime downstream).
    FabriLimit,
    /// Ejector, or ram with its inlet unstarted: the air passage beside the struts is choked.
    StrutChoke,
    /// The inlet's capture (started: eq. 2.3.4; unstarted: the lip's stream tube).
    Capture,
    /// Ram, inlet started: behind the isolator's normal shock the burner chokes exactly at
    /// station 5, with the duct fuel cut back to what it passes.
    ThermalChoke,
    /// Ram, inlet started: a normal shock in the isolator, and still the burner does not choke.
    NormalShock,
    /// Scram: the duct fuel is cut back to the most that does not choke the burner.
    FuelLimited,
    /// Rocket: no air.
    NoAir,
}

/// The inputs of one evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArccInputs {
    /// Flight Mach number.
    pub mach: f64,
    /// Ambient pressure (Pa).
    pub ambient_pressure_pa: f64,
    /// Ambient temperature (K).
    pub ambient_temperature_k: f64,
    /// Angle of attack (rad).
    pub alpha_rad: f64,
    /// Throttle: chamber pressure over its maximum (0 = off).
    pub throttle: f64,
    /// Rocket O/F.
    pub mixture_ratio: f64,
    /// Overall equivalence ratio of the air with all the hydrogen (rocket excess + duct fuel).
    pub duct_equivalence_ratio: f64,
}

/// Largest angle of attack at which the duct takes air (rad): 0.7 rad = 40°, beyond the
/// oblique-shock attachment of the ramp (and beyond the vehicle's flight envelope in air).
pub const MAX_INLET_ALPHA_RAD: f64 = 0.7;

/// The engine: its geometry and the rockets' table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArccEngine {
    /// The geometry.
    pub params: ArccParams,
    primary: primary::Primary,
    air: Gas,
    hydrogen: Gas,
}

/// What the previous call leaves for the next (serialized with the FMU for rollback).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Warm {
    /// The closure that closed in the previous call (the hysteresis; the ejector's closure
    /// also where the evaluation reports the unstarted ram).
    pub phase: Option<OperatingPhase>,
    /// The closure's unknown in that phase (see [`cycle::Closed::unknown`]): the next call
    /// in the same phase searches near it first.
    pub unknown: Option<f64>,
    /// The unknown of the call before that one, in the same phase: with `unknown`, the
    /// linear extrapolation the next search starts from.
    #[serde(default)]
    pub unknown_before: Option<f64>,
    /// The closure residual's slope at the previous root ([`cycle::Closed::slope`]): the
    /// next call in the same phase starts with Newton's step.
    #[serde(default)]
    pub slope: Option<f64>,
    /// The burner exit's equilibrium and speeds, to start the next one from: one set per
    /// closure (scram, ram, ejector), so that the solutions that rule a phase out (another
    /// air flow and total pressure, another branch) do not start the closing phase's.
    #[serde(skip)]
    pub burner: [ExitWarm; 3],
}

impl Warm {
    /// Drops the closure's unknowns and slope (a phase without a closure: engine off, rocket).
    fn forget_closure(&mut self) {
        self.unknown = None;
        self.unknown_before = None;
        self.slope = None;
    }
}

impl ArccEngine {
    /// Validates the geometry and tabulates the rockets.
    pub fn new(params: ArccParams) -> Result<Self, ArccError> {
        params.validate()?;
        let primary = primary::Primary::new(
            params.chamber_pressure_min_pa,
            params.chamber_pressure_max_pa,
            params.rocket_expansion_ratio,
            params.nozzle_exit_area_m2() / params.throat_area_m2(),
        )?;
        let mut h2 = [0.0; crate::thermo::data::N_SPECIES];
        h2[crate::thermo::species::species_index("H2").expect("H2 is a species")] =
            1.0 / 2.015_88e-3;
        Ok(Self {
            params,
            primary,
            air: inlet::air(),
            hydrogen: Gas::new(h2),
        })
    }

    /// The lowest running throttle, pc_min / pc_max (the floor rule,
    /// [`crate::engine::throttle`]).
    pub fn min_throttle(&self) -> f64 {
        crate::engine::throttle::min_throttle(
            self.params.chamber_pressure_min_pa,
            self.params.chamber_pressure_max_pa,
        )
    }

    /// The engine at `x`, starting from (and updating) `warm`.
    pub fn evaluate(&self, x: &ArccInputs, warm: &mut Warm) -> Result<ArccOutputs, ArccError> {
        x.check()?;
        let p = &self.params;
        if x.throttle <= 0.0 {
            warm.phase = None;
            warm.forget_closure();
            return Ok(ArccOutputs::off());
        }
        let pc = crate::engine::throttle::chamber_pressure_pa(
            x.throttle,
            p.chamber_pressure_min_pa,
            p.chamber_pressure_max_pa,
        );
        let prim = self.primary.at(pc, x.mixture_ratio, p.throat_area_m2());
        let a_rocket = p.rocket_exit_area_m2();
        let p_inf = x.ambient_pressure_pa;
        let rockets_alone =
            prim.mass_flow_kg_s * prim.exit.v_m_s + (prim.exit.p_pa - p_inf) * a_rocket;
        let q = 0.5 * 1.4 * p_inf * x.mach * x.mach;
        let fs = inlet::FreeStream {
            mach: x.mach,
            p_pa: p_inf,
            t_k: x.ambient_temperature_k,
            alpha_rad: x.alpha_rad,
        };
        // Above the sensible atmosphere (low q in supersonic flight) the duct takes no air; at
        // low speed the ejector pumps its own air whatever q.
        // Beyond the species data behind the ramp shock (above about M 20 at high α, 6000 K)
        // the duct cannot be modelled and is taken to be closed: the rockets fire alone.
        // An inlet at more than 40° (0.7 rad) to the flow, as in a vacuum attitude turn, is
        // not modelled and is taken to be closed as well.
        let inl = if (x.mach > 1.0 && q < p.airbreathing_q_min_pa)
            || p_inf < 1.0
            || x.alpha_rad.abs() > MAX_INLET_ALPHA_RAD
        {
            None
        } else {
            inlet::inlet(p, &fs, self.air).ok()
        };
        let closed = if let Some(inl) = inl {
            let air_at_1 = inl.started.map(|s| s.flow).unwrap_or(inl.free);
            let d = duct::DuctInputs {
                params: p,
                primary: &prim,
                air_at_1,
                air_t0_k: inl.t0_k,
                duct_equivalence_ratio: x.duct_equivalence_ratio,
                hydrogen: self.hydrogen,
            };
            let mut order = vec![
                OperatingPhase::Scram,
                OperatingPhase::Ram,
                OperatingPhase::Ejector,
            ];
            // A started inlet stays started (the inlet's start/unstart hysteresis): ram or
            // scram is kept while it closes. The ejector is never preferred over them.
            let started = [OperatingPhase::Ram, OperatingPhase::Scram];
            if let Some(prev) = warm.phase.filter(|ph| started.contains(ph)) {
                order.retain(|ph| *ph != prev);
                order.insert(0, prev);
            }
            let mut found: Option<(cycle::Closed, inlet::InletState)> = None;
            for ph in order {
                if ph == OperatingPhase::Ejector && found.is_some() {
                    break; // a ram fallback beats the ejector
                }
                let hint = (warm.phase == Some(ph))
                    .then_some(warm.unknown)
                    .flatten()
                    .map(|u| cycle::Hint::from_history(u, warm.unknown_before, warm.slope));
                let eq = &mut warm.burner[match ph {
                    OperatingPhase::Scram => 0,
                    OperatingPhase::Ram => 1,
                    _ => 2,
                }];
                let r = match ph {
                    OperatingPhase::Scram => {
                        cycle::scram(&d, &inl, eq, warm.phase == Some(OperatingPhase::Scram))
                    }
                    OperatingPhase::Ram => cycle::ram(&d, &inl, eq, hint),
                    _ => cycle::ejector(&d, &inl, p_inf, eq, hint),
                };
                // A phase whose solution fails numerically is treated as not closing.
                if let Ok(Some(c)) = r {
                    let fallback = c.constraint == EjectorConstraint::NormalShock;
                    if found.is_none() || !fallback {
                        found = Some((c, inl));
                    }
                    if !fallback {
                        break;
                    }
                }
            }
            found
        } else {
            None
        };
        let Some((c, inl)) = closed else {
            warm.phase = Some(OperatingPhase::Rocket);
            warm.forget_closure();
            return Ok(self.rocket(&prim, x, rockets_alone));
        };
        warm.unknown_before = if warm.phase == Some(c.phase) {
            warm.unknown
        } else {
            None
        };
        // A root taken at its first point gives no new slope: the previous one (same phase)
        // still starts the next call's Newton step.
        warm.slope = match c.slope {
            Some(m) => Some(m),
            None if warm.phase == Some(c.phase) => warm.slope,
            None => None,
        };
        warm.phase = Some(c.phase);
        warm.unknown = Some(c.unknown);
        let choked = c.duct.margin < 1e-6
            || c.duct.mixed_branch == gas::Branch::Supersonic
            || c.duct.burned_5.mach() >= 1.0;
        let nz = nozzle::expand(p, &c.duct.burned_5, choked, p_inf)?;
        let s1 = &c.duct.air_1;
        let a1 = p.duct_area_m2();
        // Station 1 is at the end of the forebody ramp: the captured air arrives along the
        // ramp, δb to the duct's axis, and the shoulder turns it into the axis. Its stream
        // thrust counts along its own direction (docs/interfaces.md, force bookkeeping).
        let (sin_b, cos_b) = p.ramp_angle_rad.sin_cos();
        let i1_gauge = s1.impulse_n(a1) - p_inf * a1;
        let thrust =
            (nz.exit.impulse_n(nz.exit_area_m2) - p_inf * nz.exit_area_m2) - i1_gauge * cos_b;
        let turning_normal = -i1_gauge * sin_b;
        let turning_moment = -turning_normal * p.station_1_aft_of_cg_m();
        let lox = prim.mass_flow_kg_s * x.mixture_ratio / (1.0 + x.mixture_ratio);
        let lh2 = prim.mass_flow_kg_s / (1.0 + x.mixture_ratio)
            + c.duct.duct_fuel_kg_s
            + c.duct.coolant_kg_s;
        let propellant = lox + lh2;
        let air = s1.mass_flow_kg_s;
        let v0 = inl.free.v_m_s;
        let fuel_air = (lh2 / air.max(1e-300)).min(1e6);
        let vj = thrust / air.max(1e-300) + v0;
        let heat = fuel_air * outputs::H2_LOWER_HEATING_VALUE_J_KG;
        let stations = [
            Station::of("1", s1, a1),
            Station::of("2 air", &c.duct.air_2, p.strut_passage_area_m2()),
            Station::of("2 rocket", &prim.exit, a_rocket),
            Station::of("3 air", &c.duct.air_3, c.duct.air_3.area_m2()),
            Station::of("3 rocket", &c.duct.primary_3, c.duct.primary_3.area_m2()),
            Station::of("4", &c.duct.mixed_4, a1),
            Station::of("5", &c.duct.burned_5, a1),
            Station::of("e", &nz.exit, nz.exit_area_m2),
        ];
        let (b, b5) = (&c.duct.burner, &c.duct.burned_5);
        let theta = p.heat_release_shape;
        let burner = BurnerReport {
            wall_heat_w: b.wall_heat_w,
            coolant_kg_s: b.coolant_kg_s,
            coolant_fraction: b.coolant_kg_s / b5.mass_flow_kg_s,
            duct_fuel_kg_s: c.duct.duct_fuel_kg_s,
            friction_n: b.friction_n,
            half_heat_x_m: p.combustor_length_m / (1.0 + theta),
            profile: b.profile,
            choked_at_m: b.choked_at_m,
            frozen_minus_equilibrium: [
                b.exit.t_k / b5.t_k - 1.0,
                b.exit.p_pa / b5.p_pa - 1.0,
                b.exit_v_m_s / b5.v_m_s - 1.0,
            ],
        };
        Ok(ArccOutputs {
            burner,
            thrust_axial_n: thrust,
            thrust_normal_n: nz.ramp_normal_n + turning_normal,
            thrust_moment_nm: thrust * p.thrust_offset_m + nz.ramp_moment_nm + turning_moment,
            propellant_flow_kg_s: propellant,
            lox_flow_kg_s: lox,
            lh2_flow_kg_s: lh2,
            air_flow_kg_s: air,
            specific_impulse_s: thrust / (propellant * G0_M_S2),
            thrust_augmentation: thrust / rockets_alone,
            operating_phase: reported_phase(c.phase, &inl),
            constraint: c.constraint,
            chamber_pressure_pa: pc,
            nozzle_exit_pressure_ratio: (nz.exit.p_pa / p_inf).min(1e6),
            nozzle_exit_mach: nz.exit.mach(),
            nozzle_separated: false,
            specific_thrust_air_n_s_kg: thrust / air,
            propulsive_efficiency: if v0 > 0.0 { v0 * (vj - v0) / heat } else { 0.0 },
            // Eq. 2.4.1.51 holds at rest too (V0 = 0: the jet's kinetic energy over the heat).
            thermal_efficiency: 0.5 * (vj * vj - v0 * v0) / heat,
            jet_efficiency: if v0 > 0.0 { 2.0 / (vj / v0 + 1.0) } else { 0.0 },
            strut_drag_n: c.duct.strut_drag_n,
            wall_friction_n: c.duct.friction_n,
            ramp_axial_n: nz.ramp_axial_n,
            ramp_normal_n: nz.ramp_normal_n,
            inlet_turning_normal_n: turning_normal,
            capture_eq_2_3_4_kg_s: inl.started.map_or(0.0, |s| s.capture_eq_2_3_4_kg_s),
            stations,
        })
    }
}

/// The phase an evaluation reports for the closure that closed: the ejector's closure in
/// supersonic flight where the inlet could run started (the ramp shock is attached) is the
/// ram with its inlet unstarted (ENGINE-DESIGN.md §3, phase 1'): subsonic burning behind a
/// normal shock ahead of the inlet, the air flow below the capture (spillage), the burner
/// choked at station 5 or the exit at p∞. The closure itself (and the warm start keyed by
/// it) stays the ejector's.
fn reported_phase(closure: OperatingPhase, inlet: &inlet::InletState) -> OperatingPhase {
    if closure == OperatingPhase::Ejector && inlet.started.is_some() {
        OperatingPhase::Ram
    } else {
        closure
    }
}
