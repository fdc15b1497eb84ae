//! A box's contact with a horizontal ground: sequential impulses with friction, after a step.

use super::{RigidBody, STATE_RANGE, positive};
use crate::AnimError;
use crate::bounds::out_of_range;
use glam::DVec3;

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
            return Err(out_of_range("restitution", ground.restitution, "[0, 1]"));
        }
        if !(ground.friction.is_finite() && (0.0..=10.0).contains(&ground.friction)) {
            return Err(out_of_range("friction", ground.friction, "[0, 10]"));
        }
        if !crate::stepping::is_sound(ground.height) {
            return Err(out_of_range("height", ground.height, STATE_RANGE));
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
