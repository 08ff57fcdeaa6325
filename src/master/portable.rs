//! Where a system file relies on this master's leniency, so that another SSP master
//! (libcosim, fmpy's SSP runner) would run it differently or not at all (`arcc check
//! --strict`, and the examples' test):
//!
//! - connectors not declared, or declared otherwise than the FMU says ([`super::connectors`]);
//! - a parameter bound on a system, with a `prefix` or through a parameter mapping (libcosim
//!   reads only component-level bindings, and neither prefix nor mapping);
//! - a component with more than one parameter set (libcosim applies only the first);
//! - a parameter given in another unit than its variable's (libcosim and fmpy set the number
//!   as it is, without conversion).

use super::connectors;
use super::error::Result;
use super::fmu;
use super::ssp;
use std::path::Path;

/// The leniencies the system at `path` relies on, one line each, naming the component, the
/// variable and the reason. Empty for a portable file. No FMU code runs.
pub fn problems(path: &Path) -> Result<Vec<String>> {
    let system = ssp::read(path)?;
    let want = connectors::expected(&system)?;
    let mut out = connectors::differences(&system, &want);
    for c in &system.components {
        let params: Vec<&ssp::Parameter> = system
            .parameters
            .iter()
            .filter(|p| p.component == c.name)
            .collect();
        let mut origins: Vec<&Path> = params.iter().map(|p| p.origin.as_path()).collect();
        origins.dedup();
        if origins.len() > 1 {
            out.push(format!(
                "{}: {} parameter sets ({}); libcosim applies only the first",
                c.name,
                origins.len(),
                origins
                    .iter()
                    .map(|o| o.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        let md = fmu::read_model_description(&c.source)?;
        for p in params {
            let full = format!("{}.{}", p.component, p.variable);
            let origin = p.origin.display();
            if let Some(why) = p.leniency {
                out.push(format!("{origin}: {full}: {why}"));
            }
            let var_unit = md.variable(&p.variable).and_then(|(_, v)| v.unit.clone());
            if let Some(given) = &p.unit {
                if var_unit.as_deref() != Some(given.as_str()) {
                    out.push(format!(
                        "{origin}: {full}: given in {given}, the variable is in {}; other masters set the number without conversion",
                        var_unit.as_deref().unwrap_or("no unit")
                    ));
                }
            }
        }
    }
    Ok(out)
}
