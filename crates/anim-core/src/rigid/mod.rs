//! Rigid bodies (slide 2's "rigid body"): a body's state is its position, its orientation, its linear
//! momentum `P` and its angular momentum `L` (both in the world frame, as in Baraff's *Physically Based
//! Modeling* notes); the orientation is what slides 13–18 are about, and how it is integrated decides
//! whether it stays a rotation.
//!
//! Per step of length `Δt` (forces and torques constant over the step, semi-implicit: momenta first):
//! ```text
//! P ← P + F Δt,   L ← L + τ Δt,   x ← x + (P/m) Δt,
//! ω = R I⁻¹ Rᵀ L                     (I: the inertia tensor in the body frame, diagonal on its axes)
//! ```
//! and then the orientation by one of three [`Integrator`]s:
//! - [`Integrator::MatrixEuler`]: `R ← R + Δt [ω]× R`. Each step scales the columns by about
//!   `√(1 + (|ω|Δt)²)` and nothing pulls them back: `R` leaves SO(3) (`det R` grows, `RᵀR ≠ I`), and since
//!   `ω` is computed with that `R`, the energy grows with it. Shown, not hidden: it is the point of slide 17's
//!   warning that a rotation matrix has 9 numbers and only 3 degrees of freedom.
//! - [`Integrator::QuaternionEuler`]: `q ← q + ½ Δt ω q` (the quaternion derivative `q̇ = ½ ω q`, `ω` as the
//!   pure quaternion `(0, ω)`), then `q ← q / ‖q‖` unless told not to. Without the renormalisation `‖q‖`
//!   grows by `√(1 + (|ω|Δt/2)²)` a step and `R(q) = ‖q‖² R(q/‖q‖)` scales the body.
//! - [`Integrator::ExponentialMap`]: `q ← exp(½ ω Δt) q = (cos(|ω|Δt/2), sin(|ω|Δt/2) ω/|ω|) q`: the step
//!   is itself a unit quaternion (slide 16's rotation by `|ω|Δt` about `ω`), so `‖q‖ = 1` to round-off with
//!   no renormalisation at all. `ω` is taken at the half step (`ω(exp(¼ ω Δt) q)`, the explicit midpoint
//!   rule on the rotation group), which makes it second order; the two Euler rules are first order.
//!
//! For a torque-free body the energy `E = P²/2m + ½ L·ω` and the body-frame momentum `‖Rᵀ L‖` (equal to
//! `‖L‖` exactly when `R` is orthogonal) drift by how far `R` strays; `L` itself is the state, so without
//! torque it is kept exactly by all three. The order matters for the tennis-racket flip: near the
//! intermediate axis the motion's period depends on `L² − 2E I₂`, a small difference, and a first-order
//! energy drift of 0.1% can move it across the separatrix (the body stops flipping, or starts).

mod analytic;
mod contact;

pub use crate::stepping::{MAX_STATE, STATE_RANGE, Stepped};
pub(crate) use analytic::elliptic_k;
pub use analytic::{mean_interval, sign_changes, torque_free_period};
pub use contact::{Ground, RESTING_SPEED};

use crate::bounds::{finite_vector, out_of_range};
use crate::stepping::is_bounded;
use crate::{AnimError, quat};
use glam::{DMat3, DQuat, DVec3};

/// How the orientation is advanced in time (see the module's documentation for each formula).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Integrator {
    /// Explicit Euler on the rotation matrix, `R ← R + Δt [ω]× R`: drifts off SO(3). First order.
    MatrixEuler,
    /// `q ← q + ½ Δt ω q`, renormalised after each step when `renormalize` is true. First order.
    QuaternionEuler {
        /// Divide by `‖q‖` after each step (the usual practice); false shows what it prevents.
        renormalize: bool,
    },
    /// `q ← exp(½ ω Δt) q` with `ω` at the half step: a unit step, so `q` stays unit without
    /// renormalisation; second order.
    ExponentialMap,
}

impl Integrator {
    /// The factor by which one step of this rule multiplies `det R` at angular velocity `ω` (rad/s) and
    /// step `dt` (s), `R` the matrix the body is drawn with:
    /// - [`Integrator::MatrixEuler`]: `det(I + Δt [ω]×) = 1 + |ω|²Δt²` (the eigenvalues of `I + Δt [ω]×`
    ///   are `1` and `1 ± i|ω|Δt`), so `det R` grows every step, faster the faster the body spins;
    /// - [`Integrator::QuaternionEuler`] without renormalising: `(1 + |ω|²Δt²/4)³`, since
    ///   `‖q + ½Δt ω q‖ = ‖q‖ √(1 + |ω|²Δt²/4)` and `det R(q) = ‖q‖⁶`;
    /// - renormalised, or [`Integrator::ExponentialMap`]: exactly 1.
    #[must_use]
    pub fn det_growth(self, omega: DVec3, dt: f64) -> f64 {
        let a = omega.length_squared() * dt * dt;
        match self {
            Self::MatrixEuler => 1.0 + a,
            Self::QuaternionEuler { renormalize: false } => (1.0 + 0.25 * a).powi(3),
            Self::QuaternionEuler { renormalize: true } | Self::ExponentialMap => 1.0,
        }
    }
}

/// A rigid body: mass, principal moments of inertia on the body's own axes, and its state.
#[derive(Clone, Debug, PartialEq)]
pub struct RigidBody {
    mass: f64,
    inertia: DVec3,
    integrator: Integrator,
    /// The world position of the centre of mass.
    position: DVec3,
    /// The orientation: the state of the quaternion integrators (unit unless not renormalised).
    q: DQuat,
    /// The orientation matrix: the state of [`Integrator::MatrixEuler`], else `‖q‖² R(q/‖q‖)`.
    r: DMat3,
    momentum: DVec3,
    angular_momentum: DVec3,
}

/// The principal moments of a solid cuboid of `mass` with edge lengths `size` along its x, y, z axes:
/// `I_x = m (b² + c²) / 12`, and likewise.
///
/// # Errors
/// [`AnimError::OutOfRange`] for a mass or an edge that is not positive and finite.
pub fn cuboid_inertia(mass: f64, size: DVec3) -> Result<DVec3, AnimError> {
    positive("mass", mass)?;
    for (name, v) in [("size.x", size.x), ("size.y", size.y), ("size.z", size.z)] {
        positive(name, v)?;
    }
    let (a2, b2, c2) = (size.x * size.x, size.y * size.y, size.z * size.z);
    Ok(DVec3::new(b2 + c2, a2 + c2, a2 + b2) * (mass / 12.0))
}

/// A box's half-extents from its edge lengths (what [`RigidBody::collide_with_ground`] takes).
#[must_use]
pub fn half_extents(size: DVec3) -> DVec3 {
    size * 0.5
}

/// The range of a mass, a moment or a size: positive, at most [`MAX_STATE`].
const POSITIVE_RANGE: &str = "(0, 1e12]";

fn positive(name: &'static str, v: f64) -> Result<(), AnimError> {
    if v.is_finite() && v > 0.0 && v <= MAX_STATE { Ok(()) } else { Err(out_of_range(name, v, POSITIVE_RANGE)) }
}

fn finite_vec3(name: &'static str, v: DVec3) -> Result<(), AnimError> {
    finite_vector(name, v.to_array(), MAX_STATE, STATE_RANGE)
}

/// `[v]×`, the matrix of `u ↦ v × u`.
fn skew(v: DVec3) -> DMat3 {
    DMat3::from_cols(DVec3::new(0.0, v.z, -v.y), DVec3::new(-v.z, 0.0, v.x), DVec3::new(v.y, -v.x, 0.0))
}

/// The linear map `v ↦ q v q̄` of any `q`: `‖q‖² R(q/‖q‖)` (slide 17's matrix, scaled).
fn sandwich(q: DQuat) -> DMat3 {
    crate::matrix::quat_to_mat3(q) * q.length_squared()
}

impl RigidBody {
    /// A body at rest at the origin with the identity orientation.
    ///
    /// `inertia` holds the principal moments on the body's x, y, z axes (every inertia tensor is diagonal
    /// on its principal axes, so the body's axes are taken to be those); [`cuboid_inertia`] gives a box's.
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] for a mass or a moment that is not positive and finite, or moments that
    /// break the triangle inequality (`I_x ≤ I_y + I_z` and likewise: no mass distribution has them).
    pub fn new(mass: f64, inertia: DVec3, integrator: Integrator) -> Result<Self, AnimError> {
        positive("mass", mass)?;
        for (name, v) in [("inertia.x", inertia.x), ("inertia.y", inertia.y), ("inertia.z", inertia.z)] {
            positive(name, v)?;
        }
        // Relative slack: a thin plate has I_z = I_x + I_y up to rounding.
        let slack = 1e-12 * inertia.element_sum();
        for (name, i, j, k) in [
            ("inertia.x", inertia.x, inertia.y, inertia.z),
            ("inertia.y", inertia.y, inertia.x, inertia.z),
            ("inertia.z", inertia.z, inertia.x, inertia.y),
        ] {
            if i > j + k + slack {
                return Err(AnimError::OutOfRange {
                    name,
                    value: i,
                    range: "at most the sum of the other two moments",
                });
            }
        }
        Ok(Self {
            mass,
            inertia,
            integrator,
            position: DVec3::ZERO,
            q: DQuat::IDENTITY,
            r: DMat3::IDENTITY,
            momentum: DVec3::ZERO,
            angular_momentum: DVec3::ZERO,
        })
    }

    /// Sets the state: position, orientation (normalised here), linear velocity and angular velocity in
    /// the world frame (stored as the momenta `P = m v`, `L = R I Rᵀ ω`).
    ///
    /// # Errors
    /// [`AnimError::ZeroQuaternion`] for a zero orientation; [`AnimError::OutOfRange`] for a component
    /// that is not finite or beyond [`MAX_STATE`].
    pub fn set_state(
        &mut self,
        position: DVec3,
        orientation: DQuat,
        velocity: DVec3,
        angular_velocity: DVec3,
    ) -> Result<(), AnimError> {
        finite_vec3("position", position)?;
        finite_vec3("velocity", velocity)?;
        finite_vec3("angularVelocity", angular_velocity)?;
        let q = quat::normalize(orientation)?;
        let r = crate::matrix::quat_to_mat3(q);
        let l = r * (self.inertia * (r.transpose() * angular_velocity));
        let p = velocity * self.mass;
        finite_vec3("velocity", p)?;
        finite_vec3("angularVelocity", l)?;
        self.position = position;
        self.q = q;
        self.r = r;
        self.momentum = p;
        self.angular_momentum = l;
        Ok(())
    }

    /// Advances by `dt` under a constant world `force` at the centre of mass and `torque` about it.
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] for a `dt` outside `(0, 1]` or a non-finite force or torque (nothing
    /// changes). A step that diverges is not an error of the caller: it returns [`Stepped::Diverged`].
    pub fn step(&mut self, dt: f64, force: DVec3, torque: DVec3) -> Result<Stepped, AnimError> {
        if !(dt.is_finite() && dt > 0.0 && dt <= 1.0) {
            return Err(out_of_range("dt", dt, "(0, 1]"));
        }
        finite_vec3("force", force)?;
        finite_vec3("torque", torque)?;
        let before = self.clone();
        self.momentum += force * dt;
        self.angular_momentum += torque * dt;
        self.position += self.momentum * (dt / self.mass);
        let w = self.angular_velocity();
        match self.integrator {
            Integrator::MatrixEuler => self.r += skew(w) * self.r * dt,
            Integrator::QuaternionEuler { renormalize } => {
                self.q = quat::add(self.q, quat::scale(quat::mul(quat::from_vector(w), self.q), 0.5 * dt));
                if renormalize {
                    // Guards the division: ‖q‖ ≥ 1 after an Euler step of a unit q (the step is orthogonal to q).
                    self.q = quat::normalize(self.q).unwrap_or(before.q);
                }
            }
            Integrator::ExponentialMap => {
                let half = quat::mul(exp_half(w, 0.5 * dt), self.q);
                self.q = quat::mul(exp_half(self.angular_velocity_at(&sandwich(half)), dt), self.q);
            }
        }
        if self.integrator != Integrator::MatrixEuler {
            self.r = sandwich(self.q);
        }
        if self.is_bounded() {
            Ok(Stepped::Ok)
        } else {
            *self = before;
            Ok(Stepped::Diverged)
        }
    }

    /// The state passes [`crate::stepping`]'s divergence rule (the energy too: `ω` of a drifted `R` can
    /// overflow before `R` does).
    fn is_bounded(&self) -> bool {
        is_bounded(
            self.position
                .to_array()
                .into_iter()
                .chain(self.momentum.to_array())
                .chain(self.angular_momentum.to_array())
                .chain(self.r.to_cols_array())
                .chain(self.q.to_array())
                .chain([self.kinetic_energy()]),
        )
    }

    /// The angular velocity `ω = R I⁻¹ Rᵀ L` (world frame), with the integrator's `R` as it is (not
    /// orthonormalised: a drifted `R` gives a drifted `ω`, which is how the drift reaches the energy).
    #[must_use]
    pub fn angular_velocity(&self) -> DVec3 {
        self.angular_velocity_at(&self.r)
    }

    /// `ω = R I⁻¹ Rᵀ L` for orientation `r`.
    fn angular_velocity_at(&self, r: &DMat3) -> DVec3 {
        *r * ((r.transpose() * self.angular_momentum) / self.inertia)
    }

    /// `E = P²/2m + ½ L·ω`.
    #[must_use]
    pub fn kinetic_energy(&self) -> f64 {
        0.5 * self.momentum.length_squared() / self.mass + self.rotational_energy()
    }

    /// The energy of the rotation alone, `½ L·ω` (what the torque-free period depends on).
    #[must_use]
    pub fn rotational_energy(&self) -> f64 {
        0.5 * self.angular_momentum.dot(self.angular_velocity())
    }

    /// The kinetic energy plus the potential `m g y` of a uniform gravity `g` (m/s², along −y; 0 for none).
    #[must_use]
    pub fn total_energy(&self, gravity: f64) -> f64 {
        self.kinetic_energy() + self.mass * gravity * self.position.y
    }

    /// [`torque_free_period`] of this body's moments, rotational energy and momentum.
    #[must_use]
    pub fn torque_free_period(&self) -> Option<f64> {
        torque_free_period(self.inertia, self.rotational_energy(), self.angular_momentum.length_squared())
    }

    /// The body-frame angular momentum `Rᵀ L` (its length is `‖L‖` while `R` is orthogonal).
    #[must_use]
    pub fn body_angular_momentum(&self) -> DVec3 {
        self.r.transpose() * self.angular_momentum
    }

    /// The body-frame angular velocity `I⁻¹ Rᵀ L` (Euler's equations are written in it).
    #[must_use]
    pub fn body_angular_velocity(&self) -> DVec3 {
        self.body_angular_momentum() / self.inertia
    }

    /// The orientation matrix as integrated (its columns are the body's axes in the world; for the
    /// quaternion integrators `‖q‖² R(q/‖q‖)`).
    #[must_use]
    pub fn matrix(&self) -> DMat3 {
        self.r
    }

    /// The orientation as a unit quaternion, for drawing: `q/‖q‖`, or for [`Integrator::MatrixEuler`] the
    /// nearest rotation of `R` ([`crate::matrix::nearest_rotation`]).
    #[must_use]
    pub fn orientation(&self) -> DQuat {
        match self.integrator {
            Integrator::MatrixEuler => crate::matrix::nearest_rotation(&self.r).0,
            _ => quat::normalize(self.q).unwrap_or(DQuat::IDENTITY),
        }
    }

    /// `‖q‖` of the quaternion integrators (`None` for the matrix one).
    #[must_use]
    pub fn quaternion_norm(&self) -> Option<f64> {
        (self.integrator != Integrator::MatrixEuler).then(|| quat::norm(self.q))
    }

    /// `(max |RᵀR − I|, det R)` of the integrated matrix ([`crate::matrix::rotation_defect`]).
    #[must_use]
    pub fn rotation_defect(&self) -> (f64, f64) {
        crate::matrix::rotation_defect(&self.r)
    }

    /// The centre of mass's position.
    #[must_use]
    pub fn position(&self) -> DVec3 {
        self.position
    }

    /// The linear velocity `P/m`.
    #[must_use]
    pub fn velocity(&self) -> DVec3 {
        self.momentum / self.mass
    }

    /// The world angular momentum `L` (the state).
    #[must_use]
    pub fn angular_momentum(&self) -> DVec3 {
        self.angular_momentum
    }

    /// `‖Rᵀ L‖`, the body-frame angular momentum's length (`‖L‖` exactly while `R` is orthogonal).
    #[must_use]
    pub fn body_momentum_norm(&self) -> f64 {
        self.body_angular_momentum().length()
    }

    /// The principal moments of inertia.
    #[must_use]
    pub fn inertia(&self) -> DVec3 {
        self.inertia
    }

    /// The mass.
    #[must_use]
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// The integrator.
    #[must_use]
    pub fn integrator(&self) -> Integrator {
        self.integrator
    }
}

/// `exp(½ ω Δt)`: the unit quaternion of a rotation by `|ω|Δt` about `ω`.
fn exp_half(w: DVec3, dt: f64) -> DQuat {
    let half = 0.5 * w.length() * dt;
    // sin(half)/|ω| = (Δt/2)·sin(half)/half; below 1e-4 the series 1 − half²/6 is exact in f64 (the next
    // term, half⁴/120 < 1e-18, is under half an ulp), and it avoids 0/0 for ω = 0.
    let s = if half < 1e-4 { 0.5 * dt * (1.0 - half * half / 6.0) } else { 0.5 * dt * half.sin() / half };
    DQuat::from_xyzw(w.x * s, w.y * s, w.z * s, half.cos())
}
