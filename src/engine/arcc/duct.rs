//! The duct, 1 → 5: struts, ejector (2 → 3), mixing (3 → 4) and burning (4 → 5), for a given
//! air flow and air total pressure. The closures in [`super::cycle`] vary those two.
//!
//! - Struts (1 → 2): their drag C_D q1 A_frontal is a loss of the air's total pressure over
//!   the passage beside them, Δp0 = D/A_passage; the passage must not choke.
//! - Ejector (2 → 3), Fabri & Siestrunck / Addy: the plume and the air each go isentropically
//!   to the common static pressure p3, and their areas fill the duct, A_p(p3) + A_s(p3) = A.
//!   The air may not pass M = 1 at station 3: when even the sonic air needs more area than the
//!   plume leaves, the air flow is at the Fabri limit ([`ArccError::Choked`]).
//! - Mixing (3 → 4): constant area; mass, I (less wall friction) and H conserved.
//! - Burning (4 → 5): constant area; the duct fuel injected at the head (no axial momentum,
//!   eq. 2.4.1.28 with y = 0, a frozen ṁ, I, H step), then marched along x with the influence
//!   coefficients ([`super::burner`]: heat release by a mixing efficiency, local wall friction,
//!   wall heat and the transpiration coolant it sizes). The exit is the equilibrium control
//!   volume on ṁ5 = ṁ_head + ṁ_coolant, I5 = I4 − ∫τ_w dA_w (the march's friction) and
//!   H5 with the coolant at its supply enthalpy: the wall heat is carried back to the stream
//!   by the hydrogen that cooled it (regenerative), so the duct is adiabatic overall.
//! - Friction of the mixer (3 → 4): the compressible turbulent flat plate (Van Driest II,
//!   [`crate::aero::friction`]) or the fully rough wall (Schlichting, *Boundary-Layer Theory*,
//!   7th ed., eq. 21.29, c_f = (2.87 + 1.58 log10(L/k))^−2.5), whichever is larger, at the
//!   segment's entry state; the burner's is the same law at the local state.

use super::burner::{self, Marched};
use super::control_volume::{equilibrium_exit, equilibrium_warm_or_cold, frozen_exit, ExitWarm};
use super::gas::{at_area, Branch, Flow, Gas};
use super::primary::PrimaryState;
use super::{ArccError, ArccParams};
use crate::aero::friction::{cf_compressible, cf_fully_rough, reynolds_number};
use crate::thermo::ElementBudget;

/// The station named by the [`ArccError::Choked`] of the air at the Fabri limit.
const FABRI: &str = "ejector (Fabri limit)";

/// H2 mass per kg of air at stoichiometry: 2 × 2.016 g per 31.998 g O2, O2 mass fraction
/// 0.2314 in dry air.
pub const STOICHIOMETRIC_H2_AIR: f64 = 0.029_16;

/// Everything the duct needs besides the two unknowns.
pub struct DuctInputs<'a> {
    /// Geometry.
    pub params: &'a ArccParams,
    /// The rockets.
    pub primary: &'a PrimaryState,
    /// The air at station 1 (static state; its mass flow is replaced by the air flow).
    pub air_at_1: Flow,
    /// Air stagnation temperature (K).
    pub air_t0_k: f64,
    /// Overall equivalence ratio asked of the duct fuel.
    pub duct_equivalence_ratio: f64,
    /// Hydrogen as a frozen gas.
    pub hydrogen: Gas,
}

impl DuctInputs<'_> {
    /// The duct fuel (kg/s) for `air_kg_s` of air at the fuel scale `scale`: what the asked
    /// overall equivalence ratio needs beyond the hydrogen in the rockets' exhaust (its excess
    /// over their own oxygen, stoichiometric O/F 7.937), none where that excess suffices.
    pub fn duct_fuel_kg_s(&self, air_kg_s: f64, scale: f64) -> f64 {
        let of = self.primary.mixture_ratio;
        let h2_excess = self.primary.mass_flow_kg_s * (1.0 - of / 7.937).max(0.0) / (1.0 + of);
        scale
            * (self.duct_equivalence_ratio * STOICHIOMETRIC_H2_AIR * air_kg_s - h2_excess).max(0.0)
    }
}

/// The duct's stations for one air flow.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DuctSolution {
    /// Air at station 1.
    pub air_1: Flow,
    /// Air at station 2 (beside the struts).
    pub air_2: Flow,
    /// Plume at station 3.
    pub primary_3: Flow,
    /// Air at station 3.
    pub air_3: Flow,
    /// Mixed, at station 4.
    pub mixed_4: Flow,
    /// Burned, at station 5.
    pub burned_5: Flow,
    /// Choking margin of the burner exit.
    pub margin: f64,
    /// The branch of the mixed and burned flow (stations 4 and 5). A supersonic exit expands
    /// on the ramp even where its frozen Mach number is just below 1 (its equilibrium Mach
    /// number is not).
    pub mixed_branch: Branch,
    /// Duct hydrogen injected (kg/s).
    pub duct_fuel_kg_s: f64,
    /// Transpiration coolant hydrogen (kg/s).
    pub coolant_kg_s: f64,
    /// Strut drag (N).
    pub strut_drag_n: f64,
    /// Wall friction over mixing and burning (N).
    pub friction_n: f64,
    /// The burner's march: wall friction, wall heat, coolant and profile.
    pub burner: Marched,
}

/// The branches of the duct's flow: the air's (stations 1–3) and the mixed and burned flow's
/// (stations 4–5). One branch for both is the usual duct ([`From<Branch>`]); subsonic air with
/// a supersonic mixed flow is Fabri's supersonic regime of the ejector, where the air is choked
/// beside the plume and the back pressure does not reach upstream (Fabri & Siestrunck 1958;
/// Addy 1981).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Branches {
    /// The air's branch, stations 1 to 3.
    pub air: Branch,
    /// The mixed and burned flow's branch, stations 4 and 5.
    pub mixed: Branch,
}

impl From<Branch> for Branches {
    fn from(b: Branch) -> Self {
        Self { air: b, mixed: b }
    }
}

/// The air on its way to the ejector: stations 1 and 2, and at rest and sonic behind the
/// struts (their drag a loss of its total pressure).
struct Passage {
    air_1: Flow,
    air_2: Flow,
    air_rest: Flow,
    sonic: Flow,
    strut_drag: f64,
}

fn passage(
    d: &DuctInputs,
    air_kg_s: f64,
    air_p0_pa: f64,
    branch: Branch,
) -> Result<Passage, ArccError> {
    let p = d.params;
    let passage = p.strut_passage_area_m2();
    let air_1 = match branch {
        Branch::Subsonic => at_area(
            d.air_at_1.gas,
            d.air_t0_k,
            air_p0_pa,
            air_kg_s,
            p.duct_area_m2(),
            Branch::Subsonic,
        )?,
        Branch::Supersonic => Flow {
            mass_flow_kg_s: air_kg_s,
            ..d.air_at_1
        },
    };
    let rho_v2 = air_1.props().density_kg_m3 * air_1.v_m_s * air_1.v_m_s;
    let frontal = p.rocket_exit_area_m2() + p.strut_blockage_m2;
    let strut_drag = p.strut_drag_coefficient * 0.5 * rho_v2 * frontal;
    let p0_2 = (air_p0_pa - strut_drag / passage).max(0.5 * air_p0_pa);
    let air_2 = at_area(d.air_at_1.gas, d.air_t0_k, p0_2, air_kg_s, passage, branch)?;
    let air_rest = Flow::at_rest(air_2.gas, d.air_t0_k, p0_2, air_2.mass_flow_kg_s);
    let sonic = air_rest.sonic()?;
    Ok(Passage {
        air_1,
        air_2,
        air_rest,
        sonic,
        strut_drag,
    })
}

/// The duct's fill at the ejector pressure `p3`: the plume's and the air's isentropic areas
/// over the duct's, less 1. A pressure a stream cannot reach isentropically (above its
/// stagnation pressure, or so low that its temperature leaves the species data) needs an
/// unbounded area.
fn fill_at(prim: &Flow, air_rest: &Flow, area: f64, p3: f64) -> f64 {
    let stream_area = |f: Result<Flow, ArccError>| f.map_or(f64::INFINITY, |f| f.area_m2());
    let a = stream_area(prim.isentropic_to(p3)) + stream_area(air_rest.isentropic_to(p3));
    (a / area - 1.0).min(1e3)
}

/// The subsonic duct's fill where `air_kg_s` of air at total pressure `air_p0_pa` is sonic
/// beside the plume: negative while the air passes, zero at the Fabri limit, positive beyond
/// it (and 1 where the air chokes before, at station 1 or beside the struts). Continuous in the
/// air flow, so the Fabri limit is a root of its own, found without solving the duct.
pub fn fabri_fill(d: &DuctInputs, air_kg_s: f64, air_p0_pa: f64) -> f64 {
    match passage(d, air_kg_s, air_p0_pa, Branch::Subsonic) {
        Ok(a) => fill_at(
            &d.primary.exit,
            &a.air_rest,
            d.params.duct_area_m2(),
            a.sonic.p_pa,
        ),
        Err(_) => 1.0,
    }
}

/// True where `air_kg_s` of air at total pressure `air_p0_pa` chokes on its subsonic way to
/// the ejector (station 1 or beside the struts) before it reaches the plume: the choke that
/// [`solve`] reports ahead of the Fabri limit's.
pub fn air_passage_chokes(d: &DuctInputs, air_kg_s: f64, air_p0_pa: f64) -> bool {
    matches!(
        passage(d, air_kg_s, air_p0_pa, Branch::Subsonic),
        Err(ArccError::Choked { .. })
    )
}

/// Skin-friction coefficient of a wall of length `length_m` under `f`.
fn cf(p: &ArccParams, f: &Flow, length_m: f64) -> f64 {
    let props = f.props();
    let re = reynolds_number(props.density_kg_m3, f.v_m_s, length_m, f.t_k).max(1e3);
    let smooth = cf_compressible(re, f.mach(), f.t_k, p.wall_temperature_k);
    smooth.max(cf_fully_rough(length_m, p.wall_roughness_m))
}

/// The friction force of a duct segment (N).
fn friction(p: &ArccParams, f: &Flow, length_m: f64) -> f64 {
    let wall = 2.0 * (p.capture_width_m + p.capture_height_m) * length_m;
    let q = 0.5 * f.props().density_kg_m3 * f.v_m_s * f.v_m_s;
    cf(p, f, length_m) * q * wall
}

/// The duct for `air_kg_s` of air at total pressure `air_p0_pa` (ahead of the struts), with
/// the air on `branches.air`, the mixture and the burned gas on `branches.mixed`, the duct
/// fuel scaled by `fuel_scale`.
pub fn solve(
    d: &DuctInputs,
    air_kg_s: f64,
    air_p0_pa: f64,
    branches: impl Into<Branches>,
    fuel_scale: f64,
    warm: &mut ExitWarm,
) -> Result<DuctSolution, ArccError> {
    let Branches { air: branch, mixed } = branches.into();
    let p = d.params;
    let area = p.duct_area_m2();
    let prim = d.primary.exit;
    let Passage {
        air_1,
        air_2,
        air_rest,
        sonic,
        strut_drag,
    } = passage(d, air_kg_s, air_p0_pa, branch)?;
    let p0_2 = air_rest.p_pa;
    let fill = |p3: f64| fill_at(&prim, &air_rest, area, p3);
    // The sonic air is the narrowest it can be. On the supersonic branch a plume that cannot
    // reach that pressure (its stagnation pressure is lower) fills the duct only at lower
    // pressures: step down from p* until the two fit.
    let mut top = sonic.p_pa;
    let mut at_sonic = fill(top);
    if branch == Branch::Supersonic {
        for _ in 0..40 {
            if at_sonic < 0.0 {
                break;
            }
            top *= 0.7;
            at_sonic = fill(top);
        }
    }
    if at_sonic.is_nan() || at_sonic >= 0.0 {
        return Err(ArccError::Choked {
            station: FABRI,
            sonic_area_m2: sonic.area_m2(),
            area_m2: area - prim.isentropic_to(sonic.p_pa).map_or(0.0, |f| f.area_m2()),
        });
    }
    let (lo, hi) = match branch {
        Branch::Subsonic => (sonic.p_pa, p0_2 * (1.0 - 1e-12)),
        Branch::Supersonic => (top * 1e-6, top),
    };
    // Newton from the previous solution's p3 and slope (consecutive duct solutions differ
    // by a small change of air flow or pressure), else Brent over the branch.
    let tol = 1e-12 * p0_2;
    let mut trail = crate::numerics::Trail::default();
    let mut fill_tried = |p3: f64| trail.push(p3, fill(p3));
    let newton = warm
        .ejector_p3_pa
        .filter(|p3| *p3 > lo && *p3 < hi)
        .zip(warm.ejector_fill_slope)
        .and_then(|(g, m)| {
            crate::numerics::newton_near(
                &mut fill_tried,
                g,
                m,
                lo,
                hi,
                tol,
                0.0,
                crate::numerics::WARM_START_POINTS,
                crate::numerics::Side::Any,
            )
        });
    let p3 = match newton {
        Some(r) => r.x,
        None => {
            crate::numerics::brent(&mut fill_tried, lo, hi, tol, 200)
                .map_err(|_| ArccError::NotConverged {
                    what: "ejector pressure match",
                })?
                .x
        }
    };
    if let Some(m) = trail.slope_at(p3, 10.0 * tol) {
        warm.ejector_fill_slope = Some(m);
    }
    warm.ejector_p3_pa = Some(p3);
    let primary_3 = prim.isentropic_to(p3)?;
    let air_3 = air_rest.isentropic_to(p3)?;
    // Mixing 3 → 4.
    let mdot4 = primary_3.mass_flow_kg_s + air_3.mass_flow_kg_s;
    let f_mix = friction(p, &air_3, p.mixing_length_m);
    let i4 =
        p3 * area + primary_3.mass_flow_kg_s * primary_3.v_m_s + air_3.mass_flow_kg_s * air_3.v_m_s
            - f_mix;
    let h4 = (primary_3.mass_flow_kg_s * primary_3.total_enthalpy_j_kg()
        + air_3.mass_flow_kg_s * air_3.total_enthalpy_j_kg())
        / mdot4;
    let gas4 = Gas::blend(
        &primary_3.gas,
        primary_3.mass_flow_kg_s,
        &air_3.gas,
        air_3.mass_flow_kg_s,
    );
    let mixed_4 = frozen_exit(&gas4, mdot4, i4, h4, area, mixed, air_3.t_k)?.flow;
    // Burning 4 → 5.
    let duct_fuel = d.duct_fuel_kg_s(air_kg_s, fuel_scale);
    let h_h2 = d.hydrogen.at(burner::COOLANT_SUPPLY_T_K, 1e5).enthalpy_j_kg;
    // The duct fuel joins at the head (no axial momentum): ṁ, I and H conserved, frozen.
    let head_kg_s = mdot4 + duct_fuel;
    let h_head = (mdot4 * h4 + duct_fuel * h_h2) / head_kg_s;
    let gas_head = Gas::blend(&gas4, mdot4, &d.hydrogen, duct_fuel);
    let head = if duct_fuel > 0.0 {
        let i = mixed_4.impulse_n(area);
        frozen_exit(&gas_head, head_kg_s, i, h_head, area, mixed, mixed_4.t_k)?.flow
    } else {
        mixed_4
    };
    // The products of the head mixture: its equilibrium at the head's static h and p.
    let elements = ElementBudget::from_moles_per_kg(gas_head.moles_per_kg());
    let h_static = h_head - 0.5 * head.v_m_s * head.v_m_s;
    let products = equilibrium_warm_or_cold(
        &elements,
        h_static,
        head.p_pa,
        warm.products.as_ref(),
        "burner products",
    )?;
    let products_gas = Gas::new(products.moles_per_kg);
    warm.products = Some(products);
    let marched = burner::march(p, &head, &products_gas, &d.hydrogen, area)?;
    // The exit: the head stream and the coolant (at its supply enthalpy: the wall heat came
    // back with it) in equilibrium, with the marched wall friction.
    let coolant = marched.coolant_kg_s;
    let mdot5 = head_kg_s + coolant;
    let h5 = (head_kg_s * h_head + coolant * h_h2) / mdot5;
    let i5 = head.impulse_n(area) - marched.friction_n;
    let unburnt = Gas::blend(&gas_head, head_kg_s, &d.hydrogen, coolant);
    let (burned, _) = equilibrium_exit(&unburnt, mdot5, i5, h5, area, mixed, warm)?;
    Ok(DuctSolution {
        air_1,
        air_2,
        primary_3,
        air_3,
        mixed_4,
        burned_5: burned.flow,
        margin: burned.margin,
        mixed_branch: mixed,
        duct_fuel_kg_s: duct_fuel,
        coolant_kg_s: coolant,
        strut_drag_n: strut_drag,
        friction_n: f_mix + marched.friction_n,
        burner: marched,
    })
}
