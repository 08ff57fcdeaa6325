//! `arcc engine`: the ARCC engine with the default geometry at one flight condition: the
//! station table, thrust, Isp, air flow, augmentation, the active constraint and the phase.

use crate::engine::arcc::{ArccInputs, ArccOutputs, Warm};
use crate::engine::{ArccEngine, ArccParams};

/// Arguments of `arcc engine`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Flight Mach number.
    #[arg(long)]
    pub mach: f64,
    /// Geometric altitude (m), for the USSA 1976 ambient state.
    #[arg(long, conflicts_with = "q_pa", required_unless_present = "q_pa")]
    pub altitude_m: Option<f64>,
    /// Or the dynamic pressure (Pa): the altitude on the USSA 1976 where q∞ = ½γp∞M² holds.
    #[arg(long)]
    pub q_pa: Option<f64>,
    /// Throttle, 0–1.
    #[arg(long, default_value_t = 1.0)]
    pub throttle: f64,
    /// Angle of attack (deg).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub alpha_deg: f64,
    /// Rocket O/F.
    #[arg(long, default_value_t = 6.0)]
    pub of: f64,
    /// Overall equivalence ratio of the air with all the hydrogen.
    #[arg(long, default_value_t = 1.0)]
    pub duct_phi: f64,
    #[command(flatten)]
    #[allow(missing_docs)]
    pub report: super::json::Json,
}

/// The JSON object of `--json`: the flight condition and the engine's own outputs.
#[derive(Debug, serde::Serialize)]
struct Output {
    altitude_m: f64,
    inputs: ArccInputs,
    #[serde(flatten)]
    outputs: ArccOutputs,
}

/// Runs `arcc engine`.
pub fn run(a: Args) -> anyhow::Result<()> {
    let h = match (a.altitude_m, a.q_pa) {
        (Some(h), _) => h,
        (None, Some(q)) => {
            crate::atmosphere::altitude_for_dynamic_pressure(a.mach, q).ok_or_else(|| {
                anyhow::anyhow!(
                    "q = {q} Pa at M {} needs an ambient pressure outside the USSA 1976 \
                     between -4 and 150 km",
                    a.mach
                )
            })?
        }
        (None, None) => anyhow::bail!("give --altitude-m or --q-pa"),
    };
    let atm = crate::atmosphere::ussa1976(h)?;
    let inputs = ArccInputs {
        mach: a.mach,
        ambient_pressure_pa: atm.pressure_pa,
        ambient_temperature_k: atm.temperature_k,
        alpha_rad: a.alpha_deg.to_radians(),
        throttle: a.throttle,
        mixture_ratio: a.of,
        duct_equivalence_ratio: a.duct_phi,
    };
    let engine = ArccEngine::new(ArccParams::DEFAULT)?;
    let outputs = engine.evaluate(&inputs, &mut Warm::default())?;
    if a.report.json {
        let out = Output {
            altitude_m: h,
            inputs,
            outputs,
        };
        super::json::print(&out)?;
    } else {
        print!("{}", text(h, &inputs, &outputs));
    }
    Ok(())
}

fn text(h: f64, x: &ArccInputs, o: &ArccOutputs) -> String {
    let mut s = format!(
        "ARCC engine, default geometry: M {} at {h:.1} m (p {:.1} Pa, T {:.2} K), alpha {:.2} deg, \
         throttle {}, O/F {}, duct phi {}\n\
         phase {:?} ({:?})\n\
         thrust          {:>14.1} N      normal force {:.1} N, moment {:.1} N.m\n\
         Isp             {:>14.2} s      (all propellant {:.3} kg/s: LOX {:.3}, LH2 {:.3})\n\
         air flow        {:>14.3} kg/s   specific thrust {:.1} N.s/kg\n\
         augmentation    {:>14.4}        (over the rockets alone at this p)\n\
         efficiencies    eta_p {:.4}  eta_th {:.4}  eta_j {:.4}  (eqs. 2.4.1.49-52 on the air: \
         Vj = F/mdot_air + V0 carries the rockets' flow too, so eta_th may exceed 1)\n\n\
         {:<9} {:>12} {:>9} {:>8} {:>9} {:>10} {:>9}  major species\n",
        x.mach,
        x.ambient_pressure_pa,
        x.ambient_temperature_k,
        x.alpha_rad.to_degrees(),
        x.throttle,
        x.mixture_ratio,
        x.duct_equivalence_ratio,
        o.operating_phase,
        o.constraint,
        o.thrust_axial_n,
        o.thrust_normal_n,
        o.thrust_moment_nm,
        o.specific_impulse_s,
        o.propellant_flow_kg_s,
        o.lox_flow_kg_s,
        o.lh2_flow_kg_s,
        o.air_flow_kg_s,
        o.specific_thrust_air_n_s_kg,
        o.thrust_augmentation,
        o.propulsive_efficiency,
        o.thermal_efficiency,
        o.jet_efficiency,
        "station",
        "p (Pa)",
        "T (K)",
        "M",
        "V (m/s)",
        "mdot kg/s",
        "A (m2)",
    );
    for st in o.stations.iter().filter(|st| !st.name.is_empty()) {
        let species: Vec<String> = st
            .major_species
            .iter()
            .map(|(n, x)| format!("{n} {x:.3}"))
            .collect();
        s += &format!(
            "{:<9} {:>12.1} {:>9.1} {:>8.3} {:>9.1} {:>10.2} {:>9.3}  {}\n",
            st.name,
            st.p_pa,
            st.t_k,
            st.mach,
            st.v_m_s,
            st.mass_flow_kg_s,
            st.area_m2,
            species.join(", ")
        );
    }
    let b = &o.burner;
    if b.profile.iter().any(|pt| pt.p_pa > 0.0) {
        s += &format!(
            "\nburner 4 -> 5 (marched, frozen at the local mixing efficiency; half the heat by \
             x = {:.2} m)\n\
             wall heat {:.3} MW into the coolant and back; coolant {:.3} kg/s ({:.3} % of the \
             exit flow); duct fuel {:.3} kg/s; wall friction {:.1} N\n\
             marched frozen exit over the equilibrium exit: T {:+.4}, p {:+.4}, V {:+.4}\n\
             {:>8} {:>12} {:>9} {:>8} {:>8}\n",
            b.half_heat_x_m,
            b.wall_heat_w * 1e-6,
            b.coolant_kg_s,
            100.0 * b.coolant_fraction,
            b.duct_fuel_kg_s,
            b.friction_n,
            b.frozen_minus_equilibrium[0],
            b.frozen_minus_equilibrium[1],
            b.frozen_minus_equilibrium[2],
            "x (m)",
            "p (Pa)",
            "T (K)",
            "M",
            "eta",
        );
        for pt in &b.profile {
            s += &format!(
                "{:>8.2} {:>12.1} {:>9.1} {:>8.3} {:>8.3}\n",
                pt.x_m, pt.p_pa, pt.t_k, pt.mach, pt.efficiency
            );
        }
        if let Some(x) = b.choked_at_m {
            s += &format!(
                "the frozen march reaches M = 1 at x = {x:.2} m (its wall integrals extrapolated \
                 from there); the equilibrium exit above does not choke\n"
            );
        }
    }
    s
}
