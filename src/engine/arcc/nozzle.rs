//! The external nozzle, 5 → e: the burned gas expands on the aft-underbody ramp, bounded below
//! by its free jet boundary (the book's §3.8, not in the excerpt; one-dimensional here, after
//! Heiser & Pratt 1994, §4.4 on single-expansion ramp nozzles).
//!
//! A sonic or supersonic burner exit expands isentropically (frozen at the station-5
//! composition) with the area A(x) = A5 + b x tan θ along the ramp until its pressure falls to
//! p∞, or to the ramp's end if the ramp is too short. Beyond the point where it reaches p∞ the
//! ramp sees p∞. The axial force of the ramp is ∫(p − p∞) dA, which the stream-thrust balance
//! carries; the normal force ∫(p − p∞) b dx (upward) and its moment about the c.g. (nose-down
//! for a ramp aft of it) come from a 32-panel midpoint quadrature of the same pressures. A
//! subsonic exit leaves at station 5 with no ramp force.

use super::gas::{at_area, Branch, Flow};
use super::{ArccError, ArccParams};

/// Panels of the ramp-pressure quadrature: the pressure falls smoothly along the ramp; 32
/// panels put the normal force within 0.1 % of the 256-panel value (checked by a test).
pub const RAMP_PANELS: usize = 32;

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
    let dx = p.nozzle_ramp_length_m / RAMP_PANELS as f64;
    let (mut normal, mut moment) = (0.0, 0.0);
    for k in 0..RAMP_PANELS {
        let x = (k as f64 + 0.5) * dx;
        let a = a5 + p.capture_width_m * x * tan;
        let gauge = if a >= exit_area {
            0.0
        } else {
            (pressure_at(a)? - p_inf_pa).max(0.0)
        };
        let f = gauge * p.capture_width_m * dx;
        normal += f;
        moment -= f * (p.nozzle_ramp_start_aft_of_cg_m + x);
    }
    let axial = exit.impulse_n(exit_area) - s5.impulse_n(a5) - p_inf_pa * (exit_area - a5);
    Ok(NozzleSolution {
        exit,
        exit_area_m2: exit_area,
        ramp_axial_n: axial,
        ramp_normal_n: normal,
        ramp_moment_nm: moment,
    })
}
