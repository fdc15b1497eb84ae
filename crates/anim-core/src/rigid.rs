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

use crate::{AnimError, quat};
use glam::{DMat3, DQuat, DVec3};

/// The largest magnitude a component of the state may reach before a step reports [`Stepped::Diverged`]
/// (the same bound as [`crate::skeleton::MAX_COORDINATE`]): beyond it the next steps overflow `f64` soon,
/// and a page has nothing meaningful to draw.
pub const MAX_STATE: f64 = 1e12;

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

/// What a step did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[must_use]
pub enum Stepped {
    /// The state advanced and is finite.
    Ok,
    /// The step would have left the state non-finite or beyond [`MAX_STATE`]; the state is the one from
    /// before the step (explicit Euler with a large `Δt` or a fast spin gets here).
    Diverged,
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

fn positive(name: &'static str, v: f64) -> Result<(), AnimError> {
    if v.is_finite() && v > 0.0 && v <= MAX_STATE {
        Ok(())
    } else {
        Err(AnimError::OutOfRange { name, value: v, range: "(0, 1e12]" })
    }
}

fn finite_vector(name: &'static str, v: DVec3) -> Result<(), AnimError> {
    for x in v.to_array() {
        if !x.is_finite() || x.abs() > MAX_STATE {
            return Err(AnimError::OutOfRange { name, value: x, range: "[-1e12, 1e12]" });
        }
    }
    Ok(())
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
        finite_vector("position", position)?;
        finite_vector("velocity", velocity)?;
        finite_vector("angularVelocity", angular_velocity)?;
        let q = quat::normalize(orientation)?;
        let r = crate::matrix::quat_to_mat3(q);
        let l = r * (self.inertia * (r.transpose() * angular_velocity));
        let p = velocity * self.mass;
        finite_vector("velocity", p)?;
        finite_vector("angularVelocity", l)?;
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
            return Err(AnimError::OutOfRange { name: "dt", value: dt, range: "(0, 1]" });
        }
        finite_vector("force", force)?;
        finite_vector("torque", torque)?;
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

    fn is_bounded(&self) -> bool {
        let ok = |x: f64| x.is_finite() && x.abs() <= MAX_STATE;
        self.position
            .to_array()
            .into_iter()
            .chain(self.momentum.to_array())
            .chain(self.angular_momentum.to_array())
            .all(ok)
            && self.r.to_cols_array().into_iter().all(ok)
            && self.q.to_array().into_iter().all(ok)
            && ok(self.kinetic_energy())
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
        0.5 * self.momentum.length_squared() / self.mass + 0.5 * self.angular_momentum.dot(self.angular_velocity())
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

/// A horizontal ground at `height` for [`RigidBody::collide_with_ground`]: the plane `y = height`, its
/// normal +y.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ground {
    /// m.
    pub height: f64,
    /// The share of the approach speed a contact gives back, in `[0, 1]` (below 0.2 m/s: none, so that a
    /// resting box does not jitter).
    pub restitution: f64,
    /// Coulomb friction coefficient, `≥ 0`.
    pub friction: f64,
}

/// Approach speeds below this (m/s) rebound with no restitution: a box at rest stays at rest.
pub const RESTING_SPEED: f64 = 0.2;
/// Sequential-impulse passes over the contacts per call: a face landing (four corners) converges
/// geometrically, to 3% of the bounce speed after 8 passes, 0.2% after 16, 1e-5 after 32.
const CONTACT_PASSES: usize = 32;

impl RigidBody {
    /// Resolves contact of a box with half-extents `half` (m, along its body axes) against `ground`, after a
    /// step: for each corner below the ground and approaching it, an impulse `j n` at the corner (and a
    /// friction impulse along the contact's sliding, at most `μ j`) changes `P` by `j n` and `L` by
    /// `r × j n`, `r` from the centre of mass to the corner — sequential impulses, the normal ones
    /// accumulated per corner and kept non-negative (they push, never pull), aiming each corner's normal
    /// speed at `−e` times its speed before the contact. Then the body is lifted out of the ground by the
    /// deepest corner's depth. Returns how many corners touch.
    ///
    /// The impulse for a normal speed change `Δv` at a corner is `Δv / (1/m + n·((I_w⁻¹ (r × n)) × r))`,
    /// `I_w⁻¹ = R I⁻¹ Rᵀ` (Baraff's notes, "Nonpenetration constraints").
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] for a half-extent that is not positive, a restitution outside `[0, 1]`, a
    /// negative friction, or a height that is not finite; nothing changes then.
    pub fn collide_with_ground(&mut self, half: DVec3, ground: Ground) -> Result<usize, AnimError> {
        for (name, v) in [("half.x", half.x), ("half.y", half.y), ("half.z", half.z)] {
            positive(name, v)?;
        }
        if !(ground.restitution.is_finite() && (0.0..=1.0).contains(&ground.restitution)) {
            return Err(AnimError::OutOfRange { name: "restitution", value: ground.restitution, range: "[0, 1]" });
        }
        if !(ground.friction.is_finite() && (0.0..=10.0).contains(&ground.friction)) {
            return Err(AnimError::OutOfRange { name: "friction", value: ground.friction, range: "[0, 10]" });
        }
        if !(ground.height.is_finite() && ground.height.abs() <= MAX_STATE) {
            return Err(AnimError::OutOfRange { name: "height", value: ground.height, range: "[-1e12, 1e12]" });
        }
        let n = DVec3::Y;
        let r = self.r;
        let arms: Vec<DVec3> = (0..8)
            .map(|c| {
                r * DVec3::new(
                    if c & 1 == 0 { -half.x } else { half.x },
                    if c & 2 == 0 { -half.y } else { half.y },
                    if c & 4 == 0 { -half.z } else { half.z },
                )
            })
            .collect();
        let touching: Vec<usize> = (0..8).filter(|&c| self.position.y + arms[c].y < ground.height).collect();
        if touching.is_empty() {
            return Ok(0);
        }
        let inv_inertia = |v: DVec3| r * ((r.transpose() * v) / self.inertia);
        let corner_velocity = |b: &Self, arm: DVec3| b.velocity() + b.angular_velocity().cross(arm);
        // Each corner's target normal speed, from its speed before any impulse of this call.
        let target: Vec<f64> = touching
            .iter()
            .map(|&c| {
                let vn = corner_velocity(self, arms[c]).dot(n);
                if vn < -RESTING_SPEED { -ground.restitution * vn } else { 0.0 }
            })
            .collect();
        let mut accumulated = vec![0.0; touching.len()];
        let mut friction = vec![DVec3::ZERO; touching.len()];
        for _ in 0..CONTACT_PASSES {
            for (k, &c) in touching.iter().enumerate() {
                let arm = arms[c];
                let vc = corner_velocity(self, arm);
                let vn = vc.dot(n);
                let effective = 1.0 / self.mass + n.dot(inv_inertia(arm.cross(n)).cross(arm));
                let new_total = (accumulated[k] + (target[k] - vn) / effective).max(0.0);
                let j = new_total - accumulated[k];
                accumulated[k] = new_total;
                self.momentum += n * j;
                self.angular_momentum += arm.cross(n * j);
                // Friction against the sliding at this corner: an impulse accumulated per corner, its length
                // kept within μ times the corner's normal impulse (Coulomb's cone).
                let vc = corner_velocity(self, arm);
                let slide = vc - n * vc.dot(n);
                let speed = slide.length();
                if speed > 1e-12 {
                    let t = slide / speed;
                    let effective_t = 1.0 / self.mass + t.dot(inv_inertia(arm.cross(t)).cross(arm));
                    let mut total = friction[k] - t * (speed / effective_t);
                    let limit = ground.friction * accumulated[k];
                    if total.length() > limit {
                        total = total.normalize_or_zero() * limit;
                    }
                    let delta = total - friction[k];
                    friction[k] = total;
                    self.momentum += delta;
                    self.angular_momentum += arm.cross(delta);
                }
            }
        }
        let depth = touching.iter().map(|&c| ground.height - (self.position.y + arms[c].y)).fold(0.0, f64::max);
        self.position.y += depth;
        Ok(touching.len())
    }
}

/// The period of the body-frame angular velocity of a torque-free body (Landau & Lifshitz, *Mechanics*,
/// §37): with principal moments `I₁ < I₂ < I₃` (any order is sorted here), energy `E` and `‖L‖²`,
/// `T = 4 K(k) / √((I₃ − I₂)(L² − 2E I₁) / (I₁ I₂ I₃))`, `k² = (I₂ − I₁)(2E I₃ − L²) / ((I₃ − I₂)(L² − 2E I₁))`
/// for `L² > 2E I₂` (indices 1 and 3 swapped for `L² < 2E I₂`). `K` is the complete elliptic integral of
/// the first kind, by the arithmetic–geometric mean.
///
/// A symmetric top (two equal moments `I⊥`, the third `I∥`; §33) has ω turn uniformly about its symmetry
/// axis at `Ω = ω∥ (I∥ − I⊥) / I⊥`, with `ω∥² = (L² − 2E I⊥) / (I∥ (I∥ − I⊥))`: `T = 2π / |Ω|`, the limit
/// of the general formula as two moments meet. `None` on the separatrix `L² = 2E I₂` (an infinite period),
/// for a spin that does not precess (three equal moments, or a top turning about an axis across its
/// symmetry axis), or for a body at rest.
///
/// For a spin near the intermediate axis this is the time between two flips of that axis and back (the
/// Dzhanibekov effect): twice the interval between flips.
#[must_use]
pub fn torque_free_period(inertia: DVec3, energy: f64, momentum_squared: f64) -> Option<f64> {
    let mut i = inertia.to_array();
    i.sort_by(f64::total_cmp);
    let [mut i1, i2, mut i3] = i;
    let (e2, l2) = (2.0 * energy, momentum_squared);
    if e2.is_nan() || e2 <= 0.0 || i1 == i3 {
        return None;
    }
    if i1 == i2 || i2 == i3 {
        return symmetric_top_period(if i1 == i2 { i1 } else { i3 }, if i1 == i2 { i3 } else { i1 }, e2, l2);
    }
    if l2 < e2 * i2 {
        std::mem::swap(&mut i1, &mut i3);
    }
    let num = (i2 - i1) * (e2 * i3 - l2);
    let den = (i3 - i2) * (l2 - e2 * i1);
    let k2 = num / den;
    if !(0.0..1.0).contains(&k2) {
        return None;
    }
    let rate = ((i3 - i2) * (l2 - e2 * i1) / (i1 * i2 * i3)).sqrt();
    Some(4.0 * elliptic_k(k2) / rate)
}

/// `2π / |Ω|` of a symmetric top with moments `perp` (twice) and `axial`, `2E = e2`, `L² = l2`; `None` when
/// Ω is zero or not a number (no precession).
fn symmetric_top_period(perp: f64, axial: f64, e2: f64, l2: f64) -> Option<f64> {
    let axial_w2 = (l2 - e2 * perp) / (axial * (axial - perp));
    let precession = axial_w2.max(0.0).sqrt() * (axial - perp).abs() / perp;
    (precession > 0.0 && precession.is_finite()).then(|| std::f64::consts::TAU / precession)
}

/// `K(k) = π / (2 AGM(1, √(1 − k²)))` for `0 ≤ k² < 1`.
fn elliptic_k(k2: f64) -> f64 {
    let (mut a, mut b) = (1.0f64, (1.0 - k2).sqrt());
    // The AGM converges quadratically: 1e-15 relative after 6 rounds from k² = 0.999999; 40 bounds it.
    for _ in 0..40 {
        if (a - b).abs() <= 1e-16 * a {
            break;
        }
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    std::f64::consts::FRAC_PI_2 / a
}
