//! The burner 4 → 5 marched along x with Shapiro's influence coefficients
//! ([`crate::gasdynamics::duct`], Shapiro 1953 ch. 8, Table 8.1; the book's Table 2.4.1.1,
//! eqs. 2.4.1.7–2.4.1.30), at constant area. The march gives the wall friction, the wall heat,
//! the transpiration coolant and the profile; the exit itself is the equilibrium control volume
//! ([`super::control_volume::equilibrium_exit`]) on the marched integrals (see [`super::duct`]).
//!
//! - **Heat release** by the mixing efficiency of Heiser & Pratt (*Hypersonic Airbreathing
//!   Propulsion*, 1994, ch. 6, the burner's assumed distribution): η(χ) = θχ/(1 + (θ−1)χ),
//!   χ = x/L, θ = [`ArccParams::heat_release_shape`]; η(1) = 1, the reaction complete at 5.
//!   The stream at x is a frozen blend: (1 − η) of the head mixture U (the mixed flow 4 and
//!   the duct fuel, injected at the head with no axial momentum, y = 0), η of its products B,
//!   and the coolant so far as H2. B is the equilibrium (NASA RP-1311) of U's elements at the
//!   head's static enthalpy and pressure. The heat term of the energy equation (eq. 2.4.1.23)
//!   is the reaction at the local T from the thermo core's enthalpies,
//!   −Σ hᵢ(T) dnᵢ/(cp T), plus the coolant's enthalpy (h_c − h0) dm/m/(cp T) (Shapiro 1953, ch. 8);
//!   W and γ = cp/(cp − R) of the blend give the drivers dW/W and dγ/γ, γ with its temperature
//!   dependence ∂ln γ/∂ln T · d ln T (the influence coefficient of dT/T does not involve dγ/γ).
//! - **Friction**: the compressible turbulent flat plate (Van Driest II) or the fully rough wall
//!   at the local state, with the run from station 3 as the plate length; driver 4c_f/D_h.
//! - **Wall heat**: the Reynolds analogy St0 = (c_f0/2) Pr^(−2/3), adiabatic-wall temperature
//!   T_aw = T + r V²/(2cp) with r = Pr^(1/3) (turbulent), wall at `wall_temperature_k`;
//!   q0 = St0 ρV cp (T_aw − T_w), no heat where T_aw ≤ T_w.
//! - **Transpiration** (book §2.8; Kays & Crawford, *Convective Heat and Mass Transfer*, 4th ed.,
//!   §11-4, eq. 11-34): the hydrogen supplied at [`COOLANT_SUPPLY_T_K`] absorbs the wall heat and
//!   leaves the porous wall at T_w, F = (ρv)_w/(ρu)_e = q_w/(ρV Δh_c), Δh_c = h_H2(T_w) −
//!   h_H2(T_s). Blowing cuts the heat flux and friction by ln(1+B)/B with B = F/St0 and
//!   b = F/(c_f0/2) = B Pr^(−2/3), so F solves B²/ln(1+B) = cp(T_aw − T_w)/Δh_c.
//!   The wall heat returns to the stream with the coolant (regenerative): the duct is adiabatic
//!   with the coolant counted at its supply enthalpy, Q_wall = ṁ_c Δh_c exactly.
//! - **Frozen choking** at x* < L ([`DuctEnd::Choked`]) is reported (`choked_at_m`), not taken
//!   for the duct's choke: the march stops there and its wall integrals are extrapolated to
//!   the full length (× L/x*, with x* no less than L/10). Whether the burner chokes is the
//!   exit control volume's decision, in equilibrium: in a constant-area duct the flow chokes
//!   when the heat added so far reaches what the entry Mach number allows (Shapiro 1953,
//!   ch. 8, Rayleigh), so the distribution of the heat along x does not move the choke, only
//!   its total; a frozen march that chokes before an equilibrium exit that does not has
//!   released more heat than the equilibrium (its products B were formed at the head, with
//!   less dissociation than at the exit). Until 2026-12-15 that frozen choke was a
//!   `ThermalChoke` of its own, and the closures' residuals jumped from the exit's positive
//!   margin to it: the scram's fuel limit at M 4 took 18-36 duct solutions by bisection.

use super::gas::{Flow, Gas};
use super::{ArccError, ArccParams};
use crate::aero::friction::{cf_compressible, cf_fully_rough, reynolds_number};
use crate::constants::R_UNIVERSAL_J_MOL_K;
use crate::gasdynamics::duct::{integrate_duct, DuctEnd, DuctModel, DuctState};
use crate::gasdynamics::Drivers;
use serde::Serialize;

/// Supply temperature of the hydrogen coolant and the duct fuel (K): after cooling the rest of
/// the structure (the struts and the external ramp) on its way from the tank.
pub const COOLANT_SUPPLY_T_K: f64 = 300.0;
/// Prandtl number of the burning gas (air 0.71, H2/air products 0.6–0.75): 0.7.
pub const PRANDTL: f64 = 0.7;
/// The engine's march accuracy per step on each logarithm. The march supplies the friction and
/// the coolant, each about 1 % of the exit's impulse and mass flow, and the profile; the exit
/// state is the control volume's. The adaptive steps make the integrals piecewise smooth in the
/// inputs at about this tolerance times 1 %, which the closures' root-finds see: at 1e-5 the
/// FMU and the calculator (warm and cold starts) differed by 5e-7 in thrust at sea level, at
/// 1e-7 by 1e-9 (1e-8 costs 8 % more again for 1e-9 as well).
pub const REL_TOL: f64 = 1e-7;
/// The profile's stations, as fractions of the burner length.
pub const PROFILE_FRACTIONS: [f64; 6] = [0.0, 0.1, 0.25, 0.5, 0.75, 1.0];

/// cp (J/(kg K)), h (J/kg) and dcp/dT (J/(kg K²)) of `g` at T without the entropy: the
/// polynomials and T clamp of [`Gas::at`] (the march's inner loop).
fn cp_h_dcp(g: &Gas, t_k: f64) -> (f64, f64, f64) {
    let (a, t) = g.sums_at(t_k);
    let cp = a[0] + t * (a[1] + t * (a[2] + t * (a[3] + t * a[4])));
    let h = a[0] * t + t * t * (a[1] / 2.0 + t * (a[2] / 3.0 + t * (a[3] / 4.0 + t * a[4] / 5.0)));
    let dcp = a[1] + t * (2.0 * a[2] + t * (3.0 * a[3] + t * 4.0 * a[4]));
    let r = R_UNIVERSAL_J_MOL_K;
    (r * cp, r * (h + a[5]), r * dcp)
}

/// The mixing efficiency η(χ) = θχ/(1 + (θ−1)χ) (Heiser & Pratt 1994, ch. 6) and dη/dχ.
pub fn mixing_efficiency(theta: f64, chi: f64) -> (f64, f64) {
    let c = chi.clamp(0.0, 1.0);
    let d = 1.0 + (theta - 1.0) * c;
    (theta * c / d, theta / (d * d))
}

/// One station of the marched profile.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ProfilePoint {
    /// Distance from the burner head (m).
    pub x_m: f64,
    /// Static pressure (Pa).
    pub p_pa: f64,
    /// Static temperature (K).
    pub t_k: f64,
    /// Mach number (frozen).
    pub mach: f64,
    /// Mixing efficiency η: the share of the heat released.
    pub efficiency: f64,
}

/// What the march gives the exit control volume and the outputs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Marched {
    /// Wall friction force (N): I_head − I_exit of the march.
    pub friction_n: f64,
    /// Transpiration coolant (kg/s): ṁ_exit − ṁ_head of the march.
    pub coolant_kg_s: f64,
    /// Heat through the wall into the coolant, returned to the stream (W).
    pub wall_heat_w: f64,
    /// The frozen exit of the march, x = L.
    pub exit: ProfilePoint,
    /// Its speed (m/s), against the equilibrium exit's.
    pub exit_v_m_s: f64,
    /// Its total enthalpy h(T; n) + V²/2 (J/kg), for the energy balance.
    pub exit_total_enthalpy_j_kg: f64,
    /// The profile at [`PROFILE_FRACTIONS`] of the length (where the frozen march choked,
    /// the stations beyond it hold its sonic state).
    pub profile: [ProfilePoint; 6],
    /// Where the frozen march reached M = 1 before the burner's end (m from the head), if it
    /// did: its integrals are extrapolated from there, and the exit is the control volume's.
    pub choked_at_m: Option<f64>,
}

/// The burner's drivers along x (module doc).
struct Burner<'a> {
    p: &'a ArccParams,
    head_kg_s: f64,
    unburnt: Gas,
    products: Gas,
    h2: Gas,
    h_supply: f64,
    dh_coolant: f64,
    /// Friction, wall heat and coolant on (off: heat release alone, for the tests).
    wall: bool,
    /// Pr^(−2/3) and the recovery factor Pr^(1/3).
    pr_m23: f64,
    recovery: f64,
    perimeter_m: f64,
    diameter_m: f64,
    /// The sign of 1 − M² at the head (the branch the march stays on).
    branch: f64,
    profile: [ProfilePoint; 6],
    next: usize,
    last: Option<DuctState>,
}

/// B from B²/ln(1 + B) = k (k > 0): Newton on f(B) = B² − k ln(1 + B) from B = k (the small-k
/// limit), f convex and increasing beyond its root; 1e-12 in a few iterations.
fn blowing_parameter(k: f64) -> f64 {
    let mut b = k.max(1e-12);
    for _ in 0..30 {
        let f = b * b - k * (1.0 + b).ln();
        let df = 2.0 * b - k / (1.0 + b);
        let step = f / df;
        b = (b - step).max(0.5 * b);
        if step.abs() < 1e-12 * b {
            break;
        }
    }
    b
}

impl Burner<'_> {
    /// Mass weights of U, B and the coolant at `s`, and d/dx of each per its rate of mass.
    fn weights(&self, s: &DuctState) -> ([f64; 3], f64) {
        let m = s.mass_flow_kg_s;
        let (eta, deta) = mixing_efficiency(self.p.heat_release_shape, s.x_m / self.length());
        let w = [
            self.head_kg_s * (1.0 - eta) / m,
            self.head_kg_s * eta / m,
            ((m - self.head_kg_s) / m).max(0.0),
        ];
        (w, deta / self.length() * self.head_kg_s / m)
    }

    fn length(&self) -> f64 {
        self.p.combustor_length_m
    }

    fn record(&mut self, s: &DuctState) {
        let l = self.length();
        while self.next < PROFILE_FRACTIONS.len() {
            let x = PROFILE_FRACTIONS[self.next] * l;
            let at = match self.last {
                _ if (s.x_m - x).abs() <= 1e-12 * l => *s,
                Some(a) if a.x_m < x && s.x_m > x => {
                    let f = (x - a.x_m) / (s.x_m - a.x_m);
                    let lerp = |p: f64, q: f64| p * (q / p).powf(f);
                    DuctState {
                        x_m: x,
                        mach: lerp(a.mach, s.mach),
                        p_pa: lerp(a.p_pa, s.p_pa),
                        t_k: lerp(a.t_k, s.t_k),
                        ..*s
                    }
                }
                _ => break,
            };
            self.profile[self.next] = point(self.p, &at);
            self.next += 1;
        }
        self.last = Some(*s);
    }
}

fn point(p: &ArccParams, s: &DuctState) -> ProfilePoint {
    ProfilePoint {
        x_m: s.x_m,
        p_pa: s.p_pa,
        t_k: s.t_k,
        mach: s.mach,
        efficiency: mixing_efficiency(p.heat_release_shape, s.x_m / p.combustor_length_m).0,
    }
}

impl DuctModel for Burner<'_> {
    fn rates(&mut self, s: &DuctState) -> Drivers {
        let p = self.p;
        let (w, deta_m) = self.weights(s);
        let t = s.t_k;
        let gases = [&self.unburnt, &self.products, &self.h2];
        let f = gases.map(|g| cp_h_dcp(g, t));
        let rs = gases.map(|g| g.gas_constant_j_kg_k());
        let mix = |v: [f64; 3]| w[0] * v[0] + w[1] * v[1] + w[2] * v[2];
        let (cps, hs) = (f.map(|x| x.0), f.map(|x| x.1));
        let cp = mix(cps);
        let h = mix(hs);
        let r = mix(rs);
        let dcp_dt = mix(f.map(|x| x.2));
        // The wall: friction, heat and the coolant it takes.
        let rho = s.p_pa / (r * t);
        let v = s.v_m_s;
        let run = p.mixing_length_m + s.x_m;
        let re = reynolds_number(rho, v, run, t).max(1e3);
        let smooth = cf_compressible(re, s.mach, t, p.wall_temperature_k);
        let rough = cf_fully_rough(run, p.wall_roughness_m);
        let cf0 = if self.wall { smooth.max(rough) } else { 0.0 };
        let st0 = 0.5 * cf0 * self.pr_m23;
        let t_aw = t + self.recovery * v * v / (2.0 * cp);
        let k = cp * (t_aw - p.wall_temperature_k) / self.dh_coolant;
        let b_h = if k > 0.0 { blowing_parameter(k) } else { 0.0 };
        let b_f = b_h * self.pr_m23;
        let cf = if b_f > 0.0 {
            cf0 * (1.0 + b_f).ln() / b_f
        } else {
            cf0
        };
        let dm = b_h * st0 * rho * v * self.perimeter_m / s.mass_flow_kg_s;
        // Composition rates of the three weights (per metre).
        let dw = [-deta_m - w[0] * dm, deta_m - w[1] * dm, dm - w[2] * dm];
        let dmix = |v: [f64; 3]| dw[0] * v[0] + dw[1] * v[1] + dw[2] * v[2];
        let sum_h_dn = dmix(hs);
        let h0 = h + 0.5 * v * v;
        let heat = ((self.h_supply - h0) * dm - sum_h_dn) / (cp * t);
        let friction = 4.0 * cf / self.diameter_m;
        let dr = dmix(rs);
        let molecular_weight = -dr / r;
        // dT/T (the influence coefficients' temperature row) for the γ(T) part.
        let (g, m2) = (s.gamma, s.mach * s.mach);
        let (kk, n) = (g * m2, (g - 1.0) * m2);
        let one_m = 1.0 - m2;
        let d = if one_m.abs() < 1e-6 {
            1e-6 * self.branch
        } else {
            one_m
        };
        let dlnt = ((1.0 - kk) * heat - 0.5 * kk * n * friction - n * (1.0 + kk) * dm
            + n * molecular_weight)
            / d;
        let cv = cp - r;
        let dcp = dcp_dt * t * dlnt + dmix(cps);
        let gamma = dcp * (1.0 / cp - 1.0 / cv) + dr / cv;
        Drivers {
            area: 0.0,
            heat,
            friction,
            mass: dm,
            molecular_weight,
            gamma,
        }
    }

    fn accepted(&mut self, s: &DuctState) {
        self.record(s);
    }
}

/// The march of the head stream `head` (gas U, already holding the duct fuel) with products
/// `products`, through the constant area `area_m2`.
pub fn march(
    p: &ArccParams,
    head: &Flow,
    products: &Gas,
    hydrogen: &Gas,
    area_m2: f64,
) -> Result<Marched, ArccError> {
    march_with(p, head, products, hydrogen, area_m2, true, REL_TOL)
}

/// [`march`] with the wall (friction, heat, coolant) on or off, to the accuracy `rel_tol`.
pub fn march_with(
    p: &ArccParams,
    head: &Flow,
    products: &Gas,
    hydrogen: &Gas,
    area_m2: f64,
    wall: bool,
    rel_tol: f64,
) -> Result<Marched, ArccError> {
    let props = head.props();
    let start = DuctState::new(
        0.0,
        head.v_m_s / props.speed_of_sound_m_s,
        head.p_pa,
        head.t_k,
        area_m2,
        props.gamma,
        props.molar_mass_kg_mol,
    );
    let h_supply = hydrogen.at(COOLANT_SUPPLY_T_K, 1e5).enthalpy_j_kg;
    let h_wall = hydrogen.at(p.wall_temperature_k, 1e5).enthalpy_j_kg;
    let mut model = Burner {
        p,
        head_kg_s: start.mass_flow_kg_s,
        unburnt: head.gas,
        products: *products,
        h2: *hydrogen,
        h_supply,
        dh_coolant: (h_wall - h_supply).max(1.0),
        wall,
        pr_m23: PRANDTL.powf(-2.0 / 3.0),
        recovery: PRANDTL.cbrt(),
        perimeter_m: 2.0 * (p.capture_width_m + p.capture_height_m),
        diameter_m: p.hydraulic_diameter_m(),
        branch: (1.0 - start.mach * start.mach).signum(),
        profile: [ProfilePoint::default(); 6],
        next: 0,
        last: None,
    };
    let length = p.combustor_length_m;
    let end = integrate_duct(start, length, &mut model, rel_tol)?;
    let (exit, choked_at_m) = match end {
        DuctEnd::Exit(e) => (e, None),
        DuctEnd::Choked { x_m, state } => (state, Some(x_m)),
    };
    model.record(&exit);
    if choked_at_m.is_some() {
        // The stations beyond the frozen choke hold its sonic state.
        while model.next < PROFILE_FRACTIONS.len() {
            model.profile[model.next] = point(p, &exit);
            model.next += 1;
        }
    }
    let extrapolate = choked_at_m.map_or(1.0, |x| length / x.max(0.1 * length));
    let (w, _) = model.weights(&exit);
    let gases = [&model.unburnt, &model.products, &model.h2];
    let h_exit: f64 = (0..3).map(|i| w[i] * cp_h_dcp(gases[i], exit.t_k).1).sum();
    let impulse = |s: &DuctState| s.p_pa * area_m2 + s.mass_flow_kg_s * s.v_m_s;
    let coolant = extrapolate * (exit.mass_flow_kg_s - start.mass_flow_kg_s).max(0.0);
    Ok(Marched {
        friction_n: extrapolate * (impulse(&start) - impulse(&exit)),
        coolant_kg_s: coolant,
        wall_heat_w: coolant * (h_wall - h_supply),
        exit: point(p, &exit),
        exit_v_m_s: exit.v_m_s,
        exit_total_enthalpy_j_kg: h_exit + 0.5 * exit.v_m_s * exit.v_m_s,
        profile: model.profile,
        choked_at_m,
    })
}
