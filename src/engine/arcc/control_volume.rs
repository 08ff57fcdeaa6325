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

/// Fixed-point iterations for the sonic speed V = a(T(V)): the map contracts by about
/// (γ−1)M²/2 ≈ 0.15 per iteration, so 40 reach 1e-13.
const SONIC_ITERATIONS: usize = 40;

/// What one burner-exit solution leaves for the next (within a call and from the previous
/// macro step): the equilibrium to start from, and the sonic and exit speeds to search near.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ExitWarm {
    /// The last equilibrium state solved.
    pub equilibrium: Option<EquilibriumState>,
    /// The last sonic speed (m/s).
    pub sonic_speed_m_s: Option<f64>,
    /// The last exit speed (m/s).
    pub exit_speed_m_s: Option<f64>,
    /// The last burner products' equilibrium ([`super::burner`]).
    pub products: Option<EquilibriumState>,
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

/// The sonic state for (ṁ, H) of `gas` and its impulse per unit mass flow I*/ṁ.
fn sonic(gas: &Gas, h0: f64, t_guess: f64) -> Result<(f64, f64, f64), ArccError> {
    let r = gas.gas_constant_j_kg_k();
    let mut t = gas.t_from_h(h0, t_guess)? / 1.15;
    let mut v = gas.at(t, 1e5).speed_of_sound_m_s;
    for _ in 0..SONIC_ITERATIONS {
        t = gas.t_from_h(h0 - 0.5 * v * v, t)?;
        let v_new = gas.at(t, 1e5).speed_of_sound_m_s;
        let done = (v_new - v).abs() < 1e-13 * v;
        v = v_new;
        if done {
            break;
        }
    }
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

/// The equilibrium exit of the unburnt mixture `unburnt` (its element budget) with mass flow
/// `mdot`, impulse `impulse_n` and total enthalpy `h0` through `area_m2`, on `branch`.
///
/// The unknown is the speed V: p(V) = (I − ṁV)/A, h(V) = H − V²/2 and the state is the
/// equilibrium at (h, p) ([`crate::thermo::equilibrium_hp`]); the residual is the mass flux
/// ρ(V) V A − ṁ. It rises from −ṁ at rest to a maximum at the (equilibrium) sonic point and
/// falls back to −ṁ at p = 0: the two roots are the subsonic and supersonic exits, and a
/// negative maximum is thermal choking. The maximum is at the equilibrium sonic speed, found
/// by fixed point; each root by Brent.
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
    let warm = &mut hints.equilibrium;
    let elements = ElementBudget::from_moles_per_kg(unburnt.moles_per_kg());
    let v_top = impulse_n / mdot;
    let state = |v: f64, warm: &mut Option<EquilibriumState>| {
        let p = (impulse_n - mdot * v) / area_m2;
        let h = h0 - 0.5 * v * v;
        let s =
            equilibrium_warm_or_cold(&elements, h, p, warm.as_ref(), "burner exit equilibrium")?;
        *warm = Some(s.clone());
        Ok::<_, ArccError>(s)
    };
    let flux = |v: f64, warm: &mut Option<EquilibriumState>| -> f64 {
        // A speed whose static state lies below the species data passes nothing.
        match state(v, warm) {
            Ok(s) => s.density_kg_m3 * v * area_m2 / mdot - 1.0,
            Err(_) => -1.0,
        }
    };
    // The sonic point, where the flux is largest: V = a_eq(state(V)) by fixed point (the map
    // contracts like the frozen one, see SONIC_ITERATIONS); a speed beyond the data halves.
    // The previous sonic speed starts it when there is one.
    let mut v_s = hints
        .sonic_speed_m_s
        .filter(|v| *v > 0.0 && *v < 0.999 * v_top)
        .unwrap_or(0.3 * v_top);
    for _ in 0..SONIC_ITERATIONS {
        match state(v_s, warm) {
            Ok(st) => {
                let next = st.speed_of_sound_m_s.min(0.999 * v_top);
                let done = (next - v_s).abs() < SONIC_REL_TOL * v_s;
                v_s = next;
                if done {
                    break;
                }
            }
            Err(_) => v_s *= 0.5,
        }
    }
    let margin = flux(v_s, warm);
    if margin.is_nan() || margin < 0.0 {
        return Err(ArccError::ThermalChoke {
            margin: if margin.is_finite() { margin } else { -1.0 },
        });
    }
    let (lo, hi) = match branch {
        Branch::Subsonic => (1e-4 * v_top, v_s),
        Branch::Supersonic => (v_s, 0.999_999 * v_top),
    };
    // At the choking limit (margin ≈ 0) both roots are the sonic point, and a re-evaluation
    // there may round below zero: the exit is then sonic.
    hints.sonic_speed_m_s = Some(v_s);
    let tol = 1e-12 * v_top;
    // A closure that asks for choking (the ram phase) lands within its tolerance of the sonic
    // point, where the two roots move as the square root of the margin: 1e-9 of total
    // pressure moved the exit speed by 3e-5 and the thrust by 1.3e-6. Below
    // `SONIC_SNAP_MARGIN` the exit is the sonic point itself, and no root is sought.
    let v = if margin < SONIC_SNAP_MARGIN {
        v_s
    } else {
        // Near the previous exit speed when it lies on this branch (a few flux evaluations),
        // else over the whole branch.
        let near = hints
            .exit_speed_m_s
            .filter(|v| *v > lo && *v < hi)
            .and_then(|g| {
                crate::numerics::brent_near(|v| flux(v, warm), g, 1e-4 * g, lo, hi, tol, 200).ok()
            });
        match near {
            Some(root) => root.x,
            None => crate::numerics::brent(|v| flux(v, warm), lo, hi, tol, 200)?.x,
        }
    };
    hints.exit_speed_m_s = Some(v);
    let s = state(v, warm)?;
    let flow = Flow {
        gas: Gas::new(s.moles_per_kg),
        t_k: s.temperature_k,
        p_pa: s.pressure_pa,
        v_m_s: v,
        mass_flow_kg_s: mdot,
    };
    Ok((Exit { flow, margin }, s))
}
