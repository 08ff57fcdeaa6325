//! Copying values between [`super::Values`] and a core's structs when the field and the FMI
//! variable have the same name: [`crate::read_fields!`] builds a struct from the values,
//! [`crate::write_fields!`] writes a struct's fields to the values.

/// A field type that an FMI variable can hold (`f64` ↔ Real, `i32` ↔ Integer, `bool` ↔
/// Boolean), converted exactly as [`super::Values`] stores them.
pub trait FieldValue: Copy {
    /// The value as stored in [`super::Values`].
    fn to_value(self) -> f64;
    /// The field from its stored value.
    fn from_value(x: f64) -> Self;
}

impl FieldValue for f64 {
    #[inline(always)]
    fn to_value(self) -> f64 {
        self
    }
    #[inline(always)]
    fn from_value(x: f64) -> Self {
        x
    }
}

impl FieldValue for i32 {
    #[inline(always)]
    fn to_value(self) -> f64 {
        f64::from(self)
    }
    #[inline(always)]
    fn from_value(x: f64) -> Self {
        x as i32
    }
}

impl FieldValue for bool {
    #[inline(always)]
    fn to_value(self) -> f64 {
        if self {
            1.0
        } else {
            0.0
        }
    }
    #[inline(always)]
    fn from_value(x: f64) -> Self {
        x != 0.0
    }
}

/// Builds a struct whose every field is read from the FMI variable of the same name:
/// `read_fields!(values, Vr, VehicleInputs { thrust_axial_n, lift_n, .. })` (no `..`: every
/// field is listed, so a field added to the core without a variable fails to compile).
///
/// ```
/// arcc::fmi2_variables! {
///     mass_kg: Real, Parameter, Fixed, "kg", start Some(5.0), "Mass";
///     count: Integer, Parameter, Fixed, "", start Some(3.0), "Count";
///     on: Boolean, Parameter, Fixed, "", start Some(1.0), "Switch";
/// }
/// #[derive(Debug, PartialEq)]
/// struct P { mass_kg: f64, count: i32, on: bool }
/// let v = arcc::fmi2::Values::from_table(VARIABLES);
/// let p = arcc::read_fields!(v, Vr, P { mass_kg, count, on });
/// assert_eq!(p, P { mass_kg: 5.0, count: 3, on: true });
/// ```
///
/// Fields with no variable of their name follow a `;` with their values:
/// `read_fields!(v, Vr, FlightCondition { mach, alpha_rad; reynolds_number: re })`.
#[macro_export]
macro_rules! read_fields {
    ($values:expr, $vr:ident, $ty:ident { $($field:ident),* $(,)?
        $(; $($other:ident : $value:expr),* $(,)?)? }) => {{
        let values: &$crate::fmi2::Values = &$values;
        $ty {
            $( $field: $crate::fmi2::FieldValue::from_value(values.real($vr::$field)), )*
            $($( $other: $value, )*)?
        }
    }};
}

/// Writes the listed fields of a struct to the FMI variables of the same names:
/// `write_fields!(values, outputs, Vr, [thrust_axial_n, thrust_normal_n])` (`values` is a
/// `Values` or a `&mut Values`, named by a plain variable).
///
/// ```
/// arcc::fmi2_variables! {
///     mass_kg: Real, Output, Continuous, "kg", start None, "Mass", deps [];
///     on_ground: Boolean, Output, Discrete, "", start None, "On the ground", deps [];
/// }
/// struct Out { mass_kg: f64, on_ground: bool, other: f64 }
/// let mut v = arcc::fmi2::Values::from_table(VARIABLES);
/// let o = Out { mass_kg: 7.0, on_ground: true, other: 1.0 };
/// arcc::write_fields!(v, o, Vr, [mass_kg, on_ground]);
/// assert_eq!((v.real(Vr::mass_kg), v.boolean(Vr::on_ground)), (7.0, true));
/// ```
#[macro_export]
macro_rules! write_fields {
    ($values:expr, $src:expr, $vr:ident, [$($field:ident),* $(,)?]) => {{
        let src = &$src;
        $( $values.set_real($vr::$field, $crate::fmi2::FieldValue::to_value(src.$field)); )*
    }};
}
