//! The assembled vehicle model: regime solutions for the pressure forces, their blends, and
//! the terms common to all regimes (friction, base, nose, jet interference).
//!
//! Each regime gives normal and axial force coefficients (`CN` up, `CA` aft, body axes), the
//! pitching moment about the centre of gravity and the elevon hinge moment. The transonic band
//! blends the subsonic solution frozen at `M = 0.85` into the supersonic one frozen at
//! `M = 1.2` with the C¹ weight [`smoothstep`]: the lift slope rises smoothly to its supersonic
//! value and the thickness wave drag rises from zero at the drag-divergence Mach number 0.85 to
//! its peak at `M = 1.2` (the drag rise; Raymer, *Aircraft Design*, §12.5.10 fairs the wave drag
//! the same way between `M_DD` and `M = 1.2`). Linear theory and the hypersonic panels are
//! blended over `4 ≤ M ≤ 6`. Lift and drag are `CL = CN cos α − CA sin α`,
//! `CD = CN sin α + CA cos α`.

use super::vehicle::{Planform, Vehicle};
use super::{friction, hypersonic, jet, ramp_c1, smoothstep, subsonic, supersonic};
use super::{AeroError, FlightCondition};
use serde::{Deserialize, Serialize};

/// Mach number where the subsonic solution ends (drag divergence of the slender body).
pub const TRANSONIC_START_MACH: f64 = 0.85;
/// Mach number where linear supersonic theory takes over.
pub const SUPERSONIC_START_MACH: f64 = 1.2;
/// Mach number where the blend toward the hypersonic panels begins.
pub const HYPERSONIC_START_MACH: f64 = 4.0;
/// The quadratic ends of the supersonic–hypersonic blend weight ([`ramp_c1`]), as a fraction
/// of its Mach range.
pub const HYPERSONIC_RAMP_END_FRACTION: f64 = 0.1;
/// Mach number from which the hypersonic panels alone apply.
pub const HYPERSONIC_FULL_MACH: f64 = 6.0;
/// Every regime boundary, in increasing Mach.
pub const REGIME_BOUNDARIES: [f64; 4] = [
    TRANSONIC_START_MACH,
    SUPERSONIC_START_MACH,
    HYPERSONIC_START_MACH,
    HYPERSONIC_FULL_MACH,
];

/// The flow regime of a Mach number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Regime {
    /// `M ≤ 0.85`.
    Subsonic,
    /// `0.85 < M < 1.2`.
    Transonic,
    /// `1.2 ≤ M ≤ 4`.
    Supersonic,
    /// `4 < M < 6`: linear theory blended into the hypersonic panels.
    SupersonicHypersonic,
    /// `M ≥ 6`.
    Hypersonic,
}

impl Regime {
    /// The regime of `mach`.
    pub fn of(mach: f64) -> Self {
        if mach <= TRANSONIC_START_MACH {
            Self::Subsonic
        } else if mach < SUPERSONIC_START_MACH {
            Self::Transonic
        } else if mach <= HYPERSONIC_START_MACH {
            Self::Supersonic
        } else if mach < HYPERSONIC_FULL_MACH {
            Self::SupersonicHypersonic
        } else {
            Self::Hypersonic
        }
    }
}

/// The coefficients of one evaluation (on the reference area and length).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Coefficients {
    /// Lift coefficient, normal to the free stream.
    pub cl: f64,
    /// Drag coefficient, along the free stream.
    pub cd: f64,
    /// Pitching-moment coefficient about the centre of gravity, nose-up positive.
    pub cm: f64,
    /// Normal-force coefficient (body z, up).
    pub cn: f64,
    /// Axial-force coefficient (body x, aft).
    pub ca: f64,
    /// Skin-friction part of the drag at zero lift.
    pub cd_friction: f64,
    /// Base-drag part.
    pub cd_base: f64,
    /// Elevon hinge-moment coefficient (on elevon area and chord), trailing-edge-down positive.
    pub ch_elevon: f64,
}

impl Coefficients {
    /// Lift over drag (0 when the drag is zero).
    pub fn lift_to_drag(&self) -> f64 {
        if self.cd == 0.0 {
            0.0
        } else {
            self.cl / self.cd
        }
    }
}

/// Dimensional forces of one evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Forces {
    /// Lift (N).
    pub lift_n: f64,
    /// Drag (N).
    pub drag_n: f64,
    /// Pitching moment about the centre of gravity, nose-up positive (N·m).
    pub moment_nm: f64,
}

/// Pressure-force coefficients of one regime solution.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Part {
    cn: f64,
    ca: f64,
    cm: f64,
    ch: f64,
}

impl Part {
    fn lerp(a: Part, b: Part, w: f64) -> Part {
        let l = |x: f64, y: f64| x + w * (y - x);
        Part {
            cn: l(a.cn, b.cn),
            ca: l(a.ca, b.ca),
            cm: l(a.cm, b.cm),
            ch: l(a.ch, b.ch),
        }
    }
}

/// A vehicle ready for evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Aerodynamics {
    pub(super) vehicle: Vehicle,
    pub(super) planform: Planform,
}

impl Aerodynamics {
    /// Validates `vehicle` and derives its planform.
    pub fn new(vehicle: Vehicle) -> Result<Self, AeroError> {
        vehicle.validate()?;
        Ok(Self {
            planform: vehicle.planform(),
            vehicle,
        })
    }

    /// The vehicle's parameters.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// The derived planform.
    pub fn planform(&self) -> &Planform {
        &self.planform
    }

    /// Moment arm (x − x_cg)/l of a station.
    #[inline]
    pub(super) fn arm(&self, x_m: f64) -> f64 {
        (x_m - self.vehicle.cg_m) / self.vehicle.reference_length_m
    }

    /// Assembles the wing's normal force at its centroid and an elevon increment.
    #[inline]
    fn linear_part(&self, cn_wing: f64, cn_elevon: f64, ca: f64, flap_load: f64, d: f64) -> Part {
        let p = &self.planform;
        Part {
            cn: cn_wing + cn_elevon,
            ca: ca + cn_elevon * d.sin(),
            cm: -(cn_wing * self.arm(p.centroid_m) + cn_elevon * self.arm(p.elevon_centroid_m)),
            ch: -0.5 * flap_load,
        }
    }

    /// Subsonic lifting surface with vortex lift, at `mach < 1`.
    fn subsonic(&self, mach: f64, a: f64, d: f64) -> Part {
        let p = &self.planform;
        let beta = (1.0 - mach * mach).sqrt();
        let kp = subsonic::delta_lift_slope(p.aspect_ratio, beta);
        let kv = subsonic::polhamus_kv(kp, p.aspect_ratio, p.cos_sweep);
        let (s, c) = a.sin_cos();
        let cn_wing = kp * s * c + kv * s * s.abs();
        // The elevon deflects the flow over the wing area it serves (S_e / chord ratio).
        let served = p.elevon_fraction / self.vehicle.elevon_chord_ratio;
        let slope_e = p.flap_effectiveness * kp * served;
        let cn_e = slope_e * d;
        self.linear_part(cn_wing, cn_e, 0.0, cn_wing + cn_e / p.elevon_fraction, d)
    }

    /// Linear supersonic theory, at `mach > 1`.
    fn supersonic(&self, mach: f64, a: f64, d: f64) -> Part {
        let p = &self.planform;
        let v = &self.vehicle;
        let beta = (mach * mach - 1.0).sqrt();
        let (cn_alpha, kv) = supersonic::delta_linear(beta, p.tan_apex_half_angle, p.cos_sweep);
        let (s, c) = a.sin_cos();
        let cn_wing = cn_alpha * s * c + kv * s * s.abs();
        let slope_e = supersonic::elevon_slope(beta, p.elevon_aspect_ratio);
        let cn_e = slope_e * p.elevon_fraction * d;
        let ca_wave =
            p.cd_wave_slender * supersonic::wave_drag_relief(beta, v.span_m, v.reference_length_m);
        self.linear_part(cn_wing, cn_e, ca_wave, cn_wing + slope_e * d, d)
    }

    /// The hypersonic panels summed.
    fn hypersonic(&self, mach: f64, a: f64, d: f64, nozzle_open: f64) -> Part {
        let loads = self.panels(mach, a, d, nozzle_open);
        let (cn, ca, cm) = loads.total();
        Part {
            cn,
            ca,
            cm,
            ch: loads.ch_elevon,
        }
    }

    /// The pressure forces with their regime blends.
    fn pressure(&self, mach: f64, a: f64, d: f64, nozzle_open: f64) -> Part {
        if mach <= TRANSONIC_START_MACH {
            self.subsonic(mach, a, d)
        } else if mach < SUPERSONIC_START_MACH {
            let w = transonic_weight(mach);
            let sub = self.subsonic(TRANSONIC_START_MACH, a, d);
            let sup = self.supersonic(SUPERSONIC_START_MACH, a, d);
            Part::lerp(sub, sup, w)
        } else if mach <= HYPERSONIC_START_MACH {
            self.supersonic(mach, a, d)
        } else if mach < HYPERSONIC_FULL_MACH {
            let w = ramp_c1(
                (mach - HYPERSONIC_START_MACH) / (HYPERSONIC_FULL_MACH - HYPERSONIC_START_MACH),
                HYPERSONIC_RAMP_END_FRACTION,
            );
            Part::lerp(
                self.supersonic(mach, a, d),
                self.hypersonic(mach, a, d, nozzle_open),
                w,
            )
        } else {
            self.hypersonic(mach, a, d, nozzle_open)
        }
    }

    /// Surface pressure coefficient of a flow turning `theta` at any Mach: Prandtl–Glauert
    /// thin-airfoil theory below 0.85, tangent wedge / Prandtl–Meyer above 1.2, blended between.
    fn surface_cp_any(theta: f64, mach: f64) -> f64 {
        let sup = |m: f64| hypersonic::tangent_wedge_cp(theta, (m * m - 1.0).sqrt());
        if mach <= TRANSONIC_START_MACH {
            subsonic::surface_cp(theta, mach)
        } else if mach < SUPERSONIC_START_MACH {
            let sub = subsonic::surface_cp(theta, TRANSONIC_START_MACH);
            sub + transonic_weight(mach) * (sup(SUPERSONIC_START_MACH) - sub)
        } else {
            sup(mach)
        }
    }

    /// Jet interference on the nozzle ramp, for the plume's boundary angle and fade-in weight
    /// `(theta_j, weight)` ([`jet::jet_boundary_angle`]).
    fn jet(&self, c: &FlightCondition, (theta_j, weight): (f64, f64)) -> Part {
        if weight == 0.0 {
            return Part::default();
        }
        let v = &self.vehicle;
        let a = c.alpha_rad;
        let dcp = Self::surface_cp_any(a + theta_j, c.mach) - Self::surface_cp_any(a, c.mach);
        let cn = weight * v.jet_interference_factor * v.nozzle_area_fraction * dcp;
        Part {
            cn,
            ca: -cn * v.nozzle_ramp_angle_rad.tan(),
            cm: -cn * self.arm(self.planform.nozzle_centroid_m),
            ch: 0.0,
        }
    }

    /// The coefficients at `c`; an error names the out-of-envelope input.
    pub fn evaluate(&self, c: &FlightCondition) -> Result<Coefficients, AeroError> {
        c.validate()?;
        let v = &self.vehicle;
        let p = &self.planform;
        let (m, a, d) = (c.mach, c.alpha_rad, c.elevon_rad);
        let plume = jet::jet_boundary_angle(c.nozzle_exit_pressure_ratio, c.nozzle_exit_mach);
        // The nozzle band carries the free stream only where no jet covers it (`panels`).
        let pr = self.pressure(m, a, d, 1.0 - plume.1);
        let jet = self.jet(c, plume);
        let te = c.ambient_temperature_k;
        let tw = friction::wall_temperature_k(te, m, v.wall_temperature_max_k);
        let cf = friction::cf_compressible(c.reynolds_number, m, te, tw);
        let cd_friction = v.friction_form_factor * v.wetted_area_ratio * cf;
        let cd_base = -base_pressure_coefficient(m) * p.base_fraction;
        let cd_nose =
            transonic_weight(m) * 0.5 * hypersonic::stagnation_cp_max(m.max(1.0)) * p.nose_fraction;
        let cn = pr.cn + jet.cn;
        let ca = pr.ca + jet.ca + cd_friction + cd_base + cd_nose;
        let (s, co) = a.sin_cos();
        Ok(Coefficients {
            cl: cn * co - ca * s,
            cd: cn * s + ca * co,
            cm: pr.cm + jet.cm,
            cn,
            ca,
            cd_friction,
            cd_base,
            ch_elevon: pr.ch,
        })
    }

    /// Lift, drag and moment at dynamic pressure `q_pa` (≥ 0).
    pub fn forces(&self, k: &Coefficients, q_pa: f64) -> Result<Forces, AeroError> {
        if !(q_pa.is_finite() && q_pa >= 0.0) {
            return Err(AeroError::input(
                "dynamic_pressure_pa",
                q_pa,
                "must be finite and not negative",
            ));
        }
        let qs = q_pa * self.vehicle.reference_area_m2;
        Ok(Forces {
            lift_n: qs * k.cl,
            drag_n: qs * k.cd,
            moment_nm: qs * self.vehicle.reference_length_m * k.cm,
        })
    }
}

/// The transonic blend weight: 0 at `M ≤ 0.85`, 1 at `M ≥ 1.2`.
#[inline]
pub fn transonic_weight(mach: f64) -> f64 {
    smoothstep((mach - TRANSONIC_START_MACH) / (SUPERSONIC_START_MACH - TRANSONIC_START_MACH))
}

/// Base pressure coefficient of the blunt base behind a turbulent boundary layer.
///
/// Subsonic `−0.13 (1 + 1.8 M²)` (Hoerner, *Fluid-Dynamic Drag*, ch. 3 and 16: about −0.13 at
/// low speed, deepening toward the transonic minimum); supersonic `−1/M²`, about 0.7 of the
/// vacuum limit `−2/(γM²)` (Hoerner ch. 16, the usual engineering fit); blended in the
/// transonic band like every other term.
#[inline]
pub fn base_pressure_coefficient(mach: f64) -> f64 {
    let sub = |m: f64| -0.13 * (1.0 + 1.8 * m * m);
    let sup = |m: f64| -1.0 / (m * m);
    if mach <= TRANSONIC_START_MACH {
        sub(mach)
    } else if mach < SUPERSONIC_START_MACH {
        let a = sub(TRANSONIC_START_MACH);
        a + transonic_weight(mach) * (sup(SUPERSONIC_START_MACH) - a)
    } else {
        sup(mach)
    }
}
