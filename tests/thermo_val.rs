//! Thermochemistry against outside truth: NASA CEA rocket values and the H2/air flame.
//!
//! CEA reference: NASA CEA (Gordon & McBride, RP-1311), rocket problem, LO2/LH2 at
//! pc = 100 bar, infinite-area combustor, H2(L) at 20.27 K and O2(L) at 90.17 K, values as
//! given in issue 3. CEA uses the NASA Glenn 9-coefficient data (and O3 among the products);
//! ours are the NASA-7 fits of GRI-Mech 3.0 high-T, so small differences are expected.

use arcc::thermo::{h2_air_flame, rocket_performance, RocketInput};

const OF: [f64; 6] = [3.0, 4.0, 5.0, 6.0, 7.0, 8.0];

fn lox_lh2(of: f64) -> arcc::thermo::RocketPerformance {
    rocket_performance(&RocketInput::lox_lh2(100.0e5, of, 50.0)).expect("rocket performance")
}

#[test]
fn val_cea_lox_lh2_chamber_temperature_100_bar() {
    let cea_k = [2453.0, 2957.0, 3309.0, 3524.0, 3624.0, 3642.0];
    for (of, t_ref) in OF.iter().zip(cea_k) {
        let t = lox_lh2(*of).chamber.temperature_k;
        // 10 K: the tolerance; it covers the different species data (NASA-7 GRI fits
        // against CEA's NASA-9 Glenn data), which shift the dissociation near 3500 K.
        assert!(
            (t - t_ref).abs() <= 10.0,
            "O/F {of}: Tc {t:.1} K, CEA {t_ref} K"
        );
    }
}

#[test]
fn val_cea_lox_lh2_vacuum_isp_eps_50_shifting() {
    let cea_s = [448.4, 457.1, 459.0, 456.5, 450.3, 438.8];
    for (of, isp_ref) in OF.iter().zip(cea_s) {
        let isp = lox_lh2(*of).shifting.isp_vac_s;
        // 1 s: the tolerance (0.2 %), the spread expected from the species data.
        assert!(
            (isp - isp_ref).abs() <= 1.0,
            "O/F {of}: Isp {isp:.2} s, CEA {isp_ref} s"
        );
    }
}

#[test]
fn val_cea_lox_lh2_cstar() {
    for (of, c_ref) in [(5.0, 2375.6), (6.0, 2311.0)] {
        let c = lox_lh2(of).shifting.cstar_m_s;
        // 0.5 %: the tolerance for c*.
        assert!(
            ((c - c_ref) / c_ref).abs() <= 0.005,
            "O/F {of}: c* {c:.1} m/s, CEA {c_ref} m/s"
        );
    }
}

#[test]
fn val_cea_frozen_expansion_below_shifting() {
    // Theory (RP-1311 ch. 6; Sutton, Rocket Propulsion Elements, sec. 5.3): frozen expansion
    // recovers no recombination energy, so its vacuum Isp lies below the shifting one, and
    // the gap grows with the chamber dissociation (i.e. with O/F here).
    let mut last_gap = 0.0;
    for of in [4.0, 6.0, 8.0] {
        let r = lox_lh2(of);
        let gap = r.shifting.isp_vac_s - r.frozen.isp_vac_s;
        assert!(gap > 0.0, "O/F {of}: frozen Isp above shifting");
        assert!(gap > last_gap, "O/F {of}: gap {gap:.2} s not growing");
        last_gap = gap;
    }
}

#[test]
fn val_throat_is_sonic_and_exit_matches_area_ratio() {
    // Theory: at the throat of an isentropic nozzle the mass flux is largest, where u = a.
    let r = lox_lh2(6.0);
    let t = &r.shifting.throat;
    // 1e-6: the throat iteration stops at |u²-a²|/a² < 1e-9.
    assert!((t.mach - 1.0).abs() < 1e-6, "throat Mach {}", t.mach);
    // 1e-8: the exit iteration stops at |ln(A/A*) - ln ε| < 1e-10.
    assert!((r.shifting.exit.area_ratio - 50.0).abs() < 1e-8);
    assert!((r.frozen.exit.area_ratio - 50.0).abs() < 1e-8);
}

#[test]
fn val_h2_air_stoichiometric_flame_1_atm() {
    // About 2380 K: issue 3 (CEA/Cantera value); Turns, An Introduction to Combustion (2nd
    // ed.), Appendix B, lists 2383 K for H2/air at 298 K and 1 atm.
    let s = h2_air_flame(1.0, 298.15, 101_325.0, None).expect("flame");
    // 10 K: the tolerance; the air model (N2/O2/Ar without CO2) and the data set
    // move the flame by a few kelvin.
    assert!(
        (s.temperature_k - 2380.0).abs() <= 10.0,
        "flame {:.1} K",
        s.temperature_k
    );
}
