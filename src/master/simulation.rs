//! Running a system: initialization, Gauss-Seidel or Jacobi macro steps, propagation through
//! feedthrough and loops at every communication point, rollback on fmi2Discard, and stop
//! conditions. Variable steps live in [`super::control`]; the Jacobi sweep and its
//! choice of threads in `jacobi`.

mod jacobi;

use super::error::{MasterError, Result};
use super::graph::{self, Block, Plan};
use super::instance::{Instance, Outcome};
use super::loops::{LoopSettings, LoopSolve};
pub use super::options::{Algorithm, Options};
use super::ports::Ports;
use super::results::Summary;
use super::ssp::Value;
use super::stop::StopCondition;
use super::system::{VarRef, Wiring};
use crate::fmi2::ffi::{fmi2FMUstate, fmi2Warning};
use jacobi::AutoThreads;
use std::time::{Duration, Instant};

/// What one step attempt did.
pub(crate) enum Attempt {
    /// Every FMU completed the step.
    Done,
    /// This component returned fmi2Discard; the flag says whether every other component
    /// completed the step.
    Discarded(usize, bool),
}

/// A system being simulated.
pub struct Simulation<'w> {
    pub(crate) w: &'w Wiring,
    pub(crate) inst: Vec<Instance>,
    pub(crate) ports: Ports,
    pub(crate) plan: std::sync::Arc<Plan>,
    pub(crate) algorithm: Algorithm,
    parallel: bool,
    auto_threads: Option<AutoThreads>,
    loops: LoopSettings,
    states: Vec<fmi2FMUstate>,
    pub(crate) saved: Vec<f64>,
    pub(crate) can_rollback: bool,
    record: Vec<usize>,
    /// Names of the recorded columns.
    pub record_names: Vec<String>,
    /// The recorded String variables: column, component, value reference.
    text_columns: Vec<(usize, usize, u32)>,
    stops: Vec<(StopCondition, usize)>,
    fmu_time: Option<Vec<Duration>>,
    pub(crate) summary: Summary,
    pub(crate) row: Vec<f64>,
    initialized: bool,
    /// The tolerance for `fmi2SetupExperiment` that applies to every FMU, if one was given.
    fmu_tolerance: Option<f64>,
    /// Inputs driven from a file.
    input: Option<super::input::InputFile>,
    pub(crate) finite: super::finite::FiniteCheck,
}

impl<'w> Simulation<'w> {
    /// Instantiates every component of `w`.
    pub fn new(w: &'w Wiring, opts: &Options) -> Result<Self> {
        let mut inst = Vec::new();
        for c in &w.components {
            inst.push(Instance::new(c.fmu.clone(), &c.name, fmi2Warning)?);
        }
        let record: Vec<VarRef> = if opts.record.is_empty() {
            w.outputs()
        } else {
            opts.record
                .iter()
                .map(|n| {
                    w.lookup(n).ok_or_else(|| {
                        MasterError::Setting(format!("no variable `{n}` to record in the system"))
                    })
                })
                .collect::<Result<_>>()?
        };
        let stops = opts
            .stop_when
            .iter()
            .map(|s| StopCondition::parse(w, s))
            .collect::<Result<Vec<_>>>()?;
        let read: Vec<VarRef> = record
            .iter()
            .copied()
            .chain(stops.iter().map(|s| s.var))
            .collect();
        let ports = Ports::new(w, &read);
        let algorithm = opts
            .algorithm
            .or(w
                .ssp
                .settings
                .algorithm
                .as_deref()
                .map(str::parse)
                .transpose()?)
            .unwrap_or(Algorithm::GaussSeidel);
        let can_rollback = opts.rollback && inst.iter().all(Instance::can_save_state);
        let n = inst.len();
        Ok(Self {
            w,
            plan: std::sync::Arc::new(graph::plan(w)),
            algorithm,
            parallel: opts.parallel,
            auto_threads: (opts.parallel_auto && algorithm.is_jacobi()).then(AutoThreads::default),
            loops: opts.loops,
            states: vec![std::ptr::null_mut(); n],
            saved: ports.values.clone(),
            can_rollback,
            record_names: record.iter().map(|&r| w.name(r)).collect(),
            text_columns: record
                .iter()
                .enumerate()
                .filter(|(_, r)| w.variable(**r).kind == super::description::VarKind::String)
                .map(|(k, r)| (k, r.comp, w.variable(*r).vr))
                .collect(),
            record: record.iter().map(|r| ports.slot_of[r]).collect(),
            stops: stops
                .into_iter()
                .map(|s| {
                    let k = ports.slot_of[&s.var];
                    (s, k)
                })
                .collect(),
            row: vec![0.0; record.len()],
            finite: super::finite::FiniteCheck::new(w, &ports, opts.strict),
            ports,
            inst,
            fmu_time: opts.profile.then(|| vec![Duration::ZERO; n]),
            summary: Summary::default(),
            initialized: false,
            fmu_tolerance: opts.fmu_tolerance.or(w.ssp.settings.tolerance),
            input: opts
                .input
                .as_deref()
                .map(|p| super::input::InputFile::read(p, w))
                .transpose()?,
        })
    }

    /// Runs `f` on component `c`, adding its wall time to the profile when profiling. One
    /// call site for `f`, so that the step's closure is inlined into the loop.
    #[inline(always)]
    fn timed<T>(
        &mut self,
        c: usize,
        f: impl FnOnce(&mut Ports, &mut Instance) -> Result<T>,
    ) -> Result<T> {
        let t0 = self.fmu_time.is_some().then(Instant::now);
        let r = f(&mut self.ports, &mut self.inst[c]);
        if let (Some(t0), Some(acc)) = (t0, &mut self.fmu_time) {
            acc[c] += t0.elapsed();
        }
        r
    }

    fn apply(inst: &mut Instance, w: &Wiring, r: VarRef, v: &Value) -> Result<()> {
        let vr = [w.variable(r).vr];
        match v {
            Value::Real(x) => inst.set_real(&vr, &[*x]),
            Value::Integer(i) => inst.set_integer(&vr, &[*i as i32]),
            Value::Boolean(b) => inst.set_boolean(&vr, &[*b as i32]),
            Value::String(s) => inst.set_string(vr[0], s),
        }
    }

    /// Initialization: setup, parameters, initialization mode, propagation in dependency
    /// order (loops solved), exit, and propagation again.
    pub fn initialize(&mut self, t0_s: f64, stop_s: Option<f64>) -> Result<()> {
        for i in &mut self.inst {
            i.time_s = t0_s;
            let tolerance = self
                .fmu_tolerance
                .or(i.fmu.description.default_experiment.tolerance);
            i.setup_experiment(tolerance, t0_s, stop_s)?;
        }
        for (r, v) in &self.w.parameters {
            Self::apply(&mut self.inst[r.comp], self.w, *r, v)?;
        }
        for i in &mut self.inst {
            i.enter_initialization_mode()?;
        }
        self.initialized = true;
        if let Some(input) = &self.input {
            input.apply(&mut self.inst, t0_s)?;
        }
        for k in 0..self.inst.len() {
            let c = self.plan.gauss_seidel[k];
            self.timed(c, |p, i| p.get_outputs(c, i))?;
        }
        for k in 0..self.inst.len() {
            let c = self.plan.gauss_seidel[k];
            self.timed(c, |p, i| {
                p.set_inputs(c, i)?;
                p.get_outputs(c, i)
            })?;
        }
        self.propagate(t0_s)?;
        for i in &mut self.inst {
            i.exit_initialization_mode()?;
        }
        for c in 0..self.inst.len() {
            self.timed(c, |p, i| p.get_outputs(c, i))?;
        }
        self.propagate(t0_s)
    }

    /// Brings every feedthrough output and loop to consistency at time `t_s`.
    pub(crate) fn propagate(&mut self, t_s: f64) -> Result<()> {
        self.propagate_blocks(t_s, false)
    }

    /// Propagation over the full plan, or over what a Gauss-Seidel sweep left stale.
    fn propagate_blocks(&mut self, t_s: f64, after_gs: bool) -> Result<()> {
        let nothing_to_do = if after_gs {
            self.plan.propagation_after_gs.is_empty()
        } else {
            self.plan.propagation.is_empty()
        };
        if nothing_to_do {
            // The common case of a chain: no reference-count traffic on the plan per step.
            return Ok(());
        }
        let plan = self.plan.clone();
        let blocks = if after_gs {
            &plan.propagation_after_gs
        } else {
            &plan.propagation
        };
        for block in blocks {
            match block {
                Block::Update(c) => {
                    let c = *c;
                    self.timed(c, |p, i| {
                        p.set_inputs(c, i)?;
                        p.get_outputs(c, i)
                    })?;
                }
                Block::Loop {
                    components,
                    links,
                    names,
                } => {
                    let solve = LoopSolve {
                        w: self.w,
                        comps: components,
                        links,
                        names,
                    };
                    let n = solve.solve(&mut self.ports, &mut self.inst, &self.loops, t_s)?;
                    self.summary.loop_evaluations += n as u64;
                }
            }
        }
        Ok(())
    }

    /// One macro step attempt from `t_s` over `h_s`, propagation included.
    pub(crate) fn attempt(&mut self, t_s: f64, h_s: f64) -> Result<Attempt> {
        let n = self.inst.len();
        if let Some(input) = &self.input {
            input.apply(&mut self.inst, t_s)?;
        }
        match self.algorithm {
            Algorithm::GaussSeidel => {
                for k in 0..n {
                    let c = self.plan.gauss_seidel[k];
                    let out = self.timed(c, |p, i| {
                        p.set_inputs(c, i)?;
                        let o = i.do_step(t_s, h_s)?;
                        if o == Outcome::Ok {
                            p.get_outputs(c, i)?;
                        }
                        Ok(o)
                    })?;
                    if out == Outcome::Discard {
                        return Ok(Attempt::Discarded(c, k + 1 == n));
                    }
                }
            }
            Algorithm::Jacobi | Algorithm::PlainJacobi => {
                if let Some(d) = self.jacobi(t_s, h_s)? {
                    return Ok(d);
                }
            }
        }
        if self.algorithm != Algorithm::PlainJacobi {
            self.propagate_blocks(t_s + h_s, self.algorithm == Algorithm::GaussSeidel)?;
        }
        Ok(Attempt::Done)
    }

    /// Saves every FMU state and the slots.
    pub(crate) fn save(&mut self) -> Result<()> {
        for (i, s) in self.inst.iter_mut().zip(&mut self.states) {
            i.save_state(s)?;
        }
        self.saved.copy_from_slice(&self.ports.values);
        Ok(())
    }

    /// Restores what [`Self::save`] saved.
    pub(crate) fn restore(&mut self) -> Result<()> {
        for (i, s) in self.inst.iter_mut().zip(&self.states) {
            i.restore_state(*s)?;
        }
        self.ports.values.copy_from_slice(&self.saved);
        Ok(())
    }

    /// Restores the FMU states only, keeping the slots (the newest outputs) for a repeat of
    /// the step with end-of-step inputs.
    pub(crate) fn restore_fmus(&mut self) -> Result<()> {
        for (i, s) in self.inst.iter_mut().zip(&self.states) {
            i.restore_state(*s)?;
        }
        Ok(())
    }

    /// What every linked input would be from the current outputs.
    pub(crate) fn link_targets(&self, out: &mut Vec<f64>) {
        out.clear();
        out.extend((0..self.w.links.len()).map(|k| self.ports.link_target_value(self.w, k)));
    }

    /// The names of the linked inputs, for messages.
    pub(crate) fn link_names(&self) -> String {
        let names: Vec<String> = self.w.links.iter().map(|l| self.w.name(l.to)).collect();
        names.join(", ")
    }

    /// The current recorded values.
    pub(crate) fn fill_row(&mut self) -> &[f64] {
        for (r, &s) in self.row.iter_mut().zip(&self.record) {
            *r = self.ports.values[s];
        }
        for &(k, _, _) in &self.text_columns {
            self.row[k] = f64::NAN;
        }
        &self.row
    }

    /// Writes the row at `t_s` to `sink`, with the recorded String variables read now.
    pub(crate) fn write_row(
        &mut self,
        sink: &mut dyn super::results::RowSink,
        t_s: f64,
    ) -> Result<()> {
        if self.text_columns.is_empty() {
            return sink.row(t_s, self.fill_row());
        }
        let mut texts = Vec::with_capacity(self.text_columns.len());
        for &(k, comp, vr) in &self.text_columns {
            texts.push((k, self.inst[comp].get_string(vr)?));
        }
        self.fill_row();
        sink.row_with_text(t_s, &self.row, &texts)
    }

    /// The first stop condition that holds, if any.
    pub(crate) fn stop_reached(&self) -> Option<String> {
        self.stops
            .iter()
            .find(|(c, s)| c.holds(self.ports.values[*s]))
            .map(|(c, _)| format!("stop condition `{}` holds", c.text))
    }

    /// The value of `component.variable` if the master reads it.
    pub fn value(&self, name: &str) -> Option<f64> {
        let r = self.w.lookup(name)?;
        self.ports.slot_of.get(&r).map(|&s| self.ports.values[s])
    }

    /// Time spent in each FMU, when profiling.
    pub(crate) fn fmu_times(&self) -> Vec<(String, f64)> {
        match &self.fmu_time {
            None => Vec::new(),
            Some(t) => self
                .inst
                .iter()
                .zip(t)
                .map(|(i, d)| (i.name.clone(), d.as_secs_f64()))
                .collect(),
        }
    }
}

impl Drop for Simulation<'_> {
    fn drop(&mut self) {
        for (i, s) in self.inst.iter_mut().zip(&mut self.states) {
            i.free_state(s);
            if self.initialized && !i.errored && !i.fatal {
                let _ = i.terminate();
            }
        }
    }
}
