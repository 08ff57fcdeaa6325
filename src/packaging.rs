//! FMU packaging: `target/fmu/<id>.fmu` = `modelDescription.xml` (from
//! `modeldescriptions/<id>.xml`) + `binaries/linux64/<id>.so` + `documentation/index.html`.
//!
//! The HTML page is written by the FMU crate's own test (it knows the variable table) to
//! `target/fmu/doc/<id>.html`; packaging fails with a clear message when it is missing.

use anyhow::{bail, Context};
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The FMU identifiers: the directories under `fmus/` that hold a Cargo.toml.
pub fn fmu_ids(root: &Path) -> anyhow::Result<Vec<String>> {
    let dir = root.join("fmus");
    let mut ids = Vec::new();
    for e in fs::read_dir(&dir).with_context(|| format!("reading {}", dir.display()))? {
        let e = e?;
        if e.path().join("Cargo.toml").is_file() {
            ids.push(e.file_name().to_string_lossy().into_owned());
        }
    }
    ids.sort();
    Ok(ids)
}

/// `cargo build --release -p <id>...` in `root`.
pub fn cargo_build_release(root: &Path, ids: &[String]) -> anyhow::Result<()> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = std::process::Command::new(cargo);
    cmd.current_dir(root).args(["build", "--release"]);
    for id in ids {
        cmd.args(["-p", id]);
    }
    let status = cmd.status().context("running cargo build")?;
    if !status.success() {
        bail!("cargo build --release failed ({status})");
    }
    Ok(())
}

fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"))
}

/// The documentation page's path for `id`, written by the FMU crate's test.
pub fn doc_path(root: &Path, id: &str) -> PathBuf {
    target_dir(root)
        .join("fmu")
        .join("doc")
        .join(format!("{id}.html"))
}

/// Zips the FMU `id` and returns its path.
pub fn package(root: &Path, id: &str) -> anyhow::Result<PathBuf> {
    let xml = root.join("modeldescriptions").join(format!("{id}.xml"));
    let lib = target_dir(root).join("release").join(format!("lib{id}.so"));
    let doc = doc_path(root, id);
    let xml_text = fs::read(&xml).with_context(|| format!("reading {}", xml.display()))?;
    let lib_bytes = fs::read(&lib).with_context(|| {
        format!(
            "reading {} (build it with cargo build --release -p {id})",
            lib.display()
        )
    })?;
    let doc_text = fs::read(&doc).with_context(|| {
        format!(
            "reading {} (written by `cargo test -p {id}`)",
            doc.display()
        )
    })?;
    let out_dir = target_dir(root).join("fmu");
    fs::create_dir_all(&out_dir)?;
    let out = out_dir.join(format!("{id}.fmu"));
    let file = fs::File::create(&out).with_context(|| format!("creating {}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, bytes) in [
        ("modelDescription.xml".to_string(), &xml_text),
        (format!("binaries/linux64/{id}.so"), &lib_bytes),
        ("documentation/index.html".to_string(), &doc_text),
    ] {
        zip.start_file(name.as_str(), opts)?;
        zip.write_all(bytes)?;
    }
    zip.finish()?;
    Ok(out)
}
