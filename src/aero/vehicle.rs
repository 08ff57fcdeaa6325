//! The parametric numerical vehicle: a slender delta wing blended with a lifting body whose
//! forebody underside is the inlet's compression ramp and whose aft underside is the external
//! (single-sided) nozzle ramp.
//!
//! Geometry convention: x is measured aft from the nose (m). The delta's trailing edge is at the
//! base (`x = length`), so its root chord is `2 S / b` and its apex lies at
//! `x = length − 2 S / b`; ahead of the apex is the forebody. Panels of the underside are taken as
//! chordwise bands of the delta planform (the ramp from the apex aft, the nozzle ramp forward of
//! the trailing edge), so their area fractions fix their stations.
//!
//! The defaults describe a plausible SSTO spaceplane of the book's kind (a lifting body of
//! 60–70 m with a planform of 600–900 m² and an integrated underbody engine); each is chosen
//! as the comment on its field says.

use super::AeroError;
use serde::{Deserialize, Serialize};

/// The vehicle's parameters (SI units, angles in rad).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    /// Reference (planform) area S (m²). Default 780 m²: the planform of a 65 m, 30 m span
    /// delta-with-body, in the 600–900 m² range of SSTO spaceplane studies of the NASP era.
    pub reference_area_m2: f64,
    /// Body length, also the reference length of `Cm` and of the Reynolds number (m).
    /// Default 65 m.
    pub reference_length_m: f64,
    /// Wing span b (m). Default 30 m, giving an aspect ratio b²/S = 1.15 and a leading-edge
    /// sweep of 74°: a slender delta.
    pub span_m: f64,
    /// Internal volume (m³), for the supersonic thickness wave drag. Default 2400 m³: room for
    /// about 100 t of LH2 (1400 m³) plus LOX, structure and payload bay.
    pub volume_m3: f64,
    /// Wave-drag factor E_WD over the Sears–Haack body of the same length and volume.
    /// Default 1.4 (Raymer, *Aircraft Design*, §12.5.10: 1.2 for a smooth, area-ruled shape,
    /// 2 and more for a blunt one).
    pub wave_drag_factor: f64,
    /// Wetted area over reference area. Default 2.4: both faces of the planform plus the body
    /// sides.
    pub wetted_area_ratio: f64,
    /// Form factor and excrescence allowance on skin friction. Default 1.25 (Raymer §12.5.3:
    /// 1.1–1.3 for slender bodies, with gaps, steps and TPS roughness).
    pub friction_form_factor: f64,
    /// Base area behind the body, beside and above the nozzle (m²). Default 15 m².
    pub base_area_m2: f64,
    /// Nose radius (m), for the blunt-nose wave drag. Default 0.5 m (a radiation-cooled nose
    /// cap).
    pub nose_radius_m: f64,
    /// Forebody compression-ramp angle: the inclination of the inlet ramp to the body axis
    /// (rad). Default 6° (0.1047 rad), a one-ramp inlet of book eq. 2.3.4's kind.
    pub ramp_angle_rad: f64,
    /// Fraction of the planform under the forebody ramp. Default 0.3825: the engine's
    /// two-dimensional inlet ramp (`ArccParams::DEFAULT`, capture width 12 m × ramp length
    /// 25 m along the surface, 298.4 m² of planform), so that the ramp the captured air wets
    /// is the airframe's ramp (docs/interfaces.md, force bookkeeping). 0.25 until 2026-12-15.
    pub ramp_area_fraction: f64,
    /// External-nozzle ramp angle: the aft underbody's upward inclination (rad). Default 16°
    /// (0.2793 rad), a single-expansion-ramp nozzle.
    pub nozzle_ramp_angle_rad: f64,
    /// Fraction of the planform under the external nozzle ramp. Default 0.2769: the engine's
    /// external-nozzle ramp (12 m × 18 m, 216 m² of planform), the surface its jet covers.
    /// 0.20 until 2026-12-15.
    pub nozzle_area_fraction: f64,
    /// Total elevon area, both sides (m²). Default 60 m² (7.7 % of S).
    pub elevon_area_m2: f64,
    /// Total elevon span, both sides (m). Default 15 m, so a 4 m chord; the hinge line is one
    /// chord ahead of the base.
    pub elevon_span_m: f64,
    /// Elevon chord over the local wing chord, for the subsonic flap effectiveness.
    /// Default 0.25.
    pub elevon_chord_ratio: f64,
    /// Share of the nozzle plume's boundary pressure felt on the external nozzle ramp
    /// (jet interference). Default 0.5: the boundary pressure acts on the outer half of the ramp.
    pub jet_interference_factor: f64,
    /// Highest wall temperature of the radiation-cooled skin (K), for skin friction.
    /// Default 1500 K.
    pub wall_temperature_max_k: f64,
    /// Centre of gravity, aft of the nose (m). Default 41.5 m (0.64 of the length): 6.2 m
    /// (9.5 % of the length) ahead of the delta's subsonic and supersonic aerodynamic centre at
    /// 2/3 of the root chord, and near the hypersonic neutral point, which the forebody ramp
    /// and the unloaded nozzle ramp move forward to about 0.62–0.67 of the length.
    pub cg_m: f64,
}

/// One degree in radians (the factor of `f64::to_radians`, usable in a const).
const DEG: f64 = std::f64::consts::PI / 180.0;

impl Vehicle {
    /// The default vehicle (the FMU's parameter starts are these).
    pub const DEFAULT: Self = Self {
        reference_area_m2: 780.0,
        reference_length_m: 65.0,
        span_m: 30.0,
        volume_m3: 2400.0,
        wave_drag_factor: 1.4,
        wetted_area_ratio: 2.4,
        friction_form_factor: 1.25,
        base_area_m2: 15.0,
        nose_radius_m: 0.5,
        // 6° as (6 π) / 180, the FMU's start value since it was written; `6.0 * DEG` (what
        // `to_radians` gives) is one ulp larger.
        ramp_angle_rad: 6.0 * std::f64::consts::PI / 180.0,
        ramp_area_fraction: 0.3825,
        nozzle_ramp_angle_rad: 16.0 * DEG,
        nozzle_area_fraction: 0.2769,
        elevon_area_m2: 60.0,
        elevon_span_m: 15.0,
        elevon_chord_ratio: 0.25,
        jet_interference_factor: 0.5,
        wall_temperature_max_k: 1500.0,
        cg_m: 41.5,
    };
}

impl Default for Vehicle {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Quantities derived once from a [`Vehicle`] for fast evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Planform {
    /// Aspect ratio b²/S.
    pub aspect_ratio: f64,
    /// Root chord 2S/b (m).
    pub root_chord_m: f64,
    /// x of the delta apex (m).
    pub apex_m: f64,
    /// tan of the apex half-angle ε, b/(2 c_r) = A/4.
    pub tan_apex_half_angle: f64,
    /// Cosine of the leading-edge sweep.
    pub cos_sweep: f64,
    /// x of the delta's area centroid, 2/3 of the root chord aft of the apex (m).
    pub centroid_m: f64,
    /// x of the ramp panel's centroid (m).
    pub ramp_centroid_m: f64,
    /// x of the flat underside panel's centroid, between ramp and nozzle (m).
    pub flat_centroid_m: f64,
    /// x of the nozzle panel's centroid (m).
    pub nozzle_centroid_m: f64,
    /// x of the elevon's centroid, half a chord aft of the hinge (m).
    pub elevon_centroid_m: f64,
    /// Elevon area over S.
    pub elevon_fraction: f64,
    /// Aspect ratio of one elevon.
    pub elevon_aspect_ratio: f64,
    /// Thin-airfoil plain-flap effectiveness τ of the elevon's chord ratio.
    pub flap_effectiveness: f64,
    /// Sears–Haack wave-drag coefficient of the volume, times E_WD (on S).
    pub cd_wave_slender: f64,
    /// Nose-cap frontal area over S.
    pub nose_fraction: f64,
    /// Base area over S.
    pub base_fraction: f64,
    /// Half-angle δ_t of the upper-surface ridge that carries the body's thickness in the
    /// hypersonic panels (rad), from [`thickness_angle_rad`].
    pub thickness_angle_rad: f64,
}

/// The centroid (fraction of the root chord from the apex) of the delta's band between
/// chord fractions `a` and `b`: the band's area grows as ξ, so its moment is ∫ξ² dξ.
fn band_centroid(a: f64, b: f64) -> f64 {
    (2.0 / 3.0) * (b.powi(3) - a.powi(3)) / (b * b - a * a)
}

impl Vehicle {
    /// Checks every parameter; the error names the first bad one.
    pub fn validate(&self) -> Result<(), AeroError> {
        let positive = [
            ("reference_area_m2", self.reference_area_m2),
            ("reference_length_m", self.reference_length_m),
            ("span_m", self.span_m),
            ("volume_m3", self.volume_m3),
            ("wave_drag_factor", self.wave_drag_factor),
            ("wetted_area_ratio", self.wetted_area_ratio),
            ("friction_form_factor", self.friction_form_factor),
            ("elevon_area_m2", self.elevon_area_m2),
            ("elevon_span_m", self.elevon_span_m),
            ("wall_temperature_max_k", self.wall_temperature_max_k),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(AeroError::parameter(name, v, "must be finite and positive"));
            }
        }
        let non_negative = [
            ("base_area_m2", self.base_area_m2),
            ("nose_radius_m", self.nose_radius_m),
            ("jet_interference_factor", self.jet_interference_factor),
        ];
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(AeroError::parameter(
                    name,
                    v,
                    "must be finite and not negative",
                ));
            }
        }
        let angles = [
            ("ramp_angle_rad", self.ramp_angle_rad),
            ("nozzle_ramp_angle_rad", self.nozzle_ramp_angle_rad),
        ];
        for (name, v) in angles {
            if !(v.is_finite() && (0.0..=0.6).contains(&v)) {
                return Err(AeroError::parameter(name, v, "must lie in [0, 0.6] rad"));
            }
        }
        let fractions = [
            ("ramp_area_fraction", self.ramp_area_fraction),
            ("nozzle_area_fraction", self.nozzle_area_fraction),
            ("elevon_chord_ratio", self.elevon_chord_ratio),
        ];
        for (name, v) in fractions {
            if !(v.is_finite() && v > 0.0 && v < 1.0) {
                return Err(AeroError::parameter(
                    name,
                    v,
                    "must lie strictly between 0 and 1",
                ));
            }
        }
        if self.ramp_area_fraction + self.nozzle_area_fraction >= 1.0 {
            return Err(AeroError::parameter(
                "nozzle_area_fraction",
                self.nozzle_area_fraction,
                "ramp_area_fraction + nozzle_area_fraction must be below 1",
            ));
        }
        let root_chord_m = 2.0 * self.reference_area_m2 / self.span_m;
        if root_chord_m > self.reference_length_m {
            return Err(AeroError::parameter(
                "span_m",
                self.span_m,
                "the delta's root chord 2 S / b exceeds the body length",
            ));
        }
        if self.elevon_area_m2 / self.elevon_span_m >= root_chord_m
            || self.elevon_span_m > self.span_m
        {
            return Err(AeroError::parameter(
                "elevon_span_m",
                self.elevon_span_m,
                "the elevon must fit the wing (span within b, chord within the root chord)",
            ));
        }
        if !(self.cg_m.is_finite() && self.cg_m > 0.0 && self.cg_m < self.reference_length_m) {
            return Err(AeroError::parameter(
                "cg_m",
                self.cg_m,
                "must lie on the body",
            ));
        }
        Ok(())
    }

    /// The derived planform quantities; call after [`Vehicle::validate`].
    pub fn planform(&self) -> Planform {
        let s = self.reference_area_m2;
        let l = self.reference_length_m;
        let aspect_ratio = self.span_m * self.span_m / s;
        let root_chord_m = 2.0 * s / self.span_m;
        let apex_m = l - root_chord_m;
        let tan_eps = aspect_ratio / 4.0;
        let cos_sweep = tan_eps / (1.0 + tan_eps * tan_eps).sqrt();
        let at = |xi: f64| apex_m + xi * root_chord_m;
        let xi_ramp = self.ramp_area_fraction.sqrt();
        let xi_nozzle = (1.0 - self.nozzle_area_fraction).sqrt();
        let elevon_chord_m = self.elevon_area_m2 / self.elevon_span_m;
        let e = self.elevon_chord_ratio;
        let theta_f = (2.0 * e - 1.0).acos();
        let flap_effectiveness = 1.0 - (theta_f - theta_f.sin()) / std::f64::consts::PI;
        let half_span = 0.5 * self.elevon_span_m;
        // Sears–Haack: D/q = 128 V² / (π l⁴).
        let sears_haack_m2 = 128.0 * self.volume_m3.powi(2) / (std::f64::consts::PI * l.powi(4));
        Planform {
            aspect_ratio,
            root_chord_m,
            apex_m,
            tan_apex_half_angle: tan_eps,
            cos_sweep,
            centroid_m: at(2.0 / 3.0),
            ramp_centroid_m: at(band_centroid(0.0, xi_ramp)),
            flat_centroid_m: at(band_centroid(xi_ramp, xi_nozzle)),
            nozzle_centroid_m: at(band_centroid(xi_nozzle, 1.0)),
            elevon_centroid_m: l - 0.5 * elevon_chord_m,
            elevon_fraction: self.elevon_area_m2 / s,
            elevon_aspect_ratio: half_span * half_span / (0.5 * self.elevon_area_m2),
            flap_effectiveness,
            cd_wave_slender: self.wave_drag_factor * sears_haack_m2 / s,
            nose_fraction: std::f64::consts::PI * self.nose_radius_m.powi(2) / s,
            base_fraction: self.base_area_m2 / s,
            thickness_angle_rad: thickness_angle_rad(
                self.wave_drag_factor * sears_haack_m2 / s,
                self.span_m,
                self.reference_length_m,
            ),
        }
    }
}

/// The half-angle δ_t (rad) of the hypersonic panels' thickness ridge (forward half +δ_t,
/// aft half −δ_t on the upper face): the one whose exact shock-expansion drag at zero lift,
/// `½[Cp(δ) − Cp(−δ)] tan δ`, equals the supersonic thickness wave drag `cd_wave_slender` ×
/// its relief at M 4, where the blend into the panels starts; so the two regimes' zero-lift
/// thickness drags meet there. Started from linear theory's `δ = sqrt(CD_t β / 2)` (the
/// ridge's Ackeret drag `2δ²/β`) and refined by the fixed point `δ ← δ sqrt(CD_t / D(δ))`,
/// which converges because D grows a little faster than δ² (to 1e-12 in under 20 steps).
pub fn thickness_angle_rad(cd_wave_slender: f64, span_m: f64, length_m: f64) -> f64 {
    let m = super::model::HYPERSONIC_START_MACH;
    let beta = (m * m - 1.0).sqrt();
    let target = cd_wave_slender * super::supersonic::wave_drag_relief(beta, span_m, length_m);
    if target <= 0.0 {
        return 0.0;
    }
    let cp = |t: f64| super::hypersonic::panel_cp(t, m);
    let drag = |d: f64| 0.5 * (cp(d) - cp(-d)) * d.tan();
    let mut d = (target * beta / 2.0).sqrt();
    for _ in 0..50 {
        let next = d * (target / drag(d)).sqrt();
        let done = (next / d - 1.0).abs() < 1e-12;
        d = next;
        if done {
            break;
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_slender() {
        let v = Vehicle::default();
        v.validate().unwrap();
        let p = v.planform();
        assert!((p.root_chord_m - 52.0).abs() < 1e-12);
        assert!((p.apex_m - 13.0).abs() < 1e-12);
        // 74° leading-edge sweep.
        assert!((p.cos_sweep.acos().to_degrees() - 73.9).abs() < 0.1);
        assert!(p.ramp_centroid_m < p.centroid_m && p.centroid_m < p.nozzle_centroid_m);
    }

    #[test]
    fn bad_parameter_is_named() {
        let v = Vehicle {
            span_m: -1.0,
            ..Vehicle::default()
        };
        let e = v.validate().unwrap_err().to_string();
        assert!(e.contains("span_m"), "{e}");
    }
}
