//! Declarations of an FMU's variables: the one table that the export layer, the
//! `modelDescription.xml` and the documentation are all derived from.

use serde::{Deserialize, Serialize};

/// The base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    /// `Real` (f64).
    Real,
    /// `Integer` (i32).
    Integer,
    /// `Boolean`.
    Boolean,
}

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// A parameter, set before initialization ends.
    Parameter,
    /// An input, set by the master before each step.
    Input,
    /// An output.
    Output,
    /// A local variable, exposed for inspection.
    Local,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialization.
    Fixed,
    /// Tunable parameter.
    Tunable,
    /// Changes only at communication points.
    Discrete,
    /// Real-valued, changes continuously.
    Continuous,
}

/// One variable of an FMU. Its value reference is its position in the table.
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    /// The FMI name, with its unit suffix (`thrust_axial_n`).
    pub name: &'static str,
    /// Base type.
    pub var_type: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// The SI unit symbol in FMI notation (`m/s`, `N.m`), empty for dimensionless.
    pub unit: &'static str,
    /// The start value (inputs and parameters), as an f64 (integers and booleans are exact).
    pub start: Option<f64>,
    /// Inclusive minimum, if any.
    pub min: Option<f64>,
    /// Inclusive maximum, if any.
    pub max: Option<f64>,
    /// What the variable means.
    pub description: &'static str,
    /// For outputs: the inputs it depends on directly within a step (None: all of them).
    pub depends_on: Option<&'static [&'static str]>,
}

impl Variable {
    /// The FMI 2.0 `initial` attribute implied by causality (exact for parameters and
    /// inputs, calculated for outputs and locals).
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality {
            Causality::Parameter => Some("exact"),
            Causality::Input => None,
            Causality::Output | Causality::Local => Some("calculated"),
        }
    }

    /// True when the variable may be set in the given phase of the instance.
    pub fn settable(&self, phase: SetPhase) -> bool {
        match (self.causality, phase) {
            (Causality::Input, _) => true,
            (Causality::Parameter, SetPhase::Instantiated | SetPhase::Initialization) => true,
            (Causality::Parameter, SetPhase::Stepping) => self.variability == Variability::Tunable,
            _ => false,
        }
    }
}

/// The phases in which `fmi2Set*` may be called, for the per-variable check.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetPhase {
    /// After instantiate, before initialization.
    Instantiated,
    /// Initialization mode.
    Initialization,
    /// Step complete.
    Stepping,
}

/// The values of all variables of one instance, indexed by value reference.
///
/// Integers and booleans are stored as f64 (exact for every i32), which keeps get/set a bounds
/// check and one load.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Values {
    data: Vec<f64>,
}

impl Values {
    /// The start values of a variable table (0 where no start is given).
    pub fn from_table(table: &[Variable]) -> Self {
        Self {
            data: table.iter().map(|v| v.start.unwrap_or(0.0)).collect(),
        }
    }

    /// The value of `vr` as a real.
    #[inline]
    pub fn real(&self, vr: impl Into<usize>) -> f64 {
        self.data[vr.into()]
    }

    /// The value of `vr` as an integer.
    #[inline]
    pub fn integer(&self, vr: impl Into<usize>) -> i32 {
        self.data[vr.into()] as i32
    }

    /// The value of `vr` as a boolean.
    #[inline]
    pub fn boolean(&self, vr: impl Into<usize>) -> bool {
        self.data[vr.into()] != 0.0
    }

    /// Sets a real value.
    #[inline]
    pub fn set_real(&mut self, vr: impl Into<usize>, value: f64) {
        self.data[vr.into()] = value;
    }

    /// Sets an integer value.
    #[inline]
    pub fn set_integer(&mut self, vr: impl Into<usize>, value: i32) {
        self.data[vr.into()] = f64::from(value);
    }

    /// Sets a boolean value.
    #[inline]
    pub fn set_boolean(&mut self, vr: impl Into<usize>, value: bool) {
        self.data[vr.into()] = if value { 1.0 } else { 0.0 };
    }

    /// All values, indexed by value reference.
    #[inline]
    pub fn as_slice(&self) -> &[f64] {
        &self.data
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.data.len()
    }

    /// True when there are no variables.
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }
}

/// Declares an FMU's variable table and an enum `Vr` of value references named like the
/// variables, so that code, XML and docs share one name per concept.
///
/// ```
/// arcc::fmi2_variables! {
///     /// Mass of the vehicle.
///     mass_kg: Real, Output, Continuous, "kg", start None, "Vehicle mass", deps [];
///     /// A parameter with bounds.
///     gain: Real, Parameter, Fixed, "", start Some(2.0), min 0.0, max 10.0, "A gain";
/// }
/// assert_eq!(VARIABLES[Vr::gain as usize].name, "gain");
/// ```
#[macro_export]
macro_rules! fmi2_variables {
    ($( $(#[$m:meta])* $name:ident : $ty:ident, $caus:ident, $var:ident, $unit:literal,
        start $start:expr $(, min $min:expr)? $(, max $max:expr)?, $desc:literal
        $(, deps [$($dep:ident),*])? ; )*) => {
        /// Value references, one per variable, in table order.
        #[allow(non_camel_case_types, missing_docs)]
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        #[repr(u32)]
        pub enum Vr { $( $(#[$m])* $name, )* }

        impl From<Vr> for usize {
            #[inline]
            fn from(v: Vr) -> usize { v as usize }
        }

        /// The variable table; the value reference of each entry is its index.
        pub static VARIABLES: &[$crate::fmi2::Variable] = &[ $(
            $crate::fmi2::Variable {
                name: stringify!($name),
                var_type: $crate::fmi2::VarType::$ty,
                causality: $crate::fmi2::Causality::$caus,
                variability: $crate::fmi2::Variability::$var,
                unit: $unit,
                start: $start,
                min: $crate::fmi2_variables!(@opt $($min)?),
                max: $crate::fmi2_variables!(@opt $($max)?),
                description: $desc,
                depends_on: $crate::fmi2_variables!(@deps $([$(stringify!($dep)),*])?),
            },
        )* ];
    };
    (@opt) => { None };
    (@opt $v:expr) => { Some($v) };
    (@deps) => { None };
    (@deps [$($d:expr),*]) => { Some(&[$($d),*]) };
}
