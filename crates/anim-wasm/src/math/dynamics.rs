//! `PlanarArm`: forward and inverse dynamics of a pendulum or an arm of uniform rods (anim-core's
//! `dynamics`).

use crate::args::{self, NumberArray};
use anim_core::AnimError;
use anim_core::dynamics::{self, Feedback, Link, PlanarChain};

#[wasm_bindgen]
extern "C" {
    /// `easedMotion`'s options; each field checked when read.
    #[wasm_bindgen(
        typescript_type = "{ modelScale?: number; feedback?: 'none' | 'pd' | 'computed-torque'; gains?: ArrayLike<number> }"
    )]
    pub type EasedMotionOptions;
}

use wasm_bindgen::prelude::*;

fn err(e: AnimError, fallback: &'static str) -> JsValue {
    args::core_error_named(fallback, e)
}

/// The feedback of a name `args::choice` has accepted from `Feedback::NAMES` (with its default gains).
fn feedback_named(name: &str) -> Feedback {
    Feedback::from_name(name).unwrap_or(Feedback::None)
}

fn f64s(v: &[f64]) -> JsValue {
    js_sys::Float64Array::from(v).into()
}

/// A chain of uniform rods on hinges in the vertical plane (slide 3's forward and inverse dynamics): a
/// pendulum with one link, an arm with two or more (at most 8). Joint 1's angle is link 1's from the +x
/// axis, counter-clockwise; each further joint's is relative to the link before; gravity along −y.
/// `M(θ) θ̈ + b(θ, θ̇) = τ`; inverse dynamics by Newton–Euler, forward by `M⁻¹(τ − b)`, steps by RK4.
#[wasm_bindgen]
pub struct PlanarArm {
    inner: PlanarChain,
}

#[wasm_bindgen]
impl PlanarArm {
    /// Rods of `masses` (kg) and `lengths` (m), one each per link, under `gravity` (m/s², default 9.81).
    #[wasm_bindgen(constructor)]
    pub fn new(masses: NumberArray, lengths: NumberArray, gravity: Option<f64>) -> Result<PlanarArm, JsValue> {
        let m = args::any_numbers("masses", &masses)?;
        let l = args::numbers("lengths", &lengths, m.len())?;
        let links: Vec<Link> = m.iter().zip(&l).map(|(&m, &l)| Link::rod(m, l)).collect();
        let g = args::number("gravity", gravity.unwrap_or(9.81))?;
        // A link's length or centre of mass comes from `lengths`; its mass and inertia from `masses`.
        let inner = PlanarChain::new(&links, g).map_err(|e| match &e {
            AnimError::OutOfRange { name: "length" | "com", .. } => args::core_error("lengths", e),
            AnimError::OutOfRange { name: "gravity", .. } => args::core_error("gravity", e),
            _ => args::core_error("masses", e),
        })?;
        Ok(PlanarArm { inner })
    }

    /// How many links (and joints).
    #[wasm_bindgen(getter, js_name = linkCount)]
    pub fn link_count(&self) -> usize {
        self.inner.len()
    }

    /// The torques (N·m per joint) that give accelerations `qdd` at angles `q` and velocities `qd`.
    #[wasm_bindgen(js_name = inverseDynamics)]
    pub fn inverse_dynamics(&self, q: NumberArray, qd: NumberArray, qdd: NumberArray) -> Result<Vec<f64>, JsValue> {
        let n = self.inner.len();
        let (q, qd, qdd) = (args::numbers("q", &q, n)?, args::numbers("qd", &qd, n)?, args::numbers("qdd", &qdd, n)?);
        self.inner.inverse_dynamics(&q, &qd, &qdd).map_err(|e| err(e, "q"))
    }

    /// The accelerations (rad/s² per joint) that torques `tau` give at angles `q` and velocities `qd`.
    #[wasm_bindgen(js_name = forwardDynamics)]
    pub fn forward_dynamics(&self, q: NumberArray, qd: NumberArray, tau: NumberArray) -> Result<Vec<f64>, JsValue> {
        let n = self.inner.len();
        let (q, qd, tau) = (args::numbers("q", &q, n)?, args::numbers("qd", &qd, n)?, args::numbers("tau", &tau, n)?);
        self.inner.forward_dynamics(&q, &qd, &tau).map_err(|e| err(e, "q"))
    }

    /// The mass matrix `M(θ)`, `n × n` row-major.
    #[wasm_bindgen(js_name = massMatrix)]
    pub fn mass_matrix(&self, q: NumberArray) -> Result<Vec<f64>, JsValue> {
        let q = args::numbers("q", &q, self.inner.len())?;
        self.inner.mass_matrix(&q).map_err(|e| err(e, "q"))
    }

    /// `[T, V]`: kinetic and potential energy (J; V zero at the base's height).
    pub fn energy(&self, q: NumberArray, qd: NumberArray) -> Result<Vec<f64>, JsValue> {
        let n = self.inner.len();
        let (q, qd) = (args::numbers("q", &q, n)?, args::numbers("qd", &qd, n)?);
        let (t, v) = self.inner.energy(&q, &qd).map_err(|e| err(e, "q"))?;
        Ok(vec![t, v])
    }

    /// The joints' and the tip's positions, `x, y` each, from the base at the origin.
    #[wasm_bindgen(js_name = jointPositions)]
    pub fn joint_positions(&self, q: NumberArray) -> Result<Vec<f64>, JsValue> {
        let q = args::numbers("q", &q, self.inner.len())?;
        Ok(self.inner.joint_positions(&q).map_err(|e| err(e, "q"))?.into_iter().flatten().collect())
    }

    /// `steps` RK4 steps of `dt` seconds from angles `q0` and velocities `qd0` under constant torques
    /// `tau` (anim-core's `PlanarChain::simulate`): `{ angles, velocities, energy, energyChange, work,
    /// swingPeriod }`, the
    /// first two `n` numbers per time (`steps + 1` times, the start included), `energy` `T + V` per time,
    /// `energyChange` `E − E(0)` and `work` the
    /// torques' work since the start, `Σ τᵢ (θᵢ − θᵢ(0))` (equal to `energy[k] − energy[0]` with no
    /// friction), `swingPeriod` joint 1's period (twice the mean time between its velocity's sign changes;
    /// `undefined` for fewer than two). A run that leaves the finite numbers is refused with code `diverged` (method `rk4`, the
    /// step).
    #[wasm_bindgen(
        unchecked_return_type = "{ angles: Float64Array; velocities: Float64Array; energy: Float64Array; energyChange: Float64Array; work: Float64Array; swingPeriod: number | undefined }"
    )]
    pub fn simulate(
        &self,
        q0: NumberArray,
        qd0: NumberArray,
        tau: NumberArray,
        dt: f64,
        steps: f64,
    ) -> Result<js_sys::Object, JsValue> {
        let n = self.inner.len();
        let (q0, qd0, tau) =
            (args::numbers("q0", &q0, n)?, args::numbers("qd0", &qd0, n)?, args::numbers("tau", &tau, n)?);
        let dt = args::number("dt", dt)?;
        let steps = args::whole("steps", steps, 1.0, dynamics::MAX_RUN_STEPS as f64)?;
        let run = self.inner.simulate(&q0, &qd0, &tau, dt, steps).map_err(|e| err(e, "dt"))?;
        let o = js_sys::Object::new();
        args::set_field(&o, "angles", f64s(&run.angles));
        args::set_field(&o, "velocities", f64s(&run.velocities));
        args::set_field(&o, "energy", f64s(&run.energy));
        args::set_field(&o, "energyChange", f64s(&run.energy_change));
        args::set_field(&o, "work", f64s(&run.work));
        let period = run.swing_period(0, dt).map_err(|e| err(e, "dt"))?;
        args::set_field(&o, "swingPeriod", period.map_or(JsValue::UNDEFINED, JsValue::from_f64));
        Ok(o)
    }

    /// A pendulum's periods when let go at rest from joint angle `start` (rad; a one-link arm only, code
    /// `out-of-range` naming `links` otherwise): `{ amplitude, small, exact }` — the angle from the hanging rest, the
    /// small-oscillation period `2π √(I_O / (m g c))` and the full swing's `T₀ / AGM(1, cos(θ₀/2))` (s) —
    /// or `undefined` where it does not swing (no gravity, or upright). anim-core's `pendulum_periods`.
    #[wasm_bindgen(
        js_name = pendulumPeriods,
        unchecked_return_type = "{ amplitude: number; small: number; exact: number } | undefined"
    )]
    pub fn pendulum_periods(&self, start: f64) -> Result<JsValue, JsValue> {
        let start = args::number("start", start)?;
        let Some(p) = self.inner.pendulum_periods(start).map_err(|e| err(e, "start"))? else {
            return Ok(JsValue::UNDEFINED);
        };
        let o = js_sys::Object::new();
        args::set_field(&o, "amplitude", JsValue::from_f64(p.amplitude));
        args::set_field(&o, "small", JsValue::from_f64(p.small));
        args::set_field(&o, "exact", JsValue::from_f64(p.exact));
        Ok(o.into())
    }

    /// Each link's angle from the +x axis, `φᵢ = q₁ + … + qᵢ` (what a drawing turns each rod by).
    #[wasm_bindgen(js_name = linkAngles)]
    pub fn link_angles(&self, q: NumberArray) -> Result<Vec<f64>, JsValue> {
        let q = args::numbers("q", &q, self.inner.len())?;
        self.inner.link_angles(&q).map_err(|e| err(e, "q"))
    }

    /// The default gains `[K_p, K_d]` of `easedMotion`'s `feedback` (`"pd"`: N·m/rad and N·m·s/rad;
    /// `"computed-torque"`: s⁻² and s⁻¹; `"none"`: `[0, 0]`), anim-core's `Feedback::DEFAULT_PD` and
    /// `DEFAULT_COMPUTED_TORQUE`.
    #[wasm_bindgen(js_name = feedbackGains)]
    pub fn feedback_gains(
        #[wasm_bindgen(unchecked_param_type = "'none' | 'pd' | 'computed-torque'")] feedback: JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        let (kp, kd) = feedback_named(args::choice("feedback", &feedback, &Feedback::NAMES)?).gains();
        Ok(vec![kp, kd])
    }

    /// Slide 4's ease-in from rest at `from` to rest at `to` (angles per joint) over `duration` seconds,
    /// `samples` steps: `{ times, desired, torques, replayed, maxError }` — the desired angles, the torques
    /// inverse dynamics gives for them, and the angles forward dynamics reaches from `from` under those
    /// torques (RK4; `n` numbers per time). `options`:
    /// - `modelScale` (0.1–10, default 1): the torques are computed for an arm whose masses are that many
    ///   times the real ones (an open-loop replay with a model error);
    /// - `feedback` (default `"none"`) closes the loop, the state read every step and the torque held over
    ///   it: `"pd"` adds `K_p e + K_d ė` to the model's torques, `"computed-torque"` gives
    ///   `ID_model(θ, θ̇, θ̈_d + K_d ė + K_p e)`; `torques` are then the torques applied;
    /// - `gains` `[K_p, K_d]` (N·m/rad and N·m·s/rad for PD, s⁻² and s⁻¹ for computed torque; each in
    ///   `[0, 1e6]`; default `feedbackGains(feedback)`).
    #[wasm_bindgen(
        js_name = easedMotion,
        unchecked_return_type = "{ times: Float64Array; desired: Float64Array; torques: Float64Array; replayed: Float64Array; maxError: number }"
    )]
    pub fn eased_motion(
        &self,
        from: NumberArray,
        to: NumberArray,
        duration: f64,
        samples: f64,
        options: Option<EasedMotionOptions>,
    ) -> Result<js_sys::Object, JsValue> {
        // Left out, or anything not an object (refused by `Options::new` with `not-an-object`).
        let options: JsValue = options.map_or(JsValue::UNDEFINED, JsValue::from);
        let n = self.inner.len();
        let (from, to) = (args::numbers("from", &from, n)?, args::numbers("to", &to, n)?);
        let duration = args::number("duration", duration)?;
        let samples = args::whole("samples", samples, 1.0, dynamics::MAX_RUN_STEPS as f64)?;
        let o = args::Options::new("options", &options)?;
        let scale = args::in_range(&o.field("modelScale"), o.number("modelScale")?.unwrap_or(1.0), 0.1, 10.0)?;
        let links: Vec<Link> = self
            .inner
            .links()
            .iter()
            .map(|l| Link { mass: l.mass * scale, inertia: l.inertia * scale, ..*l })
            .collect();
        let model =
            PlanarChain::new(&links, self.inner.gravity()).map_err(|e| args::core_error(&o.field("modelScale"), e))?;
        let feedback = o.get("feedback");
        let mut feedback = if feedback.is_undefined() {
            Feedback::None
        } else {
            feedback_named(args::choice(&o.field("feedback"), &feedback, &Feedback::NAMES)?)
        };
        let gains = o.get("gains");
        if !gains.is_undefined() {
            // Two numbers exactly (checked), so the pair is the whole of them.
            let g = args::numbers(&o.field("gains"), &gains, 2)?;
            feedback = feedback.with_gains(g[0], g[1]);
        }
        let m =
            dynamics::eased_motion(&self.inner, &model, &from, &to, duration, samples, feedback).map_err(
                |e| match e {
                    AnimError::OutOfRange { name: "kp" | "kd", .. } => args::core_error(&o.field("gains"), e),
                    e => err(e, "duration"),
                },
            )?;
        let o = js_sys::Object::new();
        args::set_field(&o, "times", f64s(&m.times));
        args::set_field(&o, "desired", f64s(&m.desired));
        args::set_field(&o, "torques", f64s(&m.torques));
        args::set_field(&o, "replayed", f64s(&m.replayed));
        args::set_field(&o, "maxError", JsValue::from_f64(m.max_error));
        Ok(o)
    }
}
