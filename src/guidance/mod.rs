//! Guidance and attitude control from the runway to orbit: a sequence of flight phases, each
//! with an explicit entry condition and a steering law, and a pitch controller that turns the
//! pitch command into elevon and reaction-control commands.
//!
//! Commands are computed in [`Guidance::step`] from the inputs at the start of a step and
//! held over the next one (no direct feedthrough). The phase laws are in [`phases`],
//! the atmospheric laws in [`laws`], the exoatmospheric steering in [`steering`] and
//! [`conic`], the controller in [`attitude`]. See docs/guidance.md.

pub mod attitude;
pub mod conic;
pub mod floor;
pub mod io;
pub mod laws;
pub mod params;
pub mod phases;
pub mod steering;
pub mod validate;

pub use io::{GuidanceInputs, GuidanceOutputs, Phase};
pub use params::{GuidanceError, GuidanceParams};

use attitude::PitchController;
use serde::{Deserialize, Serialize};
use steering::SteeringSolution;

/// The guidance: parameters, phase, estimates and the commands now held.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Guidance {
    /// Parameters (checked at construction).
    pub params: GuidanceParams,
    /// The phase now.
    pub phase: Phase,
    /// The commands held over the current step.
    pub outputs: GuidanceOutputs,
    /// The pitch loop's memory.
    pub pitch_loop: PitchController,
    /// The last steering solution of the rocket ascent.
    pub steering: Option<SteeringSolution>,
    /// Full-throttle thrust estimate, thrust over throttle (N); 0 while unknown.
    pub full_thrust_n: f64,
    /// Exhaust speed estimate Isp g₀ (m/s); 0 while unknown.
    pub exhaust_speed_m_s: f64,
    /// Filtered rate of change of the Earth-relative speed (m/s²).
    pub speed_rate_m_s2: f64,
    /// Speed at the last step (m/s); negative before the first step.
    pub last_speed_m_s: f64,
    /// Integral of the relative dynamic-pressure error in the constant-q phase (s).
    pub q_error_integral_s: f64,
    /// The engine's air flow has exceeded the transition threshold once.
    pub air_flow_seen: bool,
    /// Time the current phase was entered (s).
    pub phase_entry_time_s: f64,
    /// The pitch held during the terminal part of the ascent burn (rad).
    pub frozen_pitch_rad: Option<f64>,
    /// The branch of the target conic the insertion burn aims for, fixed at its start.
    pub insertion_ascending: Option<bool>,
    /// The step count so far.
    pub steps: u64,
    /// The thrust command of the last step, 0–1, before `airbreathing_rocket_throttle`: what
    /// the thrust is a fraction of (the full-thrust estimate divides by it).
    #[serde(default = "one")]
    pub thrust_command: f64,
}

fn one() -> f64 {
    1.0
}

impl Guidance {
    /// A guidance at the runway start, after checking the parameters and the target.
    pub fn new(params: GuidanceParams) -> Result<Self, GuidanceError> {
        params.validate()?;
        Ok(Self {
            params,
            phase: Phase::TakeoffRoll,
            outputs: GuidanceOutputs {
                throttle: 1.0,
                mixture_ratio: params.design_mixture_ratio,
                elevon_rad: 0.0,
                control_moment_nm: 0.0,
                pitch_command_rad: 0.0,
                phase: Phase::TakeoffRoll,
                mission_complete: false,
                duct_equivalence_ratio: params.airbreathing_equivalence_ratio,
            },
            pitch_loop: PitchController::default(),
            steering: None,
            full_thrust_n: 0.0,
            exhaust_speed_m_s: 0.0,
            speed_rate_m_s2: 0.0,
            last_speed_m_s: -1.0,
            q_error_integral_s: 0.0,
            air_flow_seen: false,
            phase_entry_time_s: 0.0,
            frozen_pitch_rad: None,
            insertion_ascending: None,
            steps: 0,
            thrust_command: 1.0,
        })
    }

    /// One guidance step: reads the inputs at `time_s`, moves through the phases, and sets the
    /// commands held over the next step of `step_s`.
    pub fn step(
        &mut self,
        inp: &GuidanceInputs,
        time_s: f64,
        step_s: f64,
    ) -> Result<GuidanceOutputs, GuidanceError> {
        inp.validate()?;
        if !(step_s > 0.0 && step_s.is_finite()) {
            return Err(GuidanceError::Input {
                name: "step_s",
                value: step_s,
            });
        }
        self.update_estimates(inp, step_s);
        let ctx = phases::Context::new(self, inp, step_s);
        if self.steps == 0 {
            self.enter(phases::initial_phase(&self.params, inp), time_s);
        }
        while let Some(next) = phases::next_phase(self, &ctx, inp) {
            self.enter(next, time_s);
        }
        let (pitch_cmd, throttle) = phases::law(self, &ctx, inp, step_s);
        let pitch_dot = inp.pitch_rate_rad_s - ctx.planar.v_t_m_s / ctx.planar.r_m;
        let cmd = self.pitch_loop.update(
            &self.params,
            pitch_cmd,
            inp.pitch_rad,
            pitch_dot,
            inp.dynamic_pressure_pa,
            step_s,
        );
        let throttle = throttle.clamp(0.0, 1.0);
        self.thrust_command = throttle;
        let breathing = matches!(self.phase, Phase::ConstantQ | Phase::Transition)
            && inp.mach >= self.params.airbreathing_rocket_mach;
        let rockets = if breathing {
            self.params.airbreathing_rocket_throttle
        } else {
            1.0
        };
        self.outputs = GuidanceOutputs {
            throttle: floor::respect_floor(throttle * rockets, inp.min_throttle),
            mixture_ratio: self.params.design_mixture_ratio,
            elevon_rad: cmd.elevon_rad,
            control_moment_nm: cmd.control_moment_nm,
            pitch_command_rad: pitch_cmd,
            phase: self.phase,
            mission_complete: self.phase == Phase::Done,
            // The duct fuel follows the throttle, so that an ARCC's thrust (mostly the duct's
            // burning at ram and scram speeds) answers the throttle as a rocket's does.
            duct_equivalence_ratio: self.params.airbreathing_equivalence_ratio * throttle,
        };
        self.steps += 1;
        Ok(self.outputs)
    }

    fn enter(&mut self, phase: Phase, time_s: f64) {
        if phase != self.phase {
            self.phase = phase;
            self.phase_entry_time_s = time_s;
        }
    }

    fn update_estimates(&mut self, inp: &GuidanceInputs, step_s: f64) {
        let throttle = self.thrust_command;
        if throttle > 0.02 && inp.thrust_axial_n > 0.0 {
            self.full_thrust_n = inp.thrust_axial_n / throttle;
        }
        if inp.specific_impulse_s > 0.0 {
            self.exhaust_speed_m_s = inp.specific_impulse_s * crate::constants::G0_M_S2;
        }
        if self.last_speed_m_s >= 0.0 {
            let raw = (inp.speed_m_s - self.last_speed_m_s) / step_s;
            // First-order filter with a 1 s time constant.
            let k = (step_s / 1.0).min(1.0);
            self.speed_rate_m_s2 += k * (raw - self.speed_rate_m_s2);
        }
        self.last_speed_m_s = inp.speed_m_s;
        if self.params.transition_air_flow_kg_s > 0.0
            && inp.air_flow_kg_s > self.params.transition_air_flow_kg_s
        {
            self.air_flow_seen = true;
        }
    }
}
