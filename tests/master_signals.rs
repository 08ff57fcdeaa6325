//! SIGINT and SIGTERM mid-run (issue 14): the run stops, the CSV holds whole rows up to the
//! stop and reads back, and no temporary directory is left.

mod master_support;

use master_support::*;
use std::time::{Duration, Instant};

fn interrupt_mid_run(signal: &str) {
    let d = scratch(&format!("signal_{signal}"));
    let tmp = d.join("tmp");
    std::fs::create_dir_all(&tmp).unwrap();
    // Far more steps than the test waits for.
    let ssd = write_chain_ssd(&d, 1e-4);
    let out = d.join("r.csv");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_arcc"))
        .args(["run", ssd.to_str().unwrap(), "--stop-time", "1e6", "--out"])
        .arg(&out)
        .env("TMPDIR", &tmp)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(1500));
    let sent = std::process::Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    let t = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        assert!(
            t.elapsed() < Duration::from_secs(10),
            "the run did not stop"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut err = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut err).unwrap();
    assert!(!status.success());
    assert!(
        err.contains("interrupted by SIGINT or SIGTERM: the "),
        "{err}"
    );
    let (names, rows) = read_csv(&out);
    assert!(rows.len() > 10, "{} rows", rows.len());
    assert!(rows.iter().all(|r| r.len() == names.len()));
    assert!(
        err.contains(&format!("the {} rows written are in", rows.len())),
        "{err}"
    );
    assert_eq!(
        std::fs::read_dir(&tmp).unwrap().count(),
        0,
        "temp dirs left"
    );
    // Only the script's files and the results: no `.partial` sibling.
    let mut left: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, ["SystemStructure.ssd", "r.csv", "tmp"]);
}

#[test]
fn signal_sigint_mid_run_keeps_a_readable_csv_and_no_temp_dir() {
    interrupt_mid_run("INT");
}

#[test]
fn signal_sigterm_mid_run_keeps_a_readable_csv_and_no_temp_dir() {
    interrupt_mid_run("TERM");
}
