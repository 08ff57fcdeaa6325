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

/// Checks one field of a parameter or input struct with [`require`], naming it through
/// `stringify!`, so that the name in the message is the field's (and the FMU variable's) name:
/// `rule!(p.dry_mass_kg, p.dry_mass_kg > 0.0, "must be positive")` returns early with the
/// [`InvalidValue`] (converted by `?`) when the condition fails or the value is not finite.
///
/// ```
/// # fn check(p: &Probe) -> Result<(), arcc::validation::InvalidValue> {
/// arcc::rule!(p.mass_kg, p.mass_kg > 0.0, "must be positive");
/// # Ok(()) }
/// # struct Probe { mass_kg: f64 }
/// let e = check(&Probe { mass_kg: -1.0 }).unwrap_err();
/// assert_eq!(e.to_string(), "`mass_kg` = -1 is invalid: must be positive");
/// ```
#[macro_export]
macro_rules! rule {
    ($s:ident . $field:ident, $ok:expr, $reason:expr) => {
        $crate::validation::require(stringify!($field), f64::from($s.$field), $ok, $reason)?
    };
}

/// What a failed core call means for the step that asked for it, without knowing FMI: the
/// export layer maps it once (`impl From<E: ErrorClass> for fmi2::ModelError`), so that a
/// solver that did not converge becomes fmi2Discard (the master may retry a smaller step) and
/// bad input becomes fmi2Error (the message names the variable).
pub trait ErrorClass: std::error::Error {
    /// True when the same call with a smaller step may succeed (a solver that did not
    /// converge); false when the input is wrong and no step size will help.
    fn may_succeed_with_smaller_step(&self) -> bool;
}

impl ErrorClass for InvalidValue {
    /// Bad input: no step size helps.
    fn may_succeed_with_smaller_step(&self) -> bool {
        false
    }
}
