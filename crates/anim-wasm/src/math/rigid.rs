//! `RigidBody`: a box whose orientation is integrated three ways (anim-core's `rigid`).

use crate::args::{self, NumberArray};
use anim_core::DVec3;
use anim_core::rigid::{self, Ground, Integrator, Stepped};
use anim_core::stepping;
use wasm_bindgen::prelude::*;

/// The integrators by their JS names.
const INTEGRATORS: [&str; 4] = ["matrix-euler", "quaternion-euler", "quaternion-euler-unnormalized", "exponential-map"];

/// The most steps one `step` call takes (a page steps a frame's worth at a time).
pub const MAX_STEPS: f64 = 1_000_000.0;

fn integrator(name: &str) -> Integrator {
    match name {
        "matrix-euler" => Integrator::MatrixEuler,
        "quaternion-euler" => Integrator::QuaternionEuler { renormalize: true },
        "quaternion-euler-unnormalized" => Integrator::QuaternionEuler { renormalize: false },
        _ => Integrator::ExponentialMap,
    }
}

/// A vector argument that may be left out (`undefined` or `null`: zero).
fn optional_vector(name: &str, v: Option<NumberArray>) -> Result<DVec3, JsValue> {
    v.map_or(Ok(DVec3::ZERO), |v| args::vector(name, &v))
}

/// A solid box with its orientation integrated by one of three rules, for a page that shows what each does
/// to `‖q‖`, `det R` and the energy (slides 13–18 in a simulation):
/// - `"matrix-euler"`: `R ← R + Δt [ω]× R` (leaves SO(3): `det R` grows by `1 + (|ω|Δt)²` a step);
/// - `"quaternion-euler"`: `q ← (q + ½ Δt ω q) / ‖·‖`; `"quaternion-euler-unnormalized"` without the
///   division (`‖q‖` grows, and `R = ‖q‖² R(q̂)` scales the body);
/// - `"exponential-map"`: `q ← exp(½ ω Δt) q`, `ω` at the half step (unit by construction, second order).
///
/// The state is the momenta: `P = m v` and the world angular momentum `L`; `ω = R I⁻¹ Rᵀ L`. Without a
/// torque `L` is kept exactly by all of them; the energy `E = P²/2m + ½ L·ω` shows the drift.
#[wasm_bindgen]
pub struct RigidBody {
    inner: rigid::RigidBody,
    /// Half the box's edges, for the ground contact.
    half: DVec3,
    ground: Option<Ground>,
}

#[wasm_bindgen]
impl RigidBody {
    /// A solid box of `mass` with edges `size` `[x, y, z]` along its body axes (principal moments
    /// `m (b² + c²) / 12`, …), at rest at the origin with the identity orientation.
    #[wasm_bindgen(constructor)]
    pub fn new(
        size: NumberArray,
        mass: f64,
        #[wasm_bindgen(
            unchecked_param_type = "'matrix-euler' | 'quaternion-euler' | 'quaternion-euler-unnormalized' | 'exponential-map'"
        )]
        integrator_name: JsValue,
    ) -> Result<RigidBody, JsValue> {
        let size = args::vector("size", &size)?;
        let mass = args::number("mass", mass)?;
        let chosen = args::choice("integrator", &integrator_name, &INTEGRATORS)?;
        let inertia = rigid::cuboid_inertia(mass, size)
            .map_err(|e| args::core_error(if mass > 0.0 { "size" } else { "mass" }, e))?;
        let inner =
            rigid::RigidBody::new(mass, inertia, integrator(chosen)).map_err(|e| args::core_error("size", e))?;
        Ok(RigidBody { inner, half: rigid::half_extents(size), ground: None })
    }

    /// Sets position, orientation `[w, x, y, z]` (non-zero, normalised), linear and angular velocity (world
    /// frame, `ω` in radians per second).
    #[wasm_bindgen(js_name = setState)]
    pub fn set_state(
        &mut self,
        position: NumberArray,
        orientation: NumberArray,
        velocity: NumberArray,
        angular_velocity: NumberArray,
    ) -> Result<(), JsValue> {
        let x = args::vector("position", &position)?;
        let q = args::nonzero_quaternion("orientation", &orientation)?;
        let v = args::vector("velocity", &velocity)?;
        let w = args::vector("angularVelocity", &angular_velocity)?;
        self.inner.set_state(x, q, v, w).map_err(|e| args::core_error_named("orientation", e))
    }

    /// A floor at `height` (m; `null` or left out: none) that every later step ends with: the box's corners
    /// that reach it get impulses (sequential, accumulated per corner) with `restitution` in `[0, 1]`
    /// (default 0.3; approaches under 0.2 m/s none) and Coulomb `friction` (default 0.6), and the box is
    /// lifted out of it.
    #[wasm_bindgen(js_name = setGround)]
    pub fn set_ground(
        &mut self,
        height: Option<f64>,
        restitution: Option<f64>,
        friction: Option<f64>,
    ) -> Result<(), JsValue> {
        let Some(h) = height else {
            self.ground = None;
            return Ok(());
        };
        let ground = Ground {
            height: args::in_range("height", h, -1e12, 1e12)?,
            restitution: args::in_range("restitution", restitution.unwrap_or(0.3), 0.0, 1.0)?,
            friction: args::in_range("friction", friction.unwrap_or(0.6), 0.0, 10.0)?,
        };
        // Checked by a contact that finds nothing (the box far above), so the rules are anim-core's.
        let mut probe = self.inner.clone();
        probe
            .collide_with_ground(self.half, Ground { height: -1e12, ..ground })
            .map_err(|e| args::core_error("height", e))?;
        self.ground = Some(ground);
        Ok(())
    }

    /// Advances `steps` steps of `dt` seconds (in `(0, 1]`) under a constant world `force` at the centre of
    /// mass and `torque` about it (`[x, y, z]`, left out: zero). Returns how many steps it took: fewer than
    /// `steps` when the next one would have left the state non-finite or beyond 1e12 (explicit Euler with a
    /// large `dt` gets there); the state is then the one before that step.
    pub fn step(
        &mut self,
        dt: f64,
        steps: f64,
        force: Option<NumberArray>,
        torque: Option<NumberArray>,
    ) -> Result<u32, JsValue> {
        let dt = args::number("dt", dt)?;
        let steps = args::whole("steps", steps, 1.0, MAX_STEPS)?;
        let f = optional_vector("force", force)?;
        let tau = optional_vector("torque", torque)?;
        for n in 0..steps as u32 {
            match self.inner.step(dt, f, tau).map_err(|e| args::core_error_named("dt", e))? {
                Stepped::Ok => {}
                Stepped::Diverged => return Ok(n),
            }
            if let Some(g) = self.ground {
                self.inner.collide_with_ground(self.half, g).map_err(|e| args::core_error("height", e))?;
            }
        }
        Ok(steps as u32)
    }

    /// The centre of mass `[x, y, z]`.
    pub fn position(&self) -> Vec<f64> {
        args::out_vec3(self.inner.position())
    }

    /// The orientation as a unit quaternion `[w, x, y, z]` (for `"matrix-euler"` the nearest rotation of
    /// its matrix).
    pub fn orientation(&self) -> Vec<f64> {
        args::out_quat(self.inner.orientation())
    }

    /// The orientation matrix as integrated, 9 numbers row-major: its columns are the body's axes in the
    /// world (not orthonormal once it has drifted).
    pub fn matrix(&self) -> Vec<f64> {
        args::out_mat3(self.inner.matrix())
    }

    /// The linear velocity `P/m`.
    pub fn velocity(&self) -> Vec<f64> {
        args::out_vec3(self.inner.velocity())
    }

    /// The angular velocity `ω = R I⁻¹ Rᵀ L` (world frame).
    #[wasm_bindgen(js_name = angularVelocity)]
    pub fn angular_velocity(&self) -> Vec<f64> {
        args::out_vec3(self.inner.angular_velocity())
    }

    /// The angular velocity in the body frame, `I⁻¹ Rᵀ L`.
    #[wasm_bindgen(js_name = bodyAngularVelocity)]
    pub fn body_angular_velocity(&self) -> Vec<f64> {
        args::out_vec3(self.inner.body_angular_velocity())
    }

    /// The world angular momentum `L`.
    #[wasm_bindgen(js_name = angularMomentum)]
    pub fn angular_momentum(&self) -> Vec<f64> {
        args::out_vec3(self.inner.angular_momentum())
    }

    /// `‖Rᵀ L‖`: equal to `‖L‖` while the orientation is a rotation.
    #[wasm_bindgen(js_name = bodyMomentumNorm)]
    pub fn body_momentum_norm(&self) -> f64 {
        self.inner.body_momentum_norm()
    }

    /// The kinetic energy `P²/2m + ½ L·ω`.
    pub fn energy(&self) -> f64 {
        self.inner.kinetic_energy()
    }

    /// `‖q‖` of the quaternion integrators; `undefined` for `"matrix-euler"`.
    #[wasm_bindgen(js_name = quaternionNorm)]
    pub fn quaternion_norm(&self) -> Option<f64> {
        self.inner.quaternion_norm()
    }

    /// `[max |RᵀR − I|, det R]` of the integrated matrix.
    #[wasm_bindgen(js_name = rotationDefect)]
    pub fn rotation_defect(&self) -> Vec<f64> {
        let (e, det) = self.inner.rotation_defect();
        vec![e, det]
    }

    /// The principal moments of inertia `[I_x, I_y, I_z]`.
    pub fn inertia(&self) -> Vec<f64> {
        args::out_vec3(self.inner.inertia())
    }

    /// The period of the body-frame angular velocity of the torque-free motion with this body's current
    /// energy and momentum (Landau & Lifshitz §37: `4K(k)` over the rate; for a spin near the intermediate
    /// axis, the time from one flip to the one after next; for a symmetric top `2π/|Ω|`, Ω its body-frame
    /// precession); `undefined` on the separatrix, for a spin that does not precess, or at rest.
    #[wasm_bindgen(js_name = torqueFreePeriod)]
    pub fn torque_free_period(&self) -> Option<f64> {
        self.inner.torque_free_period()
    }

    /// The kinetic energy plus the potential `m g y` of gravity `g` (m/s² along −y; default 0: none).
    #[wasm_bindgen(js_name = totalEnergy)]
    pub fn total_energy(&self, gravity: Option<f64>) -> Result<f64, JsValue> {
        Ok(self.inner.total_energy(args::number("gravity", gravity.unwrap_or(0.0))?))
    }
}

/// The closed-form checks of a run, as static functions of `RigidBody`.
#[wasm_bindgen]
impl RigidBody {
    /// The times at which `values` (sampled at `times`) changes sign — the flips of a body-frame ω component —
    /// skipping samples of exactly 0 (anim-core's `rigid::sign_changes`).
    #[wasm_bindgen(js_name = signChanges)]
    pub fn sign_changes(times: NumberArray, values: NumberArray) -> Result<Vec<f64>, JsValue> {
        let t = args::any_numbers("times", &times)?;
        let v = args::numbers("values", &values, t.len())?;
        rigid::sign_changes(&t, &v).map_err(|e| args::core_error("values", e))
    }

    /// The factor by which one step of `integrator` multiplies `det R` at the world angular velocity `omega`
    /// (rad/s) and the step `dt` (s, in `[MIN_DT, MAX_DT]` of anim-core's stepping): `"matrix-euler"`
    /// `det(I + Δt [ω]×) = 1 + |ω|²Δt²`, `"quaternion-euler-unnormalized"` `(1 + |ω|²Δt²/4)³` (`det R = ‖q‖⁶`),
    /// the others exactly 1 (anim-core's `Integrator::det_growth`).
    #[wasm_bindgen(js_name = detGrowth)]
    pub fn det_growth(
        #[wasm_bindgen(
            unchecked_param_type = "'matrix-euler' | 'quaternion-euler' | 'quaternion-euler-unnormalized' | 'exponential-map'"
        )]
        integrator_name: JsValue,
        omega: NumberArray,
        dt: f64,
    ) -> Result<f64, JsValue> {
        let chosen = args::choice("integrator", &integrator_name, &INTEGRATORS)?;
        let w = args::vector("omega", &omega)?;
        let dt = args::in_range("dt", dt, stepping::MIN_DT, stepping::MAX_DT)?;
        args::finite_number("omega", integrator(chosen).det_growth(w, dt))
    }

    /// The mean interval between successive `times`, or `undefined` for fewer than two.
    #[wasm_bindgen(js_name = meanInterval)]
    pub fn mean_interval(times: NumberArray) -> Result<Option<f64>, JsValue> {
        Ok(rigid::mean_interval(&args::any_numbers("times", &times)?))
    }
}
