//! The constant-area control volume (eqs. 2.4.1.1–2.4.1.4): the exit state of a duct segment
//! from its mass flow ṁ, impulse function I = pA + ṁV and total enthalpy H, which the mixer
//! (3 → 4) and the burner (4 → 5) conserve. With p A = ṁ R T/V the impulse is
//! I(V) = ṁ (R T(V)/V + V), T(V) from h(T) = H − V²/2; I(V) is least at M = 1 (the Rayleigh–
//! Fanno limit: Shapiro 1953, §8.3), so a given I has a subsonic and a supersonic root, or none
//! (the flow is choked: more momentum deficit, heat or mass than the area can pass).
//!
//! The burner's exit is in chemical equilibrium ([`equilibrium_exit`]): it conserves ṁ, I and
//! H and is in equilibrium (NASA RP-1311) at once.

use super::gas::{Branch, Flow, Gas};
use super::ArccError;
use crate::thermo::{equilibrium_hp, ElementBudget, EquilibriumState};

/// Iteration cap of the sonic speed V = a(T(V)). The plain fixed point contracts by about
/// (γ−1)M²/2 ≈ 0.15 per iteration, so 40 reach 1e-13 from any start; the secant on
/// a(V) − V that [`sonic_speed`] runs converges superlinearly, in 3–4 evaluations from the
/// previous call's speed.
const SONIC_ITERATIONS: usize = 40;

/// What one duct solution leaves for the next (within a call and from the previous macro
/// step): the burner exit's equilibrium to start from, its sonic and exit speeds and flux
/// curvature, the burner products' equilibrium, and the ejector's matched pressure.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ExitWarm {
    /// The last equilibrium state solved.
    pub equilibrium: Option<EquilibriumState>,
    /// The last sonic speed (m/s).
    pub sonic_speed_m_s: Option<f64>,
    /// The slope of a(V) − V at the last sonic speed (the last secant, dimensionless): the
    /// next sonic search's first step is Newton's from it.
    pub sonic_slope: Option<f64>,
    /// The last exit speed (m/s).
    pub exit_speed_m_s: Option<f64>,
    /// The last burner products' equilibrium ([`super::burner`]).
    pub products: Option<EquilibriumState>,
    /// The curvature k of the exit's mass-flux residual about the sonic point at the last
    /// exit, 2 margin/(V − V*)² (per (m/s)²): the quadratic model that starts the next exit
    /// root ([`equilibrium_exit`]).
    pub exit_flux_curvature: Option<f64>,
    /// The ejector's last matched pressure p3 (Pa) and the slope of its area residual there
    /// (per Pa): Newton's start of the next pressure match ([`super::duct`]).
    pub ejector_p3_pa: Option<f64>,
    /// See `ejector_p3_pa`.
    pub ejector_fill_slope: Option<f64>,
    /// The last duct-fuel scale at the burner's choking limit and its slope (scram,
    /// `FuelLimited`, or the ejector in Fabri's supersonic regime): where the next limit's
    /// search starts ([`super::cycle`]).
    pub fuel_limit: Option<super::limits::FuelLimit>,
    /// The ejector's last air flow at the Fabri limit (kg/s), while it stays there: the next
    /// call finds the limit from it by its fill alone and solves the duct once.
    pub fabri_air_kg_s: Option<f64>,
}

/// Relative tolerance of the sonic speed of [`equilibrium_exit`]. The flux is stationary
/// there, so the choking margin's error is the square of this (1e-18): the speed itself is
/// needed only to split the two branches.
const SONIC_REL_TOL: f64 = 1e-9;

/// Choking margin below which the burner exit is taken to be the sonic point (module
/// [`equilibrium_exit`]): the roots there are √margin from it, 1e-4 of the speed at 1e-8.
const SONIC_SNAP_MARGIN: f64 = 1e-8;

/// A solved segment exit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exit {
    /// The exit stream.
    pub flow: Flow,
    /// Choking margin (I − I*)/I ≥ 0: how far the impulse is above its sonic minimum.
    pub margin: f64,
}

/// The sonic state for (ṁ, H) of `gas` and its impulse per unit mass flow I*/ṁ: the root of
/// f(T) = h0 − h(T) − γ(T) R T/2 (V² = 2(h0 − h) = a²) by Newton's method in T with
/// f' ≈ −(cp + γR/2) (dγ/dT left out: the iteration still converges, superlinearly for the
/// slowly varying γ), one property evaluation per iterate where the fixed point
/// V = a(T(h0 − V²/2)) needed a temperature solve per iterate and 10–15 iterates.
fn sonic(gas: &Gas, h0: f64, t_guess: f64) -> Result<(f64, f64, f64), ArccError> {
    let r = gas.gas_constant_j_kg_k();
    let t0 = gas.t_from_h(h0, t_guess)?;
    let mut t = t0 / 1.15;
    for _ in 0..SONIC_ITERATIONS {
        let f = gas.at(t, 1e5);
        let excess = h0 - f.enthalpy_j_kg - 0.5 * f.gamma * r * t;
        let next = (t + excess / (f.cp_j_kg_k + 0.5 * f.gamma * r)).clamp(0.3 * t0, t0);
        let done = (next - t).abs() < 1e-13 * t;
        t = next;
        if done {
            break;
        }
    }
    let v = gas.at(t, 1e5).speed_of_sound_m_s;
    Ok((v, t, r * t / v + v))
}

/// The frozen exit of `gas` with mass flow `mdot`, impulse `impulse_n` and total enthalpy
/// `h0` through `area_m2`, on `branch`. `Err(ThermalChoke)` carries the (negative) margin.
pub fn frozen_exit(
    gas: &Gas,
    mdot: f64,
    impulse_n: f64,
    h0: f64,
    area_m2: f64,
    branch: Branch,
    t_guess: f64,
) -> Result<Exit, ArccError> {
    let r = gas.gas_constant_j_kg_k();
    let target = impulse_n / mdot;
    let (v_s, t_s, i_s) = sonic(gas, h0, t_guess)?;
    let margin = (target - i_s) / target;
    if margin < 0.0 {
        return Err(ArccError::ThermalChoke { margin });
    }
    let v_max = (2.0 * (h0 - gas.at(61.0, 1e5).enthalpy_j_kg))
        .max(0.0)
        .sqrt();
    let (lo, hi) = match branch {
        Branch::Subsonic => (v_s * 1e-6, v_s),
        Branch::Supersonic => (v_s, v_max.max(v_s * 1.000_001)),
    };
    let mut t = t_s;
    let mut residual = |v: f64| match gas.t_from_h(h0 - 0.5 * v * v, t) {
        Ok(tt) => {
            t = tt;
            (r * tt / v + v) / target - 1.0
        }
        Err(_) => f64::NAN,
    };
    let root = crate::numerics::brent(&mut residual, lo, hi, 1e-13 * v_s, 200).map_err(|_| {
        ArccError::NotConverged {
            what: "constant-area control volume",
        }
    })?;
    let v = root.x;
    let t = gas.t_from_h(h0 - 0.5 * v * v, t_s)?;
    Ok(Exit {
        flow: Flow {
            gas: *gas,
            t_k: t,
            p_pa: mdot * r * t / (area_m2 * v),
            v_m_s: v,
            mass_flow_kg_s: mdot,
        },
        margin,
    })
}

/// The equilibrium of `elements` at (h, p), started from `warm` when given and cold if that
/// fails (a warm start from a far state can fail where a cold start converges); `what` names
/// the state in the error.
pub(super) fn equilibrium_warm_or_cold(
    elements: &ElementBudget,
    h_j_kg: f64,
    p_pa: f64,
    warm: Option<&EquilibriumState>,
    what: &'static str,
) -> Result<EquilibriumState, ArccError> {
    equilibrium_hp(elements, h_j_kg, p_pa, warm)
        .or_else(|_| equilibrium_hp(elements, h_j_kg, p_pa, None))
        .map_err(|source| ArccError::Thermo { what, source })
}

/// The sonic search's result: the speed, whether it converged, and the last secant slope of
/// a(V) − V (the next search's Newton start).
struct Sonic {
    v_m_s: f64,
    converged: bool,
    slope: Option<f64>,
}

/// The root of `speed_of_sound(V) − V` from `start`, below `v_cap`: the equilibrium sonic
/// speed. `speed_of_sound` is `None` where the state at V does not exist (below the species
/// data), and the speed then halves. The first step is Newton's with `slope` (the previous
/// search's last secant) when given, else the fixed point's V₁ = a(V₀); the next ones the
/// secant through the last two (Steffensen's acceleration of the same map); a step that
/// leaves (0, v_cap) falls back to the fixed-point step. It stops at the first V with
/// |a(V) − V| < SONIC_REL_TOL·V and returns that V, the last one evaluated (the flux is
/// stationary there, so its value at V is the margin to 1e-18), converged; not converged,
/// with the last step's V, when SONIC_ITERATIONS pass first.
fn sonic_speed(
    start: f64,
    slope: Option<f64>,
    v_cap: f64,
    mut speed_of_sound: impl FnMut(f64) -> Option<f64>,
) -> Sonic {
    let mut v = start;
    let mut last: Option<(f64, f64)> = None;
    let mut secant = None;
    let mut first = slope.filter(|m| m.is_finite() && *m < 0.0);
    for _ in 0..SONIC_ITERATIONS {
        let Some(a) = speed_of_sound(v) else {
            v *= 0.5;
            (last, first) = (None, None);
            continue;
        };
        let a = a.min(v_cap);
        let f = a - v;
        if let Some((v0, f0)) = last.filter(|(v0, _)| *v0 != v) {
            secant = Some((f - f0) / (v - v0)).filter(|m: &f64| m.is_finite() && *m != 0.0);
        }
        if f.abs() < SONIC_REL_TOL * v {
            return Sonic {
                v_m_s: v,
                converged: true,
                slope: secant,
            };
        }
        let next = match (last, first.take()) {
            (Some((v0, f0)), _) if f != f0 => v - f * (v - v0) / (f - f0),
            (None, Some(m)) => v - f / m,
            _ => a,
        };
        last = Some((v, f));
        v = if next > 0.0 && next < v_cap { next } else { a };
    }
    Sonic {
        v_m_s: v,
        converged: false,
        slope: secant,
    }
}

/// The rounding level of the exit's relative mass-flux residual ρVA/ṁ − 1: the equilibrium
/// density is converged to round-off (a few 1e-15 between warm starts, as measured), so a
/// residual below 1e-13 is a root, mass conserved to 1e-13. Near the choking limit the flux
/// is flat, and that noise over its slope is a few 1e-9 m/s, above the speed tolerance.
const FLUX_ROUNDING: f64 = 1e-13;

/// The equilibrium exit of the unburnt mixture `unburnt` (its element budget) with mass flow
/// `mdot`, impulse `impulse_n` and total enthalpy `h0` through `area_m2`, on `branch`.
///
/// The unknown is the speed V: p(V) = (I − ṁV)/A, h(V) = H − V²/2 and the state is the
/// equilibrium at (h, p) ([`crate::thermo::equilibrium_hp`]); the residual is the mass flux
/// ρ(V) V A − ṁ. It rises from −ṁ at rest to a maximum at the (equilibrium) sonic point and
/// falls back to −ṁ at p = 0: the two roots are the subsonic and supersonic exits, and a
/// negative maximum is thermal choking. The maximum is at the equilibrium sonic speed
/// (`sonic_speed`); each root by Newton's method from a quadratic model of the flux about
/// it ([`crate::numerics::newton_near`]), else by Brent. The state of the last speed tried is
/// kept, so the root's own equilibrium is not solved twice.
#[allow(clippy::too_many_arguments)]
pub fn equilibrium_exit(
    unburnt: &Gas,
    mdot: f64,
    impulse_n: f64,
    h0: f64,
    area_m2: f64,
    branch: Branch,
    hints: &mut ExitWarm,
) -> Result<(Exit, EquilibriumState), ArccError> {
    let elements = ElementBudget::from_moles_per_kg(unburnt.moles_per_kg());
    let v_top = impulse_n / mdot;
    // The last speed tried, its state (the next solve's warm start) and its flux.
    let mut at = LastSpeed {
        state: hints.equilibrium.take(),
        v: f64::NAN,
        flux: f64::NAN,
    };
    let state = |v: f64, at: &mut LastSpeed| -> Result<f64, ArccError> {
        let p = (impulse_n - mdot * v) / area_m2;
        let h = h0 - 0.5 * v * v;
        let s = equilibrium_warm_or_cold(
            &elements,
            h,
            p,
            at.state.as_ref(),
            "burner exit equilibrium",
        );
        at.v = f64::NAN;
        let s = s?;
        let a = s.speed_of_sound_m_s;
        at.flux = s.density_kg_m3 * v * area_m2 / mdot - 1.0;
        (at.state, at.v) = (Some(s), v);
        Ok(a)
    };
    // A speed whose static state lies below the species data passes nothing.
    let flux = |v: f64, at: &mut LastSpeed| match state(v, at) {
        Ok(_) => at.flux,
        Err(_) => -1.0,
    };
    // The sonic point, where the flux is largest; the previous sonic speed starts it.
    let start = hints
        .sonic_speed_m_s
        .filter(|v| *v > 0.0 && *v < 0.999 * v_top)
        .unwrap_or(0.3 * v_top);
    let sonic = sonic_speed(start, hints.sonic_slope, 0.999 * v_top, |v| {
        state(v, &mut at).ok()
    });
    let (v_s, evaluated) = (sonic.v_m_s, sonic.converged);
    hints.sonic_slope = sonic.slope;
    let margin = if evaluated && at.v == v_s {
        at.flux
    } else {
        flux(v_s, &mut at)
    };
    if margin.is_nan() || margin < 0.0 {
        hints.equilibrium = at.state;
        return Err(ArccError::ThermalChoke {
            margin: if margin.is_finite() { margin } else { -1.0 },
        });
    }
    let (lo, hi) = match branch {
        Branch::Subsonic => (1e-4 * v_top, v_s),
        Branch::Supersonic => (v_s, 0.999_999 * v_top),
    };
    hints.sonic_speed_m_s = Some(v_s);
    let tol = 1e-12 * v_top;
    // A closure that asks for choking (the ram phase) lands within its tolerance of the sonic
    // point, where the two roots move as the square root of the margin: 1e-9 of total
    // pressure moved the exit speed by 3e-5 and the thrust by 1.3e-6. Below
    // `SONIC_SNAP_MARGIN` the exit is the sonic point itself, and no root is sought.
    let v = if margin < SONIC_SNAP_MARGIN {
        v_s
    } else {
        // Newton from the flux's quadratic model about the sonic point, f(V) ≈ margin −
        // k (V − V*)²/2, with the curvature k of the previous exit: the guess is
        // V* ∓ √(2 margin/k) on this branch and the slope there ±√(2 margin k). Near the
        // choking limit (an ejector at its exit-choked root) the root moves as √margin and a
        // guess from the last exit speed alone is far off; elsewhere k changes little between
        // neighbouring duct solutions. Then a bracket near the previous exit, else the whole
        // branch.
        let below = if branch == Branch::Subsonic {
            1.0
        } else {
            -1.0
        };
        let model = hints
            .exit_flux_curvature
            .filter(|k| k.is_finite() && *k > 0.0)
            .map(|k| {
                let dv = (2.0 * margin / k).sqrt();
                (v_s - below * dv, below * (2.0 * margin * k).sqrt())
            });
        let newton = model.and_then(|(g, m)| {
            crate::numerics::newton_near(
                |v| flux(v, &mut at),
                g,
                m,
                lo,
                hi,
                tol,
                FLUX_ROUNDING,
                crate::numerics::WARM_START_POINTS,
                crate::numerics::Side::Any,
            )
        });
        let guess = hints.exit_speed_m_s.filter(|v| *v > lo && *v < hi);
        let near = || {
            guess.and_then(|g| {
                crate::numerics::brent_near(|v| flux(v, &mut at), g, 1e-4 * g, lo, hi, tol, 200)
                    .ok()
            })
        };
        match newton.or_else(near) {
            Some(root) => root.x,
            None => crate::numerics::brent(|v| flux(v, &mut at), lo, hi, tol, 200)?.x,
        }
    };
    hints.exit_speed_m_s = Some(v);
    if margin >= SONIC_SNAP_MARGIN {
        hints.exit_flux_curvature =
            Some(2.0 * margin / ((v - v_s) * (v - v_s))).filter(|k| k.is_finite() && *k > 0.0);
    }
    if at.v != v {
        state(v, &mut at)?;
    }
    let s = at.state.clone().expect("the exit state was just solved");
    hints.equilibrium = at.state;
    let flow = Flow {
        gas: Gas::new(s.moles_per_kg),
        t_k: s.temperature_k,
        p_pa: s.pressure_pa,
        v_m_s: v,
        mass_flow_kg_s: mdot,
    };
    Ok((Exit { flow, margin }, s))
}

/// The exit search's last speed tried: its equilibrium (also the next solve's warm start),
/// the speed it is at (NaN after a failed solve) and the flux there.
struct LastSpeed {
    state: Option<EquilibriumState>,
    v: f64,
    flux: f64,
}
