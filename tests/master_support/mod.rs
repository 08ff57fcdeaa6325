//! Shared by the master's integration tests: builds the test FMUs under `tests/fmus/` (release),
//! packages them with `arcc::packaging::write_fmu` into `target/fmu/test/`, and writes systems.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// The test FMU identifiers.
pub const IDS: [&str; 5] = [
    "mt_gain",
    "mt_integrator",
    "mt_rocket",
    "mt_point_mass",
    "mt_faulty",
];

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The model description a test FMU library renders (`arcc_model_description`).
fn xml_of(lib: &Path) -> String {
    arcc::packaging::library_text(lib, "arcc_model_description").unwrap()
}

/// The directory holding `<id>.fmu` for every test FMU, built once per test binary.
pub fn fmu_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let root = root();
        let ids: Vec<String> = IDS.iter().map(|s| s.to_string()).collect();
        arcc::packaging::cargo_build_release(&root, &ids).expect("building the test FMUs");
        let target = arcc::packaging::target_dir(&root);
        let dir = target.join("fmu").join("test");
        std::fs::create_dir_all(&dir).unwrap();
        for id in IDS {
            let so = target.join("release").join(format!("lib{id}.so"));
            let lib = std::fs::read(&so).unwrap();
            let out = dir.join(format!("{id}.fmu"));
            arcc::packaging::write_fmu(&out, id, xml_of(&so).as_bytes(), &lib, None).unwrap();
        }
        dir
    })
}

/// The project's product FMUs (every crate under `fmus/`), built and packaged into
/// `target/fmu/` and (FMI 3.0) `target/fmu3/` once per test binary.
pub fn product_fmus() {
    static DONE: OnceLock<()> = OnceLock::new();
    DONE.get_or_init(|| {
        let root = root();
        let ids = arcc::packaging::fmu_ids(&root).expect("listing the product FMUs");
        arcc::packaging::cargo_build_release(&root, &ids).expect("building the product FMUs");
        for id in &ids {
            arcc::packaging::package(&root, id).expect("packaging a product FMU");
            // The FMI 3.0 build of the same library (examples/*/SystemStructure_fmi3.ssd).
            arcc::packaging::package3_with(&root, id, false)
                .expect("packaging a product FMU as FMI 3.0");
        }
    });
}

/// The path of a packaged test FMU.
pub fn fmu(id: &str) -> PathBuf {
    fmu_dir().join(format!("{id}.fmu"))
}

/// The FMI 3.0 build of test FMU `id` (`mt_gain` or `mt_integrator`, which export both ABIs),
/// packaged into `target/fmu/test3/` from the library that [`fmu_dir`] built, once per process
/// (never an archive left from an earlier build).
pub fn fmu3(id: &str) -> PathBuf {
    static DONE: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());
    let dir = fmu_dir().with_file_name("test3");
    let out = dir.join(format!("{id}.fmu"));
    let mut done = DONE.lock().unwrap();
    if !done.iter().any(|d| d == id) {
        std::fs::create_dir_all(&dir).unwrap();
        let so = arcc::packaging::target_dir(&root())
            .join("release")
            .join(format!("lib{id}.so"));
        let xml = arcc::packaging::library_text(&so, "arcc_model_description3").unwrap();
        arcc::packaging::write_fmu3(&out, id, xml.as_bytes(), &std::fs::read(&so).unwrap(), None)
            .unwrap();
        done.push(id.to_string());
    }
    out
}

/// The modelDescription.xml of a packaged test FMU, for building faulty archives.
pub fn xml(id: &str) -> String {
    let _ = fmu_dir();
    xml_of(
        &arcc::packaging::target_dir(&root())
            .join("release")
            .join(format!("lib{id}.so")),
    )
}

/// The library of a test FMU.
pub fn library(id: &str) -> Vec<u8> {
    let _ = fmu_dir();
    std::fs::read(
        arcc::packaging::target_dir(&root())
            .join("release")
            .join(format!("lib{id}.so")),
    )
    .unwrap()
}

/// A scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = arcc::packaging::target_dir(&root())
        .join("master-tests")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A component: name, FMU path, and inline parameters `(variable, value)`.
pub struct Comp<'a>(pub &'a str, pub PathBuf, pub &'a [(&'a str, f64)]);

/// Writes an SSP 1.0 `.ssd` in `dir` and returns its path. Connections are
/// `("a.y", "b.u")`; `extra` goes inside `<ssd:Connection>` of the connection with that index.
pub fn write_ssd(
    dir: &Path,
    comps: &[Comp<'_>],
    connections: &[(&str, &str)],
    stop_s: f64,
    step_s: f64,
) -> PathBuf {
    let mut x = String::from(concat!(
        r#"<?xml version="1.0" encoding="UTF-8"?>"#,
        "\n",
        r#"<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" version="1.0" name="test">"#,
        "\n",
        r#"  <ssd:System name="root">"#,
        "\n    <ssd:Elements>\n"
    ));
    for Comp(name, path, params) in comps {
        x.push_str(&format!(
            "      <ssd:Component name=\"{name}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\">\n",
            path.display()
        ));
        if !params.is_empty() {
            x.push_str("        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters>\n");
            for (p, v) in *params {
                x.push_str(&format!("          <ssv:Parameter name=\"{p}\"><ssv:Real value=\"{v:?}\"/></ssv:Parameter>\n"));
            }
            x.push_str("        </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>\n");
        }
        x.push_str("      </ssd:Component>\n");
    }
    x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for (from, to) in connections {
        let (a, y) = from.split_once('.').unwrap();
        let (b, u) = to.split_once('.').unwrap();
        x.push_str(&format!(
            "      <ssd:Connection startElement=\"{a}\" startConnector=\"{y}\" endElement=\"{b}\" endConnector=\"{u}\"/>\n"
        ));
    }
    x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    x.push_str(&format!(
        "  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{stop_s:?}\"><ssd:Annotations><ssc:Annotation type=\"org.arcc-cosim.master\"><Master stepSize=\"{step_s:?}\"/></ssc:Annotation></ssd:Annotations></ssd:DefaultExperiment>\n"
    ));
    x.push_str("</ssd:SystemStructureDescription>\n");
    let p = dir.join("SystemStructure.ssd");
    std::fs::write(&p, x).unwrap();
    p
}

/// The four light FMUs in a chain, integrator -> gain (k 0.5) -> gain (k 2) -> integrator
/// (`i1`, `g1`, `g2`, `i2`; `i1.u` unconnected), run to 1 s in steps of `step_s`: the
/// benchmark's system, and the tests' reference for it.
pub fn write_chain_ssd(dir: &Path, step_s: f64) -> PathBuf {
    write_chain_ssd_with(dir, step_s, fmu)
}

/// [`write_chain_ssd`] with the FMUs from `fmu_of` (such as [`fmu3`]).
pub fn write_chain_ssd_with(dir: &Path, step_s: f64, fmu_of: fn(&str) -> PathBuf) -> PathBuf {
    write_ssd(
        dir,
        &[
            Comp("i1", fmu_of("mt_integrator"), &[]),
            Comp("g1", fmu_of("mt_gain"), &[("k", 0.5)]),
            Comp("g2", fmu_of("mt_gain"), &[("k", 2.0)]),
            Comp("i2", fmu_of("mt_integrator"), &[]),
        ],
        &[("i1.x", "g1.u"), ("g1.y", "g2.u"), ("g2.y", "i2.u")],
        1.0,
        step_s,
    )
}

/// Reads a CSV written by the master: header and rows.
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let names = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    (names, rows)
}

/// Loads `ssd` and runs it with `opts` into a table in memory.
pub fn run_table(
    ssd: &Path,
    opts: &arcc::master::Options,
) -> (arcc::master::results::Summary, arcc::master::results::Table) {
    let w = arcc::master::Wiring::load(ssd, &[]).unwrap();
    let mut t = arcc::master::results::Table::default();
    let s = arcc::master::run(&w, opts, &mut t).unwrap();
    (s, t)
}

/// The index of column `name` in `t`.
pub fn col(t: &arcc::master::results::Table, name: &str) -> usize {
    t.names
        .iter()
        .position(|n| n == name)
        .unwrap_or_else(|| panic!("no column {name} in {:?}", t.names))
}
