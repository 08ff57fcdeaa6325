//! Opening an `.fmu`: unzip into a private temporary directory (removed when the [`Fmu`] is
//! dropped), read `modelDescription.xml`, and bind `binaries/linux64/<id>.so`.

use super::description::{self, ModelDescription};
use super::error::{MasterError, Result};
use super::library::Library;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The platform directory of this build.
pub const PLATFORM: &str = "linux64";

/// An unpacked, loaded FMU. Instances hold an [`Arc`] to it.
pub struct Fmu {
    /// The `.fmu` file.
    pub path: PathBuf,
    /// Its model description.
    pub description: ModelDescription,
    /// The bound functions.
    pub library: Library,
    /// The `resources/` directory as a `file://` URI.
    pub resource_uri: String,
    // Dropped last: the library must be unloaded before its file is removed.
    _dir: tempfile::TempDir,
}

fn zip_error(path: &Path, e: impl std::fmt::Display) -> MasterError {
    MasterError::CorruptZip {
        path: path.to_path_buf(),
        reason: e.to_string(),
    }
}

/// Reads one archive entry's text (used for `modelDescription.xml` by `inspect`).
pub fn read_model_description(path: &Path) -> Result<ModelDescription> {
    let file = std::fs::File::open(path).map_err(|e| MasterError::io(path, e))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| zip_error(path, e))?;
    let md_path = path.join("modelDescription.xml");
    let mut text = String::new();
    zip.by_name("modelDescription.xml")
        .map_err(|_| MasterError::MalformedXml {
            path: md_path.clone(),
            reason: "the archive has no modelDescription.xml".into(),
        })?
        .read_to_string(&mut text)
        .map_err(|e| zip_error(path, e))?;
    description::parse(&text, &md_path)
}

impl Fmu {
    /// Unpacks and loads the FMU at `path`.
    pub fn open(path: &Path) -> Result<Arc<Self>> {
        let file = std::fs::File::open(path).map_err(|e| MasterError::io(path, e))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| zip_error(path, e))?;
        let dir = tempfile::Builder::new()
            .prefix("arcc-fmu-")
            .tempdir()
            .map_err(|e| MasterError::io(std::env::temp_dir(), e))?;
        zip.extract(dir.path()).map_err(|e| zip_error(path, e))?;
        let md_file = dir.path().join("modelDescription.xml");
        let md_name = path.join("modelDescription.xml");
        let text = std::fs::read_to_string(&md_file).map_err(|_| MasterError::MalformedXml {
            path: md_name.clone(),
            reason: "the archive has no readable modelDescription.xml".into(),
        })?;
        let md = description::parse(&text, &md_name)?;
        let rel = format!("binaries/{PLATFORM}/{}.so", md.model_identifier);
        let so = dir.path().join(&rel);
        if !so.is_file() {
            let mut found: Vec<String> = std::fs::read_dir(dir.path().join("binaries"))
                .map(|d| {
                    d.filter_map(|e| e.ok())
                        .map(|e| e.file_name().to_string_lossy().into_owned())
                        .collect()
                })
                .unwrap_or_default();
            found.sort();
            let found = if found.is_empty() {
                " (it has no binaries/ at all)".to_string()
            } else {
                format!(" (it has binaries for: {})", found.join(", "))
            };
            return Err(MasterError::NoBinary {
                path: path.to_path_buf(),
                expected: rel,
                found,
            });
        }
        let library = Library::load(&so, path, &rel, md.can_get_and_set_fmu_state)?;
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
