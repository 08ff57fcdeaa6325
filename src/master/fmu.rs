//! Opening an `.fmu`: read `modelDescription.xml` from the archive, unpack only it, this
//! platform's binaries (`binaries/linux64/`) and `resources/` into a private temporary directory (removed when the
//! [`Fmu`] is dropped), and, unless only its description is wanted, bind
//! `binaries/linux64/<id>.so`.

use super::archive::Archive;
use super::description::{self, ModelDescription};
use super::error::{MasterError, Result};
use super::library::Library;
use super::tempdirs::TempTree;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The platform directory of this build.
pub const PLATFORM: &str = "linux64";

/// An unpacked FMU, loaded unless it was opened with [`Load::DescriptionOnly`]. Instances
/// hold an [`Arc`] to it.
pub struct Fmu {
    /// The `.fmu` file.
    pub path: PathBuf,
    /// Its model description.
    pub description: ModelDescription,
    /// The bound functions (`None`: opened for its description only, no FMU code run).
    pub library: Option<Library>,
    /// The `resources/` directory as a `file://` URI.
    pub resource_uri: String,
    // Dropped last: the library must be unloaded before its file is removed.
    _dir: TempTree,
}

/// How far [`Fmu::open`] goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Load {
    /// Check that the binary is there, but do not load it: no FMU code runs.
    DescriptionOnly,
    /// Load the library and resolve its functions (its constructors run).
    Binary,
}

/// Whether `s` is a C identifier, as FMI 2.0 requires of `modelIdentifier` (it names the
/// library file and prefixes its functions).
pub fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn description_of(zip: &mut Archive, path: &Path) -> Result<ModelDescription> {
    let md_path = path.join("modelDescription.xml");
    let text = zip
        .read_text("modelDescription.xml", &md_path)?
        .ok_or_else(|| MasterError::MalformedXml {
            path: md_path.clone(),
            reason: "the archive has no modelDescription.xml".into(),
        })?;
    let md = description::parse(&text, &md_path)?;
    if !is_c_identifier(&md.model_identifier) {
        return Err(MasterError::MalformedXml {
            path: md_path,
            reason: format!(
                "modelIdentifier `{}` is not a C identifier (FMI 2.0, section 2.2.1)",
                md.model_identifier
            ),
        });
    }
    Ok(md)
}

/// Reads the model description of the FMU at `path` without unpacking it (`inspect`).
pub fn read_model_description(path: &Path) -> Result<ModelDescription> {
    description_of(&mut Archive::open(path)?, path)
}

fn no_binary(zip: &Archive, path: &Path, rel: String) -> MasterError {
    let mut found: Vec<String> = zip
        .names()
        .iter()
        // Only folders that hold a file (`binaries/win64/x.dll`), not an empty directory entry.
        .filter_map(|n| {
            let (platform, file) = n.strip_prefix("binaries/")?.split_once('/')?;
            (!platform.is_empty() && !file.is_empty() && !file.ends_with('/')).then_some(platform)
        })
        .map(str::to_string)
        .collect();
    found.sort();
    found.dedup();
    let found = if found.is_empty() {
        " (it has no binaries/ at all)".to_string()
    } else {
        format!(" (it has binaries for: {})", found.join(", "))
    };
    MasterError::NoBinary {
        path: path.to_path_buf(),
        expected: rel,
        found,
    }
}

impl Fmu {
    /// Unpacks and loads the FMU at `path`.
    pub fn open(path: &Path) -> Result<Arc<Self>> {
        Self::open_with(path, Load::Binary)
    }

    /// Unpacks the FMU at `path` and, with [`Load::Binary`], loads it.
    pub fn open_with(path: &Path, load: Load) -> Result<Arc<Self>> {
        let mut zip = Archive::open(path)?;
        let md = description_of(&mut zip, path)?;
        let rel = format!("binaries/{PLATFORM}/{}.so", md.model_identifier);
        if !zip.has(&rel) {
            return Err(no_binary(&zip, path, rel));
        }
        let dir = TempTree::new("arcc-fmu-")?;
        // All of this platform's binaries: a library may load others beside it ($ORIGIN).
        let binaries = format!("binaries/{PLATFORM}/");
        zip.unpack(dir.path(), |n| {
            n == "modelDescription.xml" || n.starts_with(&binaries) || n.starts_with("resources/")
        })?;
        let so = dir.path().join(&rel);
        let inside = std::fs::canonicalize(&so)
            .ok()
            .zip(std::fs::canonicalize(dir.path()).ok())
            .is_some_and(|(so, d)| so.starts_with(d));
        if !inside || !so.is_file() {
            return Err(MasterError::Unsupported {
                path: path.to_path_buf(),
                reason: format!("{rel} does not resolve to a file inside the unpacked archive"),
            });
        }
        let library = match load {
            Load::Binary => Some(Library::load(
                &so,
                path,
                &rel,
                md.can_get_and_set_fmu_state,
            )?),
            Load::DescriptionOnly => None,
        };
        let resource_uri = format!("file://{}/resources", dir.path().display());
        Ok(Arc::new(Self {
            path: path.to_path_buf(),
            description: md,
            library,
            resource_uri,
            _dir: dir,
        }))
    }
}
