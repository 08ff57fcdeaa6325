//! The engine's operating phase, a value rather than a bare number (the `operating_phase`
//! output of `rocket_engine` and `arcc_engine`, docs/interfaces.md).

use serde::{Deserialize, Serialize};

/// The operating phase of the ARCC engine. Its number (`phase as i32`) is the FMU's Integer
/// output `operating_phase`.
///
/// ```
/// use arcc::engine::OperatingPhase;
/// assert_eq!(OperatingPhase::Rocket as i32, 3);
/// assert_eq!(OperatingPhase::Rocket.number(), 3);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[repr(i32)]
pub enum OperatingPhase {
    /// Low speed: the rocket plumes entrain air through the duct (ejector mode).
    Ejector = 0,
    /// Subsonic combustion in the duct behind the inlet's shock system (ramjet mode).
    Ram = 1,
    /// Supersonic combustion (scramjet mode).
    Scram = 2,
    /// The rockets alone, above the sensible atmosphere (pure-rocket mode).
    Rocket = 3,
}

impl OperatingPhase {
    /// The phase's number, as the FMU publishes it.
    pub const fn number(self) -> i32 {
        self as i32
    }
}
