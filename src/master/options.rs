//! How to run a system: the coupling algorithm and the run options.

use super::error::{MasterError, Result};
use super::loops::LoopSettings;

/// The coupling algorithm.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Algorithm {
    /// Components step one after the other, each with the newest outputs of those before it.
    GaussSeidel,
    /// Every component steps from the same communication point; then the feedthrough
    /// outputs are brought up to date at the new point (propagation), so each FMU's inputs
    /// are consistent with the outputs they depend on.
    Jacobi,
    /// Plain Jacobi, as libcosim steps: every component steps from the same communication
    /// point with the outputs read at the end of the previous step, and nothing is
    /// re-evaluated in between (a feedthrough output lags its inputs by one step).
    PlainJacobi,
}

impl Algorithm {
    /// Whether the components step from the same point (and may step on threads).
    pub fn is_jacobi(self) -> bool {
        matches!(self, Self::Jacobi | Self::PlainJacobi)
    }
}

impl std::str::FromStr for Algorithm {
    type Err = MasterError;
    fn from_str(s: &str) -> Result<Self> {
        match s.to_ascii_lowercase().replace('_', "-").as_str() {
            "gauss-seidel" | "gs" => Ok(Self::GaussSeidel),
            "jacobi" => Ok(Self::Jacobi),
            "plain-jacobi" | "jacobi-plain" => Ok(Self::PlainJacobi),
            _ => Err(MasterError::Setting(format!(
                "unknown algorithm `{s}` (gauss-seidel, jacobi or plain-jacobi)"
            ))),
        }
    }
}

/// How to run a system; `None` fields come from the system file, then the FMUs' defaults.
#[derive(Clone, Debug)]
pub struct Options {
    /// Start time (s).
    pub start_time_s: Option<f64>,
    /// Stop time (s).
    pub stop_time_s: Option<f64>,
    /// Macro step (s); the initial step with variable steps.
    pub step_s: Option<f64>,
    /// Coupling.
    pub algorithm: Option<Algorithm>,
    /// Jacobi: step the FMUs on parallel threads.
    pub parallel: bool,
    /// Jacobi: time the first steps' FMU calls with and without threads, in alternation, and
    /// keep the faster for the rest of the run (the results are the same either way).
    pub parallel_auto: bool,
    /// Error-controlled variable steps with this tolerance.
    pub tolerance: Option<f64>,
    /// The relative tolerance passed to every FMU's `fmi2SetupExperiment` (for FMUs with an
    /// internal solver). `None`: the system annotation's `tolerance`, then each FMU's own
    /// `DefaultExperiment tolerance`, as fmpy does; an FMU that declares none gets none.
    pub fmu_tolerance: Option<f64>,
    /// Variable steps: estimate the error by step doubling (one step against two half
    /// steps) instead of the change of the connected inputs.
    pub step_doubling: bool,
    /// Smallest step (s) for variable steps and Discard retries.
    pub min_step_s: Option<f64>,
    /// Largest variable step (s).
    pub max_step_s: Option<f64>,
    /// Variables to record (`component.variable`); empty: every output.
    pub record: Vec<String>,
    /// Stop conditions (`comp.var` or `comp.var < x`).
    pub stop_when: Vec<String>,
    /// Save FMU states before each step, so that a Discard can be retried.
    pub rollback: bool,
    /// Measure the time spent in each FMU.
    pub profile: bool,
    /// Show a progress bar on stderr for runs longer than a second.
    pub progress: bool,
    /// Algebraic-loop solver settings.
    pub loops: LoopSettings,
    /// How many times a step may be halved after fmi2Discard.
    pub max_halvings: u32,
    /// Fixed steps: repeat each macro step from the restored FMU states with the inputs of
    /// its end, up to this many times, until the inputs agree (implicit coupling). 0: off.
    pub coupling_iterations: usize,
    /// Agreement of the coupling iteration, relative.
    pub coupling_tolerance: f64,
    /// A non-finite output returned with fmi2OK ends the run (otherwise: a warning).
    pub strict: bool,
    /// A CSV file that drives inputs over time (`super::input`).
    pub input: Option<std::path::PathBuf>,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            start_time_s: None,
            stop_time_s: None,
            step_s: None,
            algorithm: None,
            parallel: false,
            parallel_auto: false,
            tolerance: None,
            fmu_tolerance: None,
            step_doubling: false,
            min_step_s: None,
            max_step_s: None,
            record: Vec::new(),
            stop_when: Vec::new(),
            rollback: true,
            profile: false,
            progress: false,
            loops: LoopSettings::default(),
            max_halvings: 12,
            coupling_iterations: 0,
            coupling_tolerance: 1e-12,
            strict: false,
            input: None,
        }
    }
}
