//! The vehicle's state and its integration: ground roll, then 3-D flight in the inertial
//! frame with a pitch degree of freedom, by fixed-step RK4 substeps inside each macro step.

use super::earth::{ecef_to_eci, enu_axes, rotation_vector, Geodetic};
use super::earth::{geodetic_to_ecef, ROTATION_RATE_RAD_S};
use super::frames::LocalFrame;
use super::gravity;
use super::ground::{self, Runway};
use super::params::{DynamicsError, VehicleInputs, VehicleParams};
use super::tanks::{Draw, Tanks};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The most RK4 substeps one call of [`Vehicle::step`] takes: at about a microsecond each,
/// a step costs at most about a second. With the default `max_integration_step_s` of
/// 0.02 s that allows steps up to 20 000 s.
pub const MAX_SUBSTEPS: f64 = 1.0e6;

/// Where the vehicle is.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Mode {
    /// Rolling on a runway: distance along it (m) and speed (m/s).
    Ground {
        /// The runway frame.
        runway: Runway,
        /// Distance rolled (m).
        s_m: f64,
        /// Ground speed (m/s), never negative.
        v_m_s: f64,
    },
    /// Flying: inertial position (m) and velocity (m/s).
    Flight {
        /// ECI position (m).
        r_m: Vector3<f64>,
        /// ECI velocity (m/s).
        v_m_s: Vector3<f64>,
    },
}

/// The vehicle dynamics model: parameters, state and the inputs of the last step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    /// Parameters (fixed after construction).
    pub params: VehicleParams,
    /// Ground or flight state.
    pub mode: Mode,
    /// Pitch above the local horizontal (rad).
    pub pitch_rad: f64,
    /// Inertial pitch rate (rad/s).
    pub pitch_rate_rad_s: f64,
    /// The propellant tanks (the mass is the dry mass and what they hold, [`Vehicle::mass_kg`]).
    pub tanks: Tanks,
    /// Time of the state (s).
    pub time_s: f64,
    /// Last known heading (rad), used when the horizontal speed vanishes.
    pub heading_hint_rad: f64,
    /// The inputs of the last step (for the load factor, so outputs never feed through).
    pub last_inputs: VehicleInputs,
    /// The J2 apsides kept while the orbit is free (a cache, not state: not serialized, and
    /// equal whatever it holds).
    #[serde(skip)]
    pub free_orbit: super::apsides_j2::FreeOrbit,
}

/// Earth rotation angle at time `t_s` (the inertial frame is ECEF at t = 0).
#[inline]
pub fn earth_angle_rad(t_s: f64) -> f64 {
    ROTATION_RATE_RAD_S * t_s
}

impl Vehicle {
    /// The vehicle at its start state at time `time_s`.
    pub fn new(params: VehicleParams, time_s: f64) -> Result<Self, DynamicsError> {
        params.validate()?;
        let launch = Geodetic {
            latitude_rad: params.launch_latitude_rad,
            longitude_rad: params.launch_longitude_rad,
            altitude_m: params.launch_altitude_m,
        };
        let theta_g = earth_angle_rad(time_s);
        let (mode, pitch, heading) = if params.start_in_flight {
            let at = Geodetic {
                altitude_m: params.initial_altitude_m,
                ..launch
            };
            let p = geodetic_to_ecef(&at);
            let [e, n, u] = enu_axes(at.latitude_rad, at.longitude_rad);
            let (sg, cg) = params.initial_flight_path_angle_rad.sin_cos();
            let (sh, ch) = params.initial_heading_rad.sin_cos();
            let v_rel = ((n * ch + e * sh) * cg + u * sg) * params.initial_speed_m_s;
            let v_ecef = v_rel + rotation_vector().cross(&p);
            let mode = Mode::Flight {
                r_m: ecef_to_eci(&p, theta_g),
                v_m_s: ecef_to_eci(&v_ecef, theta_g),
            };
            (mode, params.initial_pitch_rad, params.initial_heading_rad)
        } else {
            let runway = Runway::new(&launch, params.runway_heading_rad, params.j2_enabled);
            (
                Mode::Ground {
                    runway,
                    s_m: 0.0,
                    v_m_s: 0.0,
                },
                0.0,
                params.runway_heading_rad,
            )
        };
        Ok(Self {
            params,
            mode,
            pitch_rad: pitch,
            pitch_rate_rad_s: 0.0,
            tanks: Tanks::full(
                params.lox_mass_kg,
                params.lh2_mass_kg,
                params.propellant_mass_kg,
            ),
            time_s,
            heading_hint_rad: heading,
            last_inputs: VehicleInputs::default(),
            free_orbit: Default::default(),
        })
    }

    /// Mass (kg): the dry mass and what the tanks hold.
    pub fn mass_kg(&self) -> f64 {
        self.params.dry_mass_kg + self.tanks.total_kg()
    }

    /// True while rolling on the runway.
    pub fn on_ground(&self) -> bool {
        matches!(self.mode, Mode::Ground { .. })
    }

    /// Inertial position and velocity now.
    pub fn inertial_state(&self) -> (Vector3<f64>, Vector3<f64>) {
        match self.mode {
            Mode::Ground { runway, s_m, v_m_s } => {
                runway.to_inertial(s_m, v_m_s, earth_angle_rad(self.time_s))
            }
            Mode::Flight { r_m, v_m_s } => (r_m, v_m_s),
        }
    }

    /// Advances the state from `time_s` over `step_s` with `inputs` held constant.
    pub fn step(
        &mut self,
        inputs: &VehicleInputs,
        time_s: f64,
        step_s: f64,
    ) -> Result<(), DynamicsError> {
        let substeps = (step_s / self.params.max_integration_step_s)
            .ceil()
            .max(1.0);
        if substeps > MAX_SUBSTEPS {
            return Err(DynamicsError::Step(format!(
                "a step of {step_s} s needs {substeps:e} RK4 substeps of max_integration_step_s = {} s, \
                 more than the {MAX_SUBSTEPS:e} one step may take: use a shorter communication step",
                self.params.max_integration_step_s
            )));
        }
        let n = substeps as usize;
        let dt = step_s / n as f64;
        self.last_inputs = *inputs;
        let mut frame = None;
        for k in 0..n {
            let t = time_s + k as f64 * dt;
            // The draw is constant over a substep; the mass follows the tanks exactly.
            let draw = self.tanks.draw(inputs);
            match self.mode {
                Mode::Ground { .. } => {
                    self.ground_substep(inputs, &draw, t, dt);
                    frame = None;
                }
                Mode::Flight { .. } => frame = self.flight_substep(inputs, &draw, t, dt, frame)?,
            }
            self.tanks.advance(&draw, dt);
        }
        self.time_s = time_s + step_s;
        Ok(())
    }

    fn moment(&self, u: &VehicleInputs) -> f64 {
        u.aero_moment_nm + u.thrust_moment_nm + u.control_moment_nm
    }

    fn ground_substep(&mut self, u: &VehicleInputs, draw: &Draw, t: f64, dt: f64) {
        let Mode::Ground { runway, s_m, v_m_s } = self.mode else {
            return;
        };
        let p = self.params;
        let moment = self.moment(u);
        let max_pitch = p.max_ground_pitch_rad;
        // y = [s, v, theta, q, m]
        let f = |y: [f64; 5]| -> [f64; 5] {
            let gf = ground::forces(&runway, u, y[2], y[1], y[4], p.runway_friction);
            let held_down = y[2] <= 0.0 && moment <= 0.0 && y[3] <= 0.0;
            let held_up = y[2] >= max_pitch && moment >= 0.0 && y[3] >= 0.0;
            let qdot = if held_down || held_up {
                0.0
            } else {
                moment / p.pitch_inertia_kg_m2
            };
            [y[1], gf.along_n / y[4], y[3], qdot, -draw.total_kg_s()]
        };
        let y0 = [
            s_m,
            v_m_s,
            self.pitch_rad,
            self.pitch_rate_rad_s,
            self.mass_kg(),
        ];
        let mut y = rk4(f, y0, dt);
        y[1] = y[1].max(0.0); // friction cannot drive the vehicle backwards
        if y[2] <= 0.0 {
            y[2] = 0.0;
            y[3] = y[3].max(0.0);
        } else if y[2] >= max_pitch {
            y[2] = max_pitch;
            y[3] = y[3].min(0.0);
        }
        y[4] = y[4].max(p.dry_mass_kg);
        self.pitch_rad = y[2];
        self.pitch_rate_rad_s = y[3];
        let gf = ground::forces(&runway, u, y[2], y[1], y[4], p.runway_friction);
        if gf.normal_n < 0.0 && y[1] > 0.0 {
            let (r, v) = runway.to_inertial(y[0], y[1], earth_angle_rad(t + dt));
            self.mode = Mode::Flight { r_m: r, v_m_s: v };
        } else {
            self.mode = Mode::Ground {
                runway,
                s_m: y[0],
                v_m_s: y[1],
            };
        }
    }

    /// One RK4 substep in flight. `start` is the frame at the current state when the last
    /// substep computed it (the end frame of one substep is the first stage of the next); the
    /// end frame is returned while still flying.
    fn flight_substep(
        &mut self,
        u: &VehicleInputs,
        draw: &Draw,
        t: f64,
        dt: f64,
        start: Option<LocalFrame>,
    ) -> Result<Option<LocalFrame>, DynamicsError> {
        let Mode::Flight { r_m, v_m_s } = self.mode else {
            return Ok(None);
        };
        let p = self.params;
        let moment = self.moment(u);
        let hint = self.heading_hint_rad;
        let has_forces = u.thrust_axial_n != 0.0
            || u.thrust_normal_n != 0.0
            || u.lift_n != 0.0
            || u.drag_n != 0.0;
        let f_in = |frame: &LocalFrame, y: &State| -> State {
            let mut a = gravity::acceleration(&y.r, p.j2_enabled);
            if has_forces {
                a += frame.applied_force(y.theta, u) / y.m;
            }
            State {
                r: y.v,
                v: a,
                theta: y.q - y.v.dot(&frame.horizontal) / y.r.norm(),
                q: moment / p.pitch_inertia_kg_m2,
                m: -draw.total_kg_s(),
            }
        };
        let f =
            |tk: f64, y: &State| f_in(&LocalFrame::at(&y.r, &y.v, earth_angle_rad(tk), hint), y);
        let y0 = State {
            r: r_m,
            v: v_m_s,
            theta: self.pitch_rad,
            q: self.pitch_rate_rad_s,
            m: self.mass_kg(),
        };
        let k1 = match start {
            Some(frame) => f_in(&frame, &y0),
            None => f(t, &y0),
        };
        let k2 = f(t + dt / 2.0, &y0.add(&k1, dt / 2.0));
        let k3 = f(t + dt / 2.0, &y0.add(&k2, dt / 2.0));
        let k4 = f(t + dt, &y0.add(&k3, dt));
        let y = y0
            .add(&k1, dt / 6.0)
            .add(&k2, dt / 3.0)
            .add(&k3, dt / 3.0)
            .add(&k4, dt / 6.0);
        if !(y.r.norm() > 1.0e6 && y.r.iter().chain(y.v.iter()).all(|x| x.is_finite())) {
            return Err(DynamicsError::Domain(format!(
                "position |r| = {} m at t = {} s",
                y.r.norm(),
                t + dt
            )));
        }
        let frame = LocalFrame::at(&y.r, &y.v, earth_angle_rad(t + dt), hint);
        self.heading_hint_rad = frame.heading_rad();
        self.pitch_rad = y.theta;
        self.pitch_rate_rad_s = y.q;
        let below = frame.geodetic.altitude_m < p.launch_altitude_m;
        if below && frame.velocity_rel.dot(&frame.up) < 0.0 {
            self.touch_down(&frame);
            Ok(None)
        } else {
            self.mode = Mode::Flight {
                r_m: y.r,
                v_m_s: y.v,
            };
            Ok(Some(frame))
        }
    }

    /// Back on the ground (no ground penetration): a new runway frame under the vehicle,
    /// keeping the horizontal speed; the vertical speed is absorbed by the gear.
    fn touch_down(&mut self, frame: &LocalFrame) {
        let at = Geodetic {
            altitude_m: self.params.launch_altitude_m,
            ..frame.geodetic
        };
        let runway = Runway::new(&at, frame.heading_rad(), self.params.j2_enabled);
        let v_h = frame.speed_m_s * frame.cos_gamma;
        self.pitch_rad = self.pitch_rad.clamp(0.0, self.params.max_ground_pitch_rad);
        self.pitch_rate_rad_s = 0.0;
        self.mode = Mode::Ground {
            runway,
            s_m: 0.0,
            v_m_s: v_h,
        };
    }
}

/// The flight state vector of the RK4 stages.
#[derive(Clone, Copy)]
struct State {
    r: Vector3<f64>,
    v: Vector3<f64>,
    theta: f64,
    q: f64,
    m: f64,
}

impl State {
    #[inline]
    fn add(&self, d: &State, h: f64) -> State {
        State {
            r: self.r + d.r * h,
            v: self.v + d.v * h,
            theta: self.theta + d.theta * h,
            q: self.q + d.q * h,
            m: self.m + d.m * h,
        }
    }
}

/// One classical RK4 step of an autonomous system of fixed size.
fn rk4<const N: usize>(f: impl Fn([f64; N]) -> [f64; N], y: [f64; N], h: f64) -> [f64; N] {
    let add =
        |a: [f64; N], b: [f64; N], s: f64| -> [f64; N] { std::array::from_fn(|i| a[i] + s * b[i]) };
    let k1 = f(y);
    let k2 = f(add(y, k1, h / 2.0));
    let k3 = f(add(y, k2, h / 2.0));
    let k4 = f(add(y, k3, h));
    std::array::from_fn(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}
