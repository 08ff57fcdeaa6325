//! The external nozzle, 5 → e: the burned gas expands on the aft-underbody ramp, bounded below
//! by its free jet boundary (the book's §3.8, not in the excerpt; one-dimensional here, after
//! Heiser & Pratt 1994, §4.4 on single-expansion ramp nozzles).
//!
//! A sonic or supersonic burner exit expands isentropically (frozen at the station-5
//! composition) with the area A(x) = A5 + b x tan θ along the ramp until its pressure falls to
//! p∞, or to the ramp's end if the ramp is too short. Beyond the point where it reaches p∞ the
//! ramp sees p∞. The axial force of the ramp is ∫(p − p∞) dA, which the stream-thrust balance
//! carries; the normal force ∫(p − p∞) b dx = ∫(p − p∞) dA / tan θ (upward) and its moment
//! about the c.g. (nose-down for a ramp aft of it) integrate the same pressures. Where the
//! flow is at its throat pressure the integrals are closed forms; along the supersonic
//! expansion they run over ln p, not over x, with the isentropic area change
//! dA/dp = A (1 − M²)/(γ p M²) (Shapiro 1953, eq. 8.11 with only dA), by
//! [`GAUSS_NODES`]-point Gauss–Legendre on [`GAUSS_INTERVALS`] intervals: each node is one
//! isentropic state, where a quadrature
//! over x needs the area's inverse (a root) at every panel. A subsonic exit leaves at station 5
//! with no ramp force.

use super::gas::{at_area, Branch, Flow};
use super::{ArccError, ArccParams};

/// Gauss–Legendre nodes per interval of the ramp-pressure quadrature in ln p.
pub const GAUSS_NODES: usize = 8;
/// Equal intervals of ln p, each with [`GAUSS_NODES`] nodes. Measured on an expansion that
/// starts at M 1.01 (the hardest: the integrand rises steeply from the throat), against the
/// same rule on 16 intervals: 1 interval 3.9e-6, 2 intervals 1.6e-8, 3 intervals 3e-10 of the
/// normal force. So 24 isentropic states, where the 32-panel midpoint sum over x used until
/// 2026-12-15 needed 32 area inversions (each a root of about 40 states) and was itself
/// 2e-5 off (its error falls only as h^1.5 at the throat's square-root rise).
pub const GAUSS_INTERVALS: usize = 3;

/// Nodes and weights of the 8-point Gauss–Legendre rule on [−1, 1] (Abramowitz & Stegun,
/// *Handbook of Mathematical Functions*, Table 25.4), as ± pairs.
const GAUSS_8: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

/// The expanded jet and the ramp forces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NozzleSolution {
    /// The jet where the expansion ends (its area is `exit_area_m2`).
    pub exit: Flow,
    /// Area at the end of the expansion (m²).
    pub exit_area_m2: f64,
    /// Ramp axial force ∫(p − p∞) dA (N, forward positive).
    pub ramp_axial_n: f64,
    /// Ramp normal force (N, body +z, upward).
    pub ramp_normal_n: f64,
    /// Moment of the ramp normal force about the c.g. (N m, nose-up positive).
    pub ramp_moment_nm: f64,
}

/// The external nozzle for the burner exit `s5` (area A5 = the duct's) at ambient `p_inf_pa`;
/// `choked` says the exit is sonic or supersonic (a subsonic exit leaves as it is).
pub fn expand(
    p: &ArccParams,
    s5: &Flow,
    choked: bool,
    p_inf_pa: f64,
) -> Result<NozzleSolution, ArccError> {
    let a5 = p.duct_area_m2();
    let none = NozzleSolution {
        exit: *s5,
        exit_area_m2: a5,
        ramp_axial_n: 0.0,
        ramp_normal_n: 0.0,
        ramp_moment_nm: 0.0,
    };
    if !choked || s5.p_pa <= p_inf_pa {
        return Ok(none);
    }
    let (t0, p0) = s5.stagnation()?;
    let tan = p.nozzle_ramp_angle_rad.tan();
    // A burner exit choked in equilibrium is just short of its frozen sonic area; the frozen
    // expansion starts from that throat at the head of the ramp.
    let throat = Flow::at_rest(s5.gas, t0, p0, s5.mass_flow_kg_s).sonic()?;
    let a_throat = throat.area_m2().max(a5);
    let pressure_at = |a: f64| -> Result<f64, ArccError> {
        if a <= a_throat {
            return Ok(throat.p_pa.min(s5.p_pa));
        }
        Ok(at_area(s5.gas, t0, p0, s5.mass_flow_kg_s, a, Branch::Supersonic)?.p_pa)
    };
    let a_end = p.nozzle_exit_area_m2();
    let p_end = pressure_at(a_end)?;
    let exit = s5.isentropic_to(p_end.max(p_inf_pa))?;
    let exit_area = exit.area_m2().min(a_end);
    // ∫(p − p∞) g(A) dA with g = 1 (normal force) and g = s + x(A) (moment arm), over the
    // wetted ramp A5 … exit_area; x(A) = (A − A5)/(b tan θ).
    let b = p.capture_width_m;
    let arm = |a: f64| p.nozzle_ramp_start_aft_of_cg_m + (a - a5) / (b * tan);
    let (mut force, mut first_moment) = (0.0, 0.0);
    // At the throat pressure, from A5 to the frozen throat (an area change: the arm is linear).
    let p_throat = throat.p_pa.min(s5.p_pa);
    let a_flat = a_throat.min(exit_area);
    if a_flat > a5 {
        let gauge = (p_throat - p_inf_pa).max(0.0);
        force += gauge * (a_flat - a5);
        first_moment += gauge * (a_flat - a5) * 0.5 * (arm(a5) + arm(a_flat));
    }
    // Along the supersonic expansion, over u = ln p from the exit pressure to the throat's.
    if exit_area > a_throat {
        // The expansion leaves the wider of the frozen throat and A5 on the supersonic branch.
        let p_start = if a_throat > a5 {
            throat.p_pa
        } else if s5.mach() >= 1.0 {
            s5.p_pa
        } else {
            pressure_at(a5 * (1.0 + 1e-12))?
        };
        let (u_lo, u_hi) = (exit.p_pa.ln(), p_start.ln());
        let width = (u_hi - u_lo) / GAUSS_INTERVALS as f64;
        for j in 0..GAUSS_INTERVALS {
            let half = 0.5 * width;
            let mid = u_lo + (j as f64 + 0.5) * width;
            for &(node, weight) in &GAUSS_8 {
                for u in [mid - half * node, mid + half * node] {
                    let pr = u.exp();
                    let f = throat.isentropic_to(pr)?;
                    let props = f.props();
                    let m2 = (f.v_m_s / props.speed_of_sound_m_s).powi(2);
                    let a = f.area_m2();
                    // −dA/du = −p dA/dp = A (M² − 1)/(γ M²).
                    let da_du = a * (m2 - 1.0) / (props.gamma * m2);
                    let w = weight * half * (pr - p_inf_pa).max(0.0) * da_du;
                    force += w;
                    first_moment += w * arm(a);
                }
            }
        }
    }
    let normal = force / tan;
    let moment = -first_moment / tan;
    let axial = exit.impulse_n(exit_area) - s5.impulse_n(a5) - p_inf_pa * (exit_area - a5);
    Ok(NozzleSolution {
        exit,
        exit_area_m2: exit_area,
        ramp_axial_n: axial,
        ramp_normal_n: normal,
        ramp_moment_nm: moment,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::arcc::inlet;

    #[test]
    fn gauss_rule_is_exact_to_degree_15() {
        // ∫ x^k over [−1, 1] = 2/(k + 1) for even k, 0 for odd.
        for k in 0..16 {
            let q: f64 = GAUSS_8
                .iter()
                .map(|&(x, w)| w * (x.powi(k) + (-x).powi(k)))
                .sum();
            let exact = if k % 2 == 0 {
                2.0 / f64::from(k + 1)
            } else {
                0.0
            };
            assert!((q - exact).abs() < 1e-15, "x^{k}: {q} vs {exact}");
        }
    }

    /// The ramp's normal force and moment against a 4096-panel midpoint sum over the ramp with
    /// the pressure from the area (`at_area`, the former method), for an exit just past its
    /// sonic point, a supersonic one and an expansion that reaches p∞ on the ramp. The panels
    /// are graded, x = L s² with s uniform, because p rises as the square root of x from the
    /// throat (a uniform sum converges only as h^1.5: 2e-6 off at 16 384 panels). Tolerance
    /// 1e-7 relative: the graded sum's own error, about 1e-8 at 4096 panels by halving.
    #[test]
    fn ramp_loads_match_a_fine_sum_over_x() {
        let p = ArccParams::DEFAULT;
        let air = inlet::air();
        let a5 = p.duct_area_m2();
        for &(mach5, p_inf) in &[(1.0, 2000.0), (1.6, 2000.0), (1.3, 60_000.0)] {
            let rest = Flow::at_rest(air, 2500.0, 4e5, 1.0);
            // The mass flow that puts Mach `mach5` at A5 on the supersonic branch.
            let sonic_unit = rest.sonic().unwrap();
            let area_ratio = {
                let g = 1.4_f64;
                let m = mach5;
                (1.0 / m)
                    * ((2.0 / (g + 1.0)) * (1.0 + 0.5 * (g - 1.0) * m * m))
                        .powf((g + 1.0) / (2.0 * (g - 1.0)))
            };
            let mdot = a5 / (sonic_unit.area_m2() * area_ratio * 1.0001);
            let s5 = at_area(air, 2500.0, 4e5, mdot, a5, Branch::Supersonic).unwrap();
            let nz = expand(&p, &s5, true, p_inf).unwrap();
            // The reference: midpoints over x, pressure from the area.
            let (t0, p0) = s5.stagnation().unwrap();
            let tan = p.nozzle_ramp_angle_rad.tan();
            let n = 4096;
            // Over the wetted ramp only: to where the jet reaches p∞, or to the ramp's end.
            let length = (nz.exit_area_m2 - a5) / (p.capture_width_m * tan);
            let ds = 1.0 / n as f64;
            let (mut normal, mut moment) = (0.0, 0.0);
            for k in 0..n {
                let sk = (k as f64 + 0.5) * ds;
                let (x, dx) = (length * sk * sk, 2.0 * length * sk * ds);
                let a = a5 + p.capture_width_m * x * tan;
                let pr = at_area(air, t0, p0, mdot, a, Branch::Supersonic)
                    .unwrap()
                    .p_pa;
                let f = (pr - p_inf).max(0.0) * p.capture_width_m * dx;
                normal += f;
                moment -= f * (p.nozzle_ramp_start_aft_of_cg_m + x);
            }
            let rel = |a: f64, b: f64| (a / b - 1.0).abs();
            assert!(
                rel(nz.ramp_normal_n, normal) < 1e-7,
                "M5 {mach5}: normal {} vs {normal}",
                nz.ramp_normal_n
            );
            assert!(
                rel(nz.ramp_moment_nm, moment) < 1e-7,
                "M5 {mach5}: moment {} vs {moment}",
                nz.ramp_moment_nm
            );
        }
    }
}
