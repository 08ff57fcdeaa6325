//! The ARCC engine's conventional performance measures (book §2.4.1.d) against their own
//! definitions, recomputed here from the engine's thrust, flows and the free stream: the
//! overall propulsive efficiency ηp (eq. 2.4.1.49), its split ηp = ηth·ηj (eq. 2.4.1.50), the
//! thermal efficiency ηth (eq. 2.4.1.51) and the jet efficiency ηj (eq. 2.4.1.52), at rest
//! and along q = 50 kPa.

use arcc::engine::arcc::{ArccInputs, Warm, H2_LOWER_HEATING_VALUE_J_KG};
use arcc::engine::{ArccEngine, ArccParams, OperatingPhase};

/// Free-stream speed of the test (m/s): γ = 1.4 and R = 287.053 J/(kg K). The engine's own
/// uses the air's thermally perfect γ (1.400-1.401 at 216-288 K), 4e-4 relative at most.
fn v0_m_s(x: &ArccInputs) -> f64 {
    x.mach * (1.4 * 287.053 * x.ambient_temperature_k).sqrt()
}

#[test]
fn val_efficiencies_follow_eqs_2_4_1_49_to_52() {
    let engine = ArccEngine::new(ArccParams::DEFAULT).unwrap();
    let mut seen = Vec::new();
    for mach in [0.0, 0.5, 2.0, 3.0, 5.0, 8.0] {
        let x = ArccInputs::full_throttle_on_q(mach, 50_000.0, 0.05).unwrap();
        let o = engine.evaluate(&x, &mut Warm::default()).unwrap();
        assert_ne!(
            o.operating_phase,
            OperatingPhase::Rocket,
            "M {mach}: the duct breathes"
        );
        let v0 = v0_m_s(&x);
        let f = o.lh2_flow_kg_s / o.air_flow_kg_s;
        let heat = f * H2_LOWER_HEATING_VALUE_J_KG;
        let vj = o.thrust_axial_n / o.air_flow_kg_s + v0;
        let (eta_p, eta_th, eta_j) = (
            o.propulsive_efficiency,
            o.thermal_efficiency,
            o.jet_efficiency,
        );
        eprintln!(
            "M {mach}: {:?}, eta_p {eta_p:.4}, eta_th {eta_th:.4}, eta_j {eta_j:.4}",
            o.operating_phase
        );
        // Eq. 2.4.1.50 is an identity of the engine's three values: round-off, 1e-12.
        assert!(
            (eta_p - eta_th * eta_j).abs() <= 1e-12 * eta_th.max(1e-3),
            "M {mach}"
        );
        // Eqs. 2.4.1.49, 2.4.1.51 and 2.4.1.52 from this test's V0: 2e-3 for the two V0
        // (4e-4 relative, which ηp and ηj carry once and ηth, through V0², at M 8 where
        // V0²/Vj² is near 0.8, about five times).
        let tol = 2e-3;
        assert!(
            (eta_th - 0.5 * (vj * vj - v0 * v0) / heat).abs() <= tol * eta_th,
            "M {mach}"
        );
        if mach > 0.0 {
            assert!(
                (eta_p - v0 * (vj - v0) / heat).abs() <= tol * eta_p,
                "M {mach}"
            );
            assert!(
                (eta_j - 2.0 / (vj / v0 + 1.0)).abs() <= tol * eta_j,
                "M {mach}"
            );
        } else {
            // At rest no work is done on the vehicle: ηp = ηj = 0, while the jet still
            // carries kinetic energy (ηth > 0; it was reported as 0 before 2026-12-15).
            assert_eq!((eta_p, eta_j), (0.0, 0.0));
            assert!(eta_th > 0.05, "{eta_th}");
        }
        // No upper bound of 1 here: Vj = F/ṁ_air + V0 carries the rockets' own mass flow
        // (F = (ṁ_air + ṁ_prop) Ve − ṁ_air V0), so ηth of eq. 2.4.1.51 counts the jet's kinetic
        // energy per kilogram of air, (1 + ṁ_prop/ṁ_air)² times the jet's own.
        assert!(eta_th.is_finite() && eta_th > 0.0, "M {mach}: {eta_th}");
        seen.push(o.operating_phase);
    }
    // The states span the breathing phases.
    for ph in [
        OperatingPhase::Ejector,
        OperatingPhase::Ram,
        OperatingPhase::Scram,
    ] {
        assert!(seen.contains(&ph), "{ph:?} not among {seen:?}");
    }
}
