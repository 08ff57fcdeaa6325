//! The hypersonic strip panels one by one: which part of the underbody carries which pressure.
//!
//! [`super::Aerodynamics`] sums these loads in its hypersonic regime; they are public so that
//! the force bookkeeping between this FMU and the engine's can be checked surface by surface
//! (`docs/interfaces.md`, "Force bookkeeping"; `tests/underbody_balance_val.rs`).
//!
//! **The nozzle band under the jet.** The aft underbody's nozzle band is the engine's external
//! nozzle ramp. While the engine's jet covers it, the pressure on it is the jet's, and the
//! engine counts it (the ramp's axial force in its stream thrust, the normal force and moment
//! by its quadrature). The free stream's pressure on that band would then be counted a second
//! time, so the band carries it only in the share `nozzle_open` = 1 − w that no jet covers,
//! where w is the plume's fade-in weight of [`super::jet::jet_boundary_angle`] (0 with the
//! engine off, 1 once the exhaust's stagnation pressure exceeds twice the ambient one). The
//! jet's free-boundary interference ([`super::jet`]) stays this FMU's.

use super::model::Aerodynamics;
use super::{hypersonic, jet, AeroError, FlightCondition};
use serde::Serialize;

/// One panel's load, on the reference area and length.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PanelLoad {
    /// Normal-force coefficient (body z, up).
    pub cn: f64,
    /// Axial-force coefficient (body x, aft).
    pub ca: f64,
    /// Pitching-moment coefficient about the c.g., nose-up positive.
    pub cm: f64,
}

/// The hypersonic panels' loads at one flight condition.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PanelLoads {
    /// Forebody compression ramp (the inlet's ramp, ahead of station 1).
    pub ramp: PanelLoad,
    /// Flat underside between the ramp and the nozzle (the cowl's outer face).
    pub flat: PanelLoad,
    /// Nozzle band, in the share that the jet leaves to the free stream.
    pub nozzle: PanelLoad,
    /// Upper surface with its thickness ridge (its CN is a download).
    pub upper: PanelLoad,
    /// Elevon increment over the surface it replaces.
    pub elevon: PanelLoad,
    /// Elevon hinge-moment coefficient.
    pub ch_elevon: f64,
    /// Pressure coefficient of each panel's own flow: ramp, flat, nozzle (free stream), upper.
    pub cp_ramp: f64,
    /// Flat panel's pressure coefficient.
    pub cp_flat: f64,
    /// Nozzle band's free-stream pressure coefficient (whether or not a jet covers it).
    pub cp_nozzle: f64,
    /// Share of the nozzle band that carries the free stream's pressure (0–1).
    pub nozzle_open: f64,
}

impl PanelLoads {
    /// The sum of the panels: `(CN, CA, Cm)`.
    pub fn total(&self) -> (f64, f64, f64) {
        let all = [self.ramp, self.flat, self.nozzle, self.upper, self.elevon];
        all.iter().fold((0.0, 0.0, 0.0), |(n, a, m), p| {
            (n + p.cn, a + p.ca, m + p.cm)
        })
    }
}

impl Aerodynamics {
    /// Hypersonic panels (exact oblique shock / Prandtl–Meyer), at `mach > 1`, one by one. The
    /// upper surface carries the body's thickness as a ridge, its forward half inclined +δ_t
    /// and its aft half −δ_t to the upper face ([`Planform::thickness_angle_rad`]), so that the
    /// panels' zero-lift thickness drag at M 4 equals linear theory's there. The nozzle band
    /// carries the free stream's pressure in the share `nozzle_open` that no jet covers
    /// ([`super::panels`]).
    pub(super) fn panels(&self, mach: f64, a: f64, d: f64, nozzle_open: f64) -> PanelLoads {
        let p = &self.planform;
        let v = &self.vehicle;
        let cp = |theta: f64| hypersonic::panel_cp(theta, mach);
        let (fr, fn_) = (v.ramp_area_fraction, v.nozzle_area_fraction);
        let ff = 1.0 - fr - fn_;
        let cp_ramp = cp(a + v.ramp_angle_rad);
        let cp_flat = cp(a);
        let cp_nozzle = cp(a - v.nozzle_ramp_angle_rad);
        let cp_upper = cp(-a);
        let dt = p.thickness_angle_rad;
        let (cp_ridge_fwd, cp_ridge_aft) = (cp(-a + dt), cp(-a - dt));
        let n_upper = 0.5 * (cp_ridge_fwd + cp_ridge_aft);
        let n_ramp = fr * cp_ramp;
        let n_flat = ff * cp_flat;
        let n_nozzle = nozzle_open * fn_ * cp_nozzle;
        let flap_load = cp(a + d) - cp(-a - d);
        let n_elevon = p.elevon_fraction * (flap_load - (cp_flat - cp_upper));
        let load = |cn: f64, ca: f64, x_m: f64| PanelLoad {
            cn,
            ca,
            cm: -cn * self.arm(x_m),
        };
        PanelLoads {
            ramp: load(n_ramp, n_ramp * v.ramp_angle_rad.tan(), p.ramp_centroid_m),
            flat: load(n_flat, 0.0, p.flat_centroid_m),
            nozzle: load(
                n_nozzle,
                -n_nozzle * v.nozzle_ramp_angle_rad.tan(),
                p.nozzle_centroid_m,
            ),
            upper: load(
                -n_upper,
                0.5 * (cp_ridge_fwd - cp_ridge_aft) * dt.tan(),
                p.centroid_m,
            ),
            elevon: PanelLoad {
                cn: n_elevon,
                ca: p.elevon_fraction * flap_load * d.sin(),
                cm: -n_elevon * self.arm(p.elevon_centroid_m),
            },
            ch_elevon: -0.5 * flap_load,
            cp_ramp,
            cp_flat,
            cp_nozzle,
            nozzle_open,
        }
    }

    /// The hypersonic panels' loads one by one at `c` (`c.mach > 1`), with the nozzle band
    /// under the jet that `c`'s nozzle exit state describes. From M 6 the evaluation's pressure
    /// forces are their sum; between M 4 and 6 they are blended with linear theory.
    pub fn panel_loads(&self, c: &FlightCondition) -> Result<PanelLoads, AeroError> {
        c.validate()?;
        if c.mach <= 1.0 {
            return Err(AeroError::input(
                "mach",
                c.mach,
                "the hypersonic panels need supersonic flow",
            ));
        }
        let (_, weight) = jet::jet_boundary_angle(c.nozzle_exit_pressure_ratio, c.nozzle_exit_mach);
        Ok(self.panels(c.mach, c.alpha_rad, c.elevon_rad, 1.0 - weight))
    }
}
