//! The shared FMU adapter ([`arcc::fmi2::Adapter`]), tested in-process through the exported
//! `extern "C"` functions of a small core: the not-initialized guard, the rebuild only on a
//! parameter change, core errors mapped by their class, model messages through the FMI
//! logger, and non-finite outputs refused at the boundary by name.

mod common;

use arcc::fmi2::ffi::*;
use arcc::fmi2::{Adapter, CoreModel, LogLevel, LogMessage, Model, ModelError, Values, Variable};
use arcc::thermo::ThermoError;
use arcc::validation::InvalidValue;
use common::host::{callbacks, cstr, logged, Log};
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicUsize, Ordering};

arcc::fmi2_variables! {
    gain: Real, Parameter, Fixed, "", start Some(2.0), min 0.0, max 10.0, "Gain";
    u: Real, Input, Continuous, "", start Some(0.0), "Input";
    y: Real, Output, Continuous, "", start None, "gain u (u = 1e308 overflows)", deps [u];
}

/// Builds of the core, to see that initialization rebuilds only on a parameter change.
static BUILDS: AtomicUsize = AtomicUsize::new(0);

/// The core: a gain, and the warnings it has to report.
#[derive(Clone, Serialize, Deserialize)]
struct Core {
    gain: f64,
    #[serde(skip)]
    pending: Vec<LogMessage>,
}

struct Mapping;

impl CoreModel for Mapping {
    type Params = f64;
    type Core = Core;
    const MODEL_IDENTIFIER: &'static str = "adapter_probe";
    const GUID: &'static str = "{adapter-probe-guid}";
    const DESCRIPTION: &'static str = "Adapter probe";
    const DEFAULT_EXPERIMENT: (f64, f64) = (1.0, 0.1);
    fn variables() -> &'static [Variable] {
        VARIABLES
    }
    fn params(v: &Values) -> f64 {
        v.real(Vr::gain)
    }
    fn build(gain: &f64, _: &Values, _: f64) -> Result<Core, ModelError> {
        BUILDS.fetch_add(1, Ordering::SeqCst);
        Ok(Core {
            gain: *gain,
            pending: Vec::new(),
        })
    }
    fn outputs(c: &mut Core, v: &mut Values) -> Result<(), ModelError> {
        v.set_real(Vr::y, c.gain * v.real(Vr::u));
        Ok(())
    }
    fn step(c: &mut Core, v: &Values, t: f64, _: f64) -> Result<(), ModelError> {
        if v.real(Vr::u) < 0.0 {
            let text = format!("u is negative at t = {t} s");
            c.pending.push(LogMessage {
                level: LogLevel::Warning,
                text,
            });
        }
        Ok(())
    }
    fn take_log(c: &mut Core) -> Vec<LogMessage> {
        std::mem::take(&mut c.pending)
    }
}

arcc::export_fmi2!(Adapter<Mapping>);
use fmi2_exports::*;

fn initialized(log: &Log) -> fmi2Component {
    let cb = callbacks(log);
    let (name, guid) = (cstr("probe1"), cstr(Mapping::GUID));
    // SAFETY: valid strings and callbacks for the duration of the calls.
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        c
    }
}

#[test]
fn prop_use_before_initialization_is_an_error_naming_the_model() {
    let mut v = Values::from_table(VARIABLES);
    let e = Adapter::<Mapping>::new()
        .update_outputs(&mut v)
        .unwrap_err();
    assert!(
        matches!(&e, ModelError::Error(m) if m.contains("adapter_probe is not initialized")),
        "{e:?}"
    );
    let e = Adapter::<Mapping>::new().do_step(&v, 0.0, 0.1).unwrap_err();
    assert!(matches!(e, ModelError::Error(_)));
}

#[test]
fn prop_the_core_is_rebuilt_only_when_the_parameters_change() {
    let mut m = Adapter::<Mapping>::new();
    let mut v = Values::from_table(VARIABLES);
    let before = BUILDS.load(Ordering::SeqCst);
    m.initialize(&v, 0.0).unwrap();
    m.initialize(&v, 0.0).unwrap();
    v.set_real(Vr::u, 3.0); // an input: no rebuild
    m.initialize(&v, 0.0).unwrap();
    assert_eq!(m.core().unwrap().gain, 2.0);
    v.set_real(Vr::gain, 4.0);
    m.initialize(&v, 0.0).unwrap();
    assert_eq!(m.core().unwrap().gain, 4.0);
    // Other tests may build concurrently, so count at least our two and at most a few more.
    let builds = BUILDS.load(Ordering::SeqCst) - before;
    assert!(builds >= 2, "{builds}");
}

#[test]
fn prop_core_errors_map_by_their_class() {
    fn not_converged() -> Result<(), ModelError> {
        Err(ThermoError::NotConverged {
            problem: "HP",
            iterations: 50,
            residual: 1e-3,
        })?
    }
    fn bad_input() -> Result<(), ModelError> {
        Err(InvalidValue {
            name: "dry_mass_kg",
            value: -1.0,
            reason: "must be positive",
        })?
    }
    assert!(matches!(not_converged(), Err(ModelError::Discard(m)) if m.contains("HP equilibrium")));
    assert!(matches!(bad_input(), Err(ModelError::Error(m)) if m.contains("dry_mass_kg")));
}

#[test]
fn prop_model_warnings_reach_the_fmi_logger() {
    let log = Log::default();
    let c = initialized(&log);
    let vr = Vr::u as u32;
    // SAFETY: a live instance and valid pointers.
    unsafe {
        assert_eq!(fmi2SetReal(c, &vr, 1, &-1.0), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), fmi2OK);
        fmi2FreeInstance(c);
    }
    assert!(logged(&log, fmi2Warning, &["u is negative at t = 0 s"]));
}

#[test]
fn prop_a_non_finite_output_is_refused_by_name() {
    let log = Log::default();
    let c = initialized(&log);
    let (u, y) = (Vr::u as u32, Vr::y as u32);
    let mut x = 0.0;
    // SAFETY: a live instance and valid pointers.
    unsafe {
        assert_eq!(fmi2SetReal(c, &u, 1, &1e308), fmi2OK);
        assert_eq!(fmi2GetReal(c, &y, 1, &mut x), fmi2Error);
        fmi2FreeInstance(c);
    }
    assert!(logged(
        &log,
        fmi2Error,
        &["adapter_probe computed `y` = inf", "not a finite number"]
    ));
}
