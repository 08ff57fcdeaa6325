//! Hostile archives (issue 14): a zip bomb, aliased central-directory entries, too many
//! entries, a `modelIdentifier` that leaves the archive, an `.ssp` component outside the
//! archive, and the temporary directories (0700, removed even when read-only). The archives
//! are written byte by byte (`tests/common/zip_writer.rs`), small on disk.

mod master_support;

use arcc::master::fmu::{Fmu, Load};
use arcc::master::tempdirs::TempTree;
use master_support::*;
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[path = "common/zip_writer.rs"]
mod zip_writer;
use zip_writer::{crc32, deflate_zeros, stored, write_zip, Member};

/// The members of the test FMU `mt_gain` (its description and library, stored).
fn gain_members() -> (String, Vec<u8>) {
    (xml("mt_gain"), library("mt_gain"))
}

fn arcc(args: &[&str], tmp: &Path) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_arcc"))
        .args(args)
        .env("TMPDIR", tmp)
        .output()
        .unwrap()
}

fn tmp_dir(d: &Path) -> PathBuf {
    let t = d.join("tmp");
    std::fs::create_dir_all(&t).unwrap();
    t
}

#[test]
fn prop_resource_a_zip_bomb_is_refused_within_a_second_before_anything_is_written() {
    let d = scratch("archive_bomb");
    let (md, so) = gain_members();
    // 1.5 GiB of zeros in about 9.6 MB is too slow to write here; the headers declare it,
    // and the 13-bit pairs below decompress to 2 MiB for the check of what is written.
    let bomb = deflate_zeros(8_200);
    let crc = crc32(&vec![0u8; 1 + 258 * 8_200]);
    let honest = d.join("honest.fmu");
    write_zip(
        &honest,
        &[
            stored("modelDescription.xml", md.as_bytes()),
            stored("binaries/linux64/mt_gain.so", &so),
            Member("resources/zeros.bin", 8, &bomb, 1_610_612_736, crc),
        ],
        &[],
    );
    let t = Instant::now();
    let e = Fmu::open_with(&honest, Load::DescriptionOnly)
        .err()
        .unwrap()
        .to_string();
    assert!(t.elapsed().as_secs_f64() < 1.0);
    assert!(
        e.contains(
            "would unpack to more than 1024 MiB, the limit (raise it with --max-unpacked-mib)"
        ),
        "{e}"
    );
    // A lying header (1 KB declared for 2 MiB): the zip reader stops at the declared size,
    // and the master counts what it writes as well (here with the limit lowered to 1 MiB).
    let lying = d.join("lying.fmu");
    write_zip(
        &lying,
        &[
            stored("modelDescription.xml", md.as_bytes()),
            stored("binaries/linux64/mt_gain.so", &so),
            Member("resources/zeros.bin", 8, &bomb, 1024, crc),
        ],
        &[],
    );
    let tmp = tmp_dir(&d);
    let out = arcc(&["inspect", lying.to_str().unwrap()], &tmp);
    assert!(out.status.success(), "inspect reads the description only");
    let ssd = write_ssd(&d, &[Comp("g", lying.clone(), &[])], &[], 1.0, 0.1);
    let out = arcc(
        &["check", ssd.to_str().unwrap(), "--max-unpacked-mib", "1"],
        &tmp,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(err.contains("lying.fmu: corrupted or not a zip archive: File is larger than its declared uncompressed size"), "{err}");
    assert_eq!(
        std::fs::read_dir(&tmp).unwrap().count(),
        0,
        "temp dirs left"
    );
}

#[test]
fn prop_resource_aliased_entries_and_too_many_entries_are_refused() {
    let d = scratch("archive_alias");
    let (md, so) = gain_members();
    let p = d.join("alias.fmu");
    let aliases: Vec<(String, usize)> = (0..1000).map(|k| (format!("resources/a{k}"), 1)).collect();
    write_zip(
        &p,
        &[
            stored("modelDescription.xml", md.as_bytes()),
            stored("binaries/linux64/mt_gain.so", &so),
        ],
        &aliases,
    );
    let t = Instant::now();
    let e = Fmu::open_with(&p, Load::DescriptionOnly)
        .err()
        .unwrap()
        .to_string();
    assert!(t.elapsed().as_secs_f64() < 1.0);
    assert!(
        e.contains("overlap in the archive (aliased entries are refused)"),
        "{e}"
    );
    let tmp = tmp_dir(&d);
    let ssd = write_ssd(&d, &[Comp("g", fmu("mt_gain"), &[])], &[], 1.0, 0.1);
    let out = arcc(
        &["check", ssd.to_str().unwrap(), "--max-archive-entries", "1"],
        &tmp,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("more than the limit of 1 (raise it with --max-archive-entries)"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_dir(&tmp).unwrap().count(),
        0,
        "temp dirs left"
    );
}

#[test]
fn prop_code_a_model_identifier_outside_the_archive_is_refused_and_check_loads_nothing() {
    let d = scratch("archive_identifier");
    let (md, so) = gain_members();
    let evil = md.replace(
        "modelIdentifier=\"mt_gain\"",
        "modelIdentifier=\"../../outside/evil\"",
    );
    assert_ne!(evil, md);
    let p = d.join("evil.fmu");
    arcc::packaging::write_fmu(&p, "mt_gain", evil.as_bytes(), &so, None).unwrap();
    let e = Fmu::open(&p).err().unwrap().to_string();
    assert!(
        e.contains("modelIdentifier `../../outside/evil` is not a C identifier"),
        "{e}"
    );
    // Description only: no library handle, so no FMU code ran.
    let f = Fmu::open_with(&fmu("mt_gain"), Load::DescriptionOnly).unwrap();
    assert!(f.library.is_none());
    let tmp = tmp_dir(&d);
    let ssd = write_chain_ssd(&d, 0.1);
    let out = arcc(&["check", ssd.to_str().unwrap()], &tmp);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = arcc(&["check", "--load", ssd.to_str().unwrap()], &tmp);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let help = arcc(&["check", "--help"], &tmp);
    assert!(String::from_utf8_lossy(&help.stdout).contains("This runs FMU code"));
}

#[test]
fn prop_code_an_ssp_component_outside_the_archive_is_refused() {
    let d = scratch("archive_ssp_outside");
    let ssd = write_ssd(&d, &[Comp("g", fmu("mt_gain"), &[])], &[], 1.0, 0.1);
    let text = std::fs::read(&ssd).unwrap();
    let p = d.join("outside.ssp");
    write_zip(&p, &[stored("SystemStructure.ssd", &text)], &[]);
    let e = arcc::master::ssp::read(&p).err().unwrap().to_string();
    assert!(
        e.contains("component `g`: its source is outside the archive, which is refused"),
        "{e}"
    );
}

#[test]
fn prop_temp_dirs_are_0700_and_removed_even_with_read_only_directories() {
    let t = TempTree::new("arcc-test-").unwrap();
    let path = t.path().to_path_buf();
    let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode(&path), 0o700);
    assert_eq!(mode(path.parent().unwrap()), 0o700);
    let ro = path.join("ro");
    std::fs::create_dir(&ro).unwrap();
    std::fs::write(ro.join("f"), "x").unwrap();
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o500)).unwrap();
    drop(t);
    assert!(!path.exists());
}

/// An FMU of `mt_gain` whose library is a symbolic link `mt_gain.so -> target`, beside
/// `mt_gain.so.1`.
fn fmu_with_link(p: &Path, link: &str, target: &str) {
    let (md, so) = gain_members();
    let mut z = zip::ZipWriter::new(std::fs::File::create(p).unwrap());
    let o = zip::write::SimpleFileOptions::default();
    z.start_file("modelDescription.xml", o).unwrap();
    std::io::Write::write_all(&mut z, md.as_bytes()).unwrap();
    z.start_file("binaries/linux64/mt_gain.so.1", o).unwrap();
    std::io::Write::write_all(&mut z, &so).unwrap();
    z.add_symlink(link, target, o).unwrap();
    z.finish().unwrap();
}

#[test]
fn prop_code_a_library_linked_to_its_sibling_loads_and_a_link_elsewhere_is_refused() {
    let d = scratch("archive_links");
    let good = d.join("good.fmu");
    fmu_with_link(&good, "binaries/linux64/mt_gain.so", "mt_gain.so.1");
    let f = Fmu::open(&good).unwrap();
    assert!(f.library.is_some());
    drop(f);
    let bad = d.join("bad.fmu");
    fmu_with_link(&bad, "binaries/linux64/mt_gain.so", "/etc/passwd");
    let e = Fmu::open_with(&bad, Load::DescriptionOnly)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains(
            "is a symbolic link to `/etc/passwd`: only links to a file beside them are unpacked"
        ),
        "{e}"
    );
}

/// Issue 14: each archive is unpacked and its library loaded once per run, shared by every
/// component with the same source; 200 instances of one gain then run side by side, each
/// with its own state. An FMU that can be instantiated only once per process gets its own
/// copy per component instead.
#[test]
fn prop_resource_each_archive_is_unpacked_once_per_run_and_its_instances_stay_apart() {
    use arcc::master::results::Table;
    use arcc::master::{self, Options, Wiring};
    let d = scratch("unpack_once");
    let n = 200;
    let names: Vec<String> = (0..n).map(|i| format!("g{i}")).collect();
    let ks: Vec<[(&str, f64); 2]> = (0..n)
        .map(|i| [("k", if i % 2 == 0 { 1.01 } else { 0.995 }), ("b", 0.0)])
        .collect();
    let comps: Vec<Comp<'_>> = (0..n)
        .map(|i| Comp(&names[i], fmu("mt_gain"), &ks[i][..]))
        .collect();
    let links: Vec<(String, String)> = (1..n)
        .map(|i| (format!("g{}.y", i - 1), format!("g{i}.u")))
        .collect();
    let link_refs: Vec<(&str, &str)> = links
        .iter()
        .map(|(a, b)| (a.as_str(), b.as_str()))
        .collect();
    let ssd = write_ssd(&d, &comps, &link_refs, 0.2, 0.1);
    let w = Wiring::load(&ssd, &["g0.u=1".into()]).unwrap();
    let first = &w.components[0].fmu;
    assert!(
        w.components
            .iter()
            .all(|c| std::sync::Arc::ptr_eq(&c.fmu, first)),
        "every component of one source shares one unpacked archive"
    );
    let opts = Options {
        record: vec![format!("g{}.y", n - 1)],
        ..Options::default()
    };
    let mut t = Table::default();
    master::run(&w, &opts, &mut t).unwrap();
    // The product of the 200 gains: each instance kept its own k.
    let want: f64 = (0..n)
        .map(|i| if i % 2 == 0 { 1.01 } else { 0.995 })
        .product();
    let got = t.rows.last().unwrap()[1];
    assert!((got - want).abs() <= 1e-12 * want, "y = {got}, want {want}");

    // canBeInstantiatedOnlyOncePerProcess="true": one copy per component.
    let xml = xml("mt_gain").replace(
        "canBeInstantiatedOnlyOncePerProcess=\"false\"",
        "canBeInstantiatedOnlyOncePerProcess=\"true\"",
    );
    assert!(xml.contains("OncePerProcess=\"true\""));
    let once = d.join("once.fmu");
    arcc::packaging::write_fmu(&once, "mt_gain", xml.as_bytes(), &library("mt_gain"), None)
        .unwrap();
    let ssd = write_ssd(
        &d,
        &[Comp("a", once.clone(), &[]), Comp("b", once, &[])],
        &[("a.y", "b.u")],
        0.2,
        0.1,
    );
    let w = Wiring::load(&ssd, &[]).unwrap();
    assert!(!std::sync::Arc::ptr_eq(
        &w.components[0].fmu,
        &w.components[1].fmu
    ));
}

/// Runs `arcc args` and returns its exit success, stderr, wall seconds and peak resident
/// memory in MiB (`ru_maxrss` of `wait4(2)`: the child alone, not this test process).
// The child is reaped by wait4 (which std's Child cannot do while returning rusage).
#[allow(clippy::zombie_processes)]
fn arcc_with_peak(args: &[&str], tmp: &Path) -> (bool, String, f64, f64) {
    let t = Instant::now();
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_arcc"))
        .args(args)
        .env("TMPDIR", tmp)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let pid = child.id() as libc::pid_t;
    let mut stderr = String::new();
    std::io::Read::read_to_string(&mut child.stderr.unwrap(), &mut stderr).unwrap();
    let mut status = 0;
    // SAFETY: an all-zero rusage is valid; wait4 fills it for our own child.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(r, pid, "wait4");
    let ok = libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0;
    assert!(
        !libc::WIFSIGNALED(status),
        "arcc died of a signal: {stderr}"
    );
    (
        ok,
        stderr,
        t.elapsed().as_secs_f64(),
        usage.ru_maxrss as f64 / 1024.0,
    )
}

/// Issue 14's resource test: a zip bomb (1.5 GiB declared in a 21 kB archive), 1 000
/// aliased entries and a `/dev/zero` parameter source are each refused by `arcc check`
/// within 1 s of wall time and 64 MiB of peak memory, before anything is unpacked.
#[test]
fn prop_resource_bomb_aliases_and_dev_zero_are_refused_within_a_second_and_64_mib() {
    let d = scratch("archive_peak");
    let (md, so) = gain_members();
    let bomb = d.join("bomb.fmu");
    let zeros = deflate_zeros(8_200);
    let crc = crc32(&vec![0u8; 1 + 258 * 8_200]);
    write_zip(
        &bomb,
        &[
            stored("modelDescription.xml", md.as_bytes()),
            stored("binaries/linux64/mt_gain.so", &so),
            Member("resources/zeros.bin", 8, &zeros, 1_610_612_736, crc),
        ],
        &[],
    );
    let alias = d.join("alias.fmu");
    let aliases: Vec<(String, usize)> = (0..1000).map(|k| (format!("resources/a{k}"), 1)).collect();
    write_zip(
        &alias,
        &[
            stored("modelDescription.xml", md.as_bytes()),
            stored("binaries/linux64/mt_gain.so", &so),
        ],
        &aliases,
    );
    let dev_zero = d.join("dev_zero");
    std::fs::create_dir_all(&dev_zero).unwrap();
    let zero_ssd = write_ssd(&dev_zero, &[Comp("g", fmu("mt_gain"), &[])], &[], 1.0, 0.1);
    let text = std::fs::read_to_string(&zero_ssd).unwrap().replace(
        "</ssd:Elements>",
        "</ssd:Elements>\n    <ssd:ParameterBindings><ssd:ParameterBinding source=\"/dev/zero\"/></ssd:ParameterBindings>",
    );
    std::fs::write(&zero_ssd, text).unwrap();
    let cases = [
        (
            write_ssd(&d, &[Comp("g", bomb, &[])], &[], 1.0, 0.1),
            "would unpack to more than 1024 MiB",
        ),
        (
            {
                let a = d.join("a");
                std::fs::create_dir_all(&a).unwrap();
                write_ssd(&a, &[Comp("g", alias, &[])], &[], 1.0, 0.1)
            },
            "aliased entries are refused",
        ),
        (zero_ssd, "not a regular file: refused"),
    ];
    let tmp = tmp_dir(&d);
    for (ssd, why) in cases {
        for command in ["check", "run"] {
            let (ok, err, wall_s, peak_mib) =
                arcc_with_peak(&[command, ssd.to_str().unwrap()], &tmp);
            assert!(
                !ok && err.contains(why),
                "{command} {}: {err}",
                ssd.display()
            );
            // 1 s and 64 MiB are the bounds; measured here: 1-3 ms and 8.5 MiB each.
            assert!(wall_s < 1.0, "{command} {why}: {wall_s} s");
            assert!(peak_mib < 64.0, "{command} {why}: peak {peak_mib} MiB");
            eprintln!(
                "{command} ({why}): {:.0} ms, peak {peak_mib:.1} MiB",
                1e3 * wall_s
            );
        }
    }
    assert_eq!(
        std::fs::read_dir(&tmp).unwrap().count(),
        0,
        "temp dirs left"
    );
}
