//! The propellant tanks: separate LOX and LH2 tanks, or one common tank.
//!
//! An ARCC burns far more hydrogen per kilogram of oxygen than its rockets' O/F (the duct
//! burns the air's oxygen), so one propellant total cannot say when the vehicle runs dry.
//!
//! The rule for the flows (documented in `docs/interfaces.md`, "Propellant"):
//! - An engine that publishes `lox_flow_kg_s` and `lh2_flow_kg_s` has each drawn from its
//!   tank; `propellant_flow_kg_s` is then ignored (it is the same propellant counted once).
//! - An engine that publishes only `propellant_flow_kg_s` (both split flows zero) has it drawn
//!   from the two tanks in proportion to what each holds, so that they empty together.
//! - With one common tank (both tank loads zero), every flow is drawn from it.
//!
//! The propellant is exhausted when either tank is empty.

use super::params::VehicleInputs;
use serde::{Deserialize, Serialize};

/// A tank holding less than this is empty (kg): 1 g, far below any draw over a step, so that
/// the rounding of the last draw cannot leave a tank "not quite empty" for ever.
pub const EMPTY_KG: f64 = 1e-3;

/// What the tanks hold (kg).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tanks {
    /// Liquid oxygen left (kg); zero with a common tank.
    pub lox_kg: f64,
    /// Liquid hydrogen left (kg); zero with a common tank.
    pub lh2_kg: f64,
    /// Propellant of the common tank left (kg); zero with separate tanks.
    pub common_kg: f64,
    /// Separate tanks (true) or one common tank.
    pub separate: bool,
}

/// The draw on each tank (kg/s).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Draw {
    /// From the LOX tank.
    pub lox_kg_s: f64,
    /// From the LH2 tank.
    pub lh2_kg_s: f64,
    /// From the common tank.
    pub common_kg_s: f64,
}

impl Draw {
    /// The vehicle's mass rate −ṁ (kg/s, positive while propellant leaves).
    pub fn total_kg_s(&self) -> f64 {
        self.lox_kg_s + self.lh2_kg_s + self.common_kg_s
    }
}

impl Tanks {
    /// Full tanks: separate when `lox_kg + lh2_kg > 0`, else one common tank of `total_kg`.
    pub fn full(lox_kg: f64, lh2_kg: f64, total_kg: f64) -> Self {
        if lox_kg + lh2_kg > 0.0 {
            Self {
                lox_kg,
                lh2_kg,
                common_kg: 0.0,
                separate: true,
            }
        } else {
            Self {
                lox_kg: 0.0,
                lh2_kg: 0.0,
                common_kg: total_kg,
                separate: false,
            }
        }
    }

    /// All the propellant left (kg).
    pub fn total_kg(&self) -> f64 {
        self.lox_kg + self.lh2_kg + self.common_kg
    }

    /// True when either tank (or the common one) is empty.
    pub fn exhausted(&self) -> bool {
        if self.separate {
            self.lox_kg < EMPTY_KG || self.lh2_kg < EMPTY_KG
        } else {
            self.common_kg < EMPTY_KG
        }
    }

    /// The draw of the inputs `u` on the tanks (the rule in the module's documentation);
    /// nothing once the propellant is exhausted.
    pub fn draw(&self, u: &VehicleInputs) -> Draw {
        if self.exhausted() {
            return Draw::default();
        }
        let split = u.lox_flow_kg_s + u.lh2_flow_kg_s;
        if !self.separate {
            let total = if split > 0.0 {
                split
            } else {
                u.propellant_flow_kg_s
            };
            return Draw {
                common_kg_s: total,
                ..Draw::default()
            };
        }
        if split > 0.0 {
            Draw {
                lox_kg_s: u.lox_flow_kg_s,
                lh2_kg_s: u.lh2_flow_kg_s,
                common_kg_s: 0.0,
            }
        } else {
            let share = self.lox_kg / (self.lox_kg + self.lh2_kg);
            Draw {
                lox_kg_s: u.propellant_flow_kg_s * share,
                lh2_kg_s: u.propellant_flow_kg_s * (1.0 - share),
                common_kg_s: 0.0,
            }
        }
    }

    /// Draws `d` for `dt_s`, no tank below empty.
    pub fn advance(&mut self, d: &Draw, dt_s: f64) {
        self.lox_kg = (self.lox_kg - d.lox_kg_s * dt_s).max(0.0);
        self.lh2_kg = (self.lh2_kg - d.lh2_kg_s * dt_s).max(0.0);
        self.common_kg = (self.common_kg - d.common_kg_s * dt_s).max(0.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flows(lox: f64, lh2: f64, total: f64) -> VehicleInputs {
        VehicleInputs {
            lox_flow_kg_s: lox,
            lh2_flow_kg_s: lh2,
            propellant_flow_kg_s: total,
            ..VehicleInputs::default()
        }
    }

    #[test]
    fn split_flows_draw_their_own_tanks_and_the_total_is_not_counted_twice() {
        let mut t = Tanks::full(600.0, 100.0, 700.0);
        let d = t.draw(&flows(6.0, 3.0, 9.0));
        assert_eq!((d.lox_kg_s, d.lh2_kg_s, d.total_kg_s()), (6.0, 3.0, 9.0));
        t.advance(&d, 10.0);
        assert_eq!((t.lox_kg, t.lh2_kg), (540.0, 70.0));
    }

    #[test]
    fn a_total_flow_alone_empties_both_tanks_together() {
        let mut t = Tanks::full(600.0, 100.0, 700.0);
        for _ in 0..69 {
            let d = t.draw(&flows(0.0, 0.0, 10.0));
            t.advance(&d, 1.0);
        }
        assert!((t.lox_kg / t.lh2_kg - 6.0).abs() < 1e-12, "{t:?}");
        assert!(!t.exhausted());
        t.advance(&t.draw(&flows(0.0, 0.0, 10.0)), 1.0);
        assert!(t.exhausted() && t.total_kg() < 1e-9, "{t:?}");
    }

    #[test]
    fn either_empty_tank_exhausts_the_propellant() {
        let mut t = Tanks::full(600.0, 10.0, 610.0);
        t.advance(&t.draw(&flows(1.0, 5.0, 0.0)), 2.0);
        assert!(t.exhausted());
        assert_eq!(t.lox_kg, 598.0);
        assert_eq!(t.draw(&flows(1.0, 5.0, 0.0)), Draw::default());
    }

    #[test]
    fn a_common_tank_takes_every_flow() {
        let t = Tanks::full(0.0, 0.0, 500.0);
        assert!(!t.separate);
        assert_eq!(t.draw(&flows(2.0, 1.0, 3.0)).common_kg_s, 3.0);
        assert_eq!(t.draw(&flows(0.0, 0.0, 4.0)).common_kg_s, 4.0);
    }
}
