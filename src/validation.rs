//! The one check the physics modules share for parameters and inputs: a finite value that
//! satisfies its range condition, or an error that names the variable, its value and the rule.

/// A parameter or input outside its physical range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("`{name}` = {value} is invalid: {reason}")]
pub struct InvalidValue {
    /// The variable's name (as in the FMU and the docs).
    pub name: &'static str,
    /// Its value.
    pub value: f64,
    /// The rule it breaks.
    pub reason: &'static str,
}

/// `Ok` when `value` is finite and `ok` holds, otherwise the [`InvalidValue`] naming it.
///
/// ```
/// use arcc::validation::require;
/// assert!(require("mass_kg", 5.0, 5.0 > 0.0, "must be positive").is_ok());
/// let e = require("mass_kg", f64::NAN, true, "must be positive").unwrap_err();
/// assert_eq!(e.to_string(), "`mass_kg` = NaN is invalid: must be positive");
/// ```
pub fn require(
    name: &'static str,
    value: f64,
    ok: bool,
    reason: &'static str,
) -> Result<(), InvalidValue> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(InvalidValue {
            name,
            value,
            reason,
        })
    }
}
