//! Running systems of test FMUs in the master: algorithms, loops, rollback, stop conditions.

mod master_support;

use arcc::master::results::{NoRows, Table};
use arcc::master::{self, Algorithm, Options, Wiring};
use master_support::*;

/// `x' = k` with the integrator exact for held inputs: x(t) = k t exactly at every point.
#[test]
fn val_integrator_of_constant_gain_is_linear() {
    let d = scratch("linear");
    let ssd = write_ssd(
        &d,
        &[
            Comp("src", fmu("mt_gain"), &[("k", 0.0), ("b", 2.5)]),
            Comp("int", fmu("mt_integrator"), &[]),
        ],
        &[("src.y", "int.u")],
        1.0,
        0.1,
    );
    for alg in [Algorithm::GaussSeidel, Algorithm::Jacobi] {
        let opts = Options {
            algorithm: Some(alg),
            ..Options::default()
        };
        let (s, t) = run_table(&ssd, &opts);
        assert_eq!(s.steps, 10);
        let c = col(&t, "int.x");
        for r in &t.rows {
            // Exact arithmetic up to rounding of t = n h: 1e-12 relative.
            assert!(
                (r[c] - 2.5 * r[0]).abs() <= 1e-12 * (1.0 + r[0]),
                "{alg:?} t={} x={}",
                r[0],
                r[c]
            );
        }
        assert!((t.rows.last().unwrap()[0] - 1.0).abs() < 1e-15);
    }
}

/// Two feedthrough gains in a loop, y1 = u1 + 1, y2 = 0.5 u2, u1 = y2, u2 = y1 (loop gain
/// 0.5): the analytic solution is y1 = 1 / (1 - 0.5) = 2, y2 = 1, at init and every step.
#[test]
fn val_algebraic_loop_converges_to_analytic_solution() {
    let d = scratch("loop");
    let ssd = write_ssd(
        &d,
        &[
            Comp("a", fmu("mt_gain"), &[("k", 1.0), ("b", 1.0)]),
            Comp("b", fmu("mt_gain"), &[("k", 0.5)]),
        ],
        &[("a.y", "b.u"), ("b.y", "a.u")],
        1.0,
        0.25,
    );
    for alg in [Algorithm::GaussSeidel, Algorithm::Jacobi] {
        let (s, t) = run_table(
            &ssd,
            &Options {
                algorithm: Some(alg),
                ..Options::default()
            },
        );
        assert!(s.loop_evaluations > 0);
        let (ca, cb) = (col(&t, "a.y"), col(&t, "b.y"));
        assert_eq!(t.rows.len(), 5);
        for r in &t.rows {
            // The solver's tolerance is 1e-12 relative; 1e-10 leaves room for the last update.
            assert!(
                (r[ca] - 2.0).abs() < 1e-10 && (r[cb] - 1.0).abs() < 1e-10,
                "{alg:?} {r:?}"
            );
        }
    }
}

/// A loop gain above one (2) makes the fixed point diverge; Newton solves the linear loop
/// exactly: y1 = 1 / (1 - 2) = -1.
#[test]
fn val_newton_solves_loop_where_fixed_point_diverges() {
    let d = scratch("newton");
    let ssd = write_ssd(
        &d,
        &[
            Comp("a", fmu("mt_gain"), &[("k", 1.0), ("b", 1.0)]),
            Comp("b", fmu("mt_gain"), &[("k", 2.0)]),
        ],
        &[("a.y", "b.u"), ("b.y", "a.u")],
        0.5,
        0.25,
    );
    let (_, t) = run_table(&ssd, &Options::default());
    let ca = col(&t, "a.y");
    for r in &t.rows {
        // Newton on a linear loop with a finite-difference Jacobian: 1e-8 absolute.
        assert!((r[ca] + 1.0).abs() < 1e-8, "{r:?}");
    }
}

/// Variable steps: the rocket flight at a loose tolerance takes fewer steps than fixed 0.1 s
/// steps and ends at the stop time with every rejection restored.
#[test]
fn prop_variable_steps_adapt() {
    let d = scratch("variable");
    let ssd = write_ssd(
        &d,
        &[
            Comp("engine", fmu("mt_rocket"), &[]),
            Comp("body", fmu("mt_point_mass"), &[]),
        ],
        &[
            ("engine.thrust_n", "body.force_n"),
            ("engine.propellant_flow_kg_s", "body.propellant_flow_kg_s"),
        ],
        100.0,
        0.1,
    );
    let opts = Options {
        tolerance: Some(1e-3),
        ..Options::default()
    };
    let (s, t) = run_table(&ssd, &opts);
    assert_eq!(s.stop_reason, "stop time reached");
    assert!((t.rows.last().unwrap()[0] - 100.0).abs() < 1e-9);
    assert!(s.steps < 1000, "{} steps", s.steps);
    // The thrust drops to zero at burnout (50 s): that step is rejected and retried smaller.
    assert!(s.rejections > 0, "no rejection");
}

/// x' = -x through a gain (k = -1) and an integrator that holds its input over the step:
/// explicit coupling is forward Euler, x_n = (1 - h)^n; iterating each step to agreement is
/// backward Euler, x_n = (1 + h)^-n (both exact for this test's discrete schemes).
#[test]
fn val_coupling_iteration_is_backward_euler() {
    let d = scratch("iterate");
    let ssd = write_ssd(
        &d,
        &[
            Comp("i", fmu("mt_integrator"), &[("x0", 1.0)]),
            Comp("g", fmu("mt_gain"), &[("k", -1.0)]),
        ],
        &[("i.x", "g.u"), ("g.y", "i.u")],
        1.0,
        0.1,
    );
    let explicit = Options {
        algorithm: Some(Algorithm::Jacobi),
        ..Options::default()
    };
    let (_, t) = run_table(&ssd, &explicit);
    let x = col(&t, "i.x");
    // 10 multiplications: rounding stays below 1e-14.
    assert!(
        (t.rows[10][x] - 0.9f64.powi(10)).abs() < 1e-14,
        "{}",
        t.rows[10][x]
    );
    let implicit = Options {
        coupling_iterations: 60,
        ..explicit
    };
    let (s, t) = run_table(&ssd, &implicit);
    // The iteration stops at a change of 1e-12 relative, and contracts by h = 0.1 per pass.
    assert!(
        (t.rows[10][x] - 1.1f64.powi(-10)).abs() < 1e-11,
        "{}",
        t.rows[10][x]
    );
    assert!(s.loop_evaluations > 100);
}

/// x' = -x, x(0) = 1, through an integrator and a gain k = -1 with Jacobi coupling: the
/// exact solution is x(1) = e^-1. Both error estimates must converge as the tolerance tightens
/// (the coupling is first order, so the error falls roughly in proportion to the step).
#[test]
fn val_variable_steps_converge_to_the_exponential() {
    let d = scratch("expdecay");
    let ssd = write_ssd(
        &d,
        &[
            Comp("i", fmu("mt_integrator"), &[("x0", 1.0)]),
            Comp("g", fmu("mt_gain"), &[("k", -1.0)]),
        ],
        &[("i.x", "g.u"), ("g.y", "i.u")],
        1.0,
        0.01,
    );
    let exact = (-1.0f64).exp();
    for (doubling, loose, tight) in [(false, 1e-2, 1e-4), (true, 1e-2, 1e-6)] {
        let error = |tol: f64| {
            let opts = Options {
                algorithm: Some(Algorithm::Jacobi),
                tolerance: Some(tol),
                step_doubling: doubling,
                max_step_s: Some(0.1),
                ..Options::default()
            };
            let (s, t) = run_table(&ssd, &opts);
            assert_eq!(s.stop_reason, "stop time reached");
            let last = t.rows.last().unwrap();
            assert!((last[0] - 1.0).abs() < 1e-12);
            ((last[col(&t, "i.x")] - exact).abs(), s.steps)
        };
        let ((e_loose, n_loose), (e_tight, n_tight)) = (error(loose), error(tight));
        assert!(
            n_tight > n_loose,
            "doubling {doubling}: {n_loose} -> {n_tight} steps"
        );
        // A hundredfold (or more) tighter tolerance must cut the error at least fivefold.
        assert!(
            e_tight < e_loose / 5.0,
            "doubling {doubling}: {e_loose} -> {e_tight}"
        );
        // First-order coupling with the tight tolerance: within 1e-3 of e^-1.
        assert!(e_tight < 1e-3, "doubling {doubling}: {e_tight}");
    }
}

/// An `.fmu` given where a system is expected runs alone, named by its file stem, with its
/// own DefaultExperiment (mt_integrator: stop 1 s, step 0.1 s) and `--set` applied.
#[test]
fn val_a_single_fmu_runs_alone() {
    let w = Wiring::load(&fmu("mt_integrator"), &["mt_integrator.u=2".into()]).unwrap();
    assert_eq!(w.components.len(), 1);
    let mut t = Table::default();
    let s = master::run(&w, &Options::default(), &mut t).unwrap();
    assert_eq!(s.stop_reason, "stop time reached");
    assert_eq!(s.steps, 10);
    let last = t.rows.last().unwrap();
    assert!((last[0] - 1.0).abs() < 1e-12);
    // x' = 2 for 1 s; ten additions of 0.2 round below 1e-12.
    assert!((last[col(&t, "mt_integrator.x")] - 2.0).abs() < 1e-12);
}

/// A binary file given as a system is refused with a message that says what a system is.
#[test]
fn prop_a_binary_file_as_a_system_is_named_and_explained() {
    let d = scratch("binary-system");
    let p = d.join("results.bin");
    std::fs::write(&p, [0xffu8, 0xfe, 0x00, 0x80]).unwrap();
    let Err(e) = Wiring::load(&p, &[]) else {
        panic!("a binary file loaded as a system");
    };
    let e = e.to_string();
    assert!(e.contains("results.bin"), "{e}");
    assert!(
        e.contains("not a UTF-8 text file: a system is an .ssd (XML) or an .ssp archive"),
        "{e}"
    );
}

/// `parallel_auto` times the first Jacobi steps' FMU calls both ways, in alternation, and
/// keeps the faster. The results are bit-identical to plain sequential Jacobi, and for these
/// light FMUs (well under a microsecond of FMU work per step, against a thread hand-off of
/// several microseconds: a margin of more than ten) the choice is sequential. Asking for it
/// with Gauss-Seidel is an error.
#[test]
fn prop_parallel_auto_measures_and_keeps_the_faster_way() {
    let d = scratch("parallel-auto");
    let ssd = write_chain_ssd(&d, 0.005);
    let jacobi = |auto: bool| Options {
        algorithm: Some(Algorithm::Jacobi),
        parallel_auto: auto,
        ..Options::default()
    };
    let (plain, tp) = run_table(&ssd, &jacobi(false));
    let (auto, ta) = run_table(&ssd, &jacobi(true));
    assert_eq!(plain.jacobi_threads, None);
    let choice = auto.jacobi_threads.expect("a choice after 64 timed steps");
    assert!(choice.starts_with("sequential by measurement"), "{choice}");
    assert_eq!(tp.rows, ta.rows);

    let w = Wiring::load(&ssd, &[]).unwrap();
    let opts = Options {
        algorithm: Some(Algorithm::GaussSeidel),
        parallel_auto: true,
        ..Options::default()
    };
    let Err(e) = master::run(&w, &opts, &mut NoRows) else {
        panic!("parallel_auto with Gauss-Seidel ran");
    };
    assert!(
        e.to_string()
            .contains("applies to the Jacobi algorithm only"),
        "{e}"
    );
}

/// `--input`: a file drives the integrator's rate u = t (rows at 0 and 1 s, interpolated), held
/// over each step from its start, so x after n steps of h is the left Riemann sum
/// h^2 n (n - 1) / 2 of t dt; a column that names no input, or a connected one, is refused
/// with the file and the variable named.
#[test]
fn val_input_file_drives_an_input_by_interpolation() {
    let d = scratch("input-file");
    let ssd = write_ssd(&d, &[Comp("i", fmu("mt_integrator"), &[])], &[], 1.0, 0.1);
    let csv = d.join("in.csv");
    std::fs::write(&csv, "time,i.u\n0,0\n1,1\n").unwrap();
    let opts = Options {
        input: Some(csv.clone()),
        ..Options::default()
    };
    let (_, t) = run_table(&ssd, &opts);
    let cx = col(&t, "i.x");
    for (n, r) in t.rows.iter().enumerate() {
        let want = 0.01 * (n * n.saturating_sub(1)) as f64 / 2.0;
        // Sums of ten multiples of 0.01: 1e-12 covers their rounding.
        assert!((r[cx] - want).abs() < 1e-12, "row {n}: {} vs {want}", r[cx]);
    }
    std::fs::write(&csv, "time,i.nothing\n0,0\n").unwrap();
    let w = Wiring::load(&ssd, &[]).unwrap();
    let err = master::run(&w, &opts, &mut NoRows).unwrap_err().to_string();
    assert!(
        err.contains("in.csv") && err.contains("column `i.nothing`: no variable"),
        "{err}"
    );
    std::fs::write(&csv, "time,i.u\n0,0\n1,x\n").unwrap();
    let err = master::run(&w, &opts, &mut NoRows).unwrap_err().to_string();
    assert!(
        err.contains("line 3, column `i.u`: `x` is not a number"),
        "{err}"
    );
}
