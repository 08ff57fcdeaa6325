//! The SI units used across the project, with their FMI 2.0 `BaseUnit` exponents.
//!
//! One table, used to write `UnitDefinitions` in every modelDescription.xml and by the master
//! to check that connected variables agree.

/// A unit as FMI 2.0 `BaseUnit` exponents (kg, m, s, A, K, mol, cd, rad) with factor and
/// offset to SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BaseUnit {
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub exponents: [i32; 8],
    /// Factor to the SI value.
    pub factor: f64,
    /// Offset to the SI value.
    pub offset: f64,
}

/// The names of the base-unit exponents, in the order of [`BaseUnit::exponents`].
pub const EXPONENT_NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

const fn si(exponents: [i32; 8]) -> BaseUnit {
    BaseUnit {
        exponents,
        factor: 1.0,
        offset: 0.0,
    }
}

const fn scaled(exponents: [i32; 8], factor: f64) -> BaseUnit {
    BaseUnit {
        exponents,
        factor,
        offset: 0.0,
    }
}

/// Every unit symbol this project writes, with its base unit, then a few non-SI units that
/// users write in parameter files and system descriptions (read and converted, never
/// written: the FMUs are SI inside).
pub const UNITS: &[(&str, BaseUnit)] = &[
    ("s", si([0, 0, 1, 0, 0, 0, 0, 0])),
    ("m", si([0, 1, 0, 0, 0, 0, 0, 0])),
    ("m2", si([0, 2, 0, 0, 0, 0, 0, 0])),
    ("m3", si([0, 3, 0, 0, 0, 0, 0, 0])),
    ("kg", si([1, 0, 0, 0, 0, 0, 0, 0])),
    ("K", si([0, 0, 0, 0, 1, 0, 0, 0])),
    ("rad", si([0, 0, 0, 0, 0, 0, 0, 1])),
    ("rad/s", si([0, 0, -1, 0, 0, 0, 0, 1])),
    ("m/s", si([0, 1, -1, 0, 0, 0, 0, 0])),
    ("m/s2", si([0, 1, -2, 0, 0, 0, 0, 0])),
    ("N", si([1, 1, -2, 0, 0, 0, 0, 0])),
    ("N.m", si([1, 2, -2, 0, 0, 0, 0, 0])),
    ("Pa", si([1, -1, -2, 0, 0, 0, 0, 0])),
    ("kg/s", si([1, 0, -1, 0, 0, 0, 0, 0])),
    ("kg/m3", si([1, -3, 0, 0, 0, 0, 0, 0])),
    ("kg.m2", si([1, 2, 0, 0, 0, 0, 0, 0])),
    ("J/kg", si([0, 2, -2, 0, 0, 0, 0, 0])),
    ("J/(kg.K)", si([0, 2, -2, 0, -1, 0, 0, 0])),
    ("N.s/kg", si([0, 1, -1, 0, 0, 0, 0, 0])),
    ("m2/rad", si([0, 2, 0, 0, 0, 0, 0, -1])),
    ("m3/rad", si([0, 3, 0, 0, 0, 0, 0, -1])),
    ("1/s", si([0, 0, -1, 0, 0, 0, 0, 0])),
    ("1/s2", si([0, 0, -2, 0, 0, 0, 0, 0])),
    ("rad/s2", si([0, 0, -2, 0, 0, 0, 0, 1])),
    // Read only.
    ("km", scaled([0, 1, 0, 0, 0, 0, 0, 0], 1e3)),
    ("t", scaled([1, 0, 0, 0, 0, 0, 0, 0], 1e3)),
    ("g", scaled([1, 0, 0, 0, 0, 0, 0, 0], 1e-3)),
    ("min", scaled([0, 0, 1, 0, 0, 0, 0, 0], 60.0)),
    ("h", scaled([0, 0, 1, 0, 0, 0, 0, 0], 3600.0)),
    (
        "deg",
        scaled([0, 0, 0, 0, 0, 0, 0, 1], std::f64::consts::PI / 180.0),
    ),
    ("km/s", scaled([0, 1, -1, 0, 0, 0, 0, 0], 1e3)),
    ("km/h", scaled([0, 1, -1, 0, 0, 0, 0, 0], 1e3 / 3600.0)),
    ("kN", scaled([1, 1, -2, 0, 0, 0, 0, 0], 1e3)),
    ("MN", scaled([1, 1, -2, 0, 0, 0, 0, 0], 1e6)),
    ("kPa", scaled([1, -1, -2, 0, 0, 0, 0, 0], 1e3)),
    ("MPa", scaled([1, -1, -2, 0, 0, 0, 0, 0], 1e6)),
    ("bar", scaled([1, -1, -2, 0, 0, 0, 0, 0], 1e5)),
    (
        "degC",
        BaseUnit {
            exponents: [0, 0, 0, 0, 1, 0, 0, 0],
            factor: 1.0,
            offset: 273.15,
        },
    ),
];

/// The base unit of `symbol`, if this project knows it.
pub fn base_unit(symbol: &str) -> Option<BaseUnit> {
    UNITS.iter().find(|(s, _)| *s == symbol).map(|(_, u)| *u)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symbols_are_unique() {
        for (i, (a, _)) in UNITS.iter().enumerate() {
            assert!(UNITS[i + 1..].iter().all(|(b, _)| a != b), "{a} twice");
        }
    }

    #[test]
    fn newton_metre_is_kg_m2_per_s2() {
        assert_eq!(
            base_unit("N.m").unwrap().exponents,
            [1, 2, -2, 0, 0, 0, 0, 0]
        );
        assert!(base_unit("furlong").is_none());
    }
}
