//! Joint limits: a hinge (one axis, an angle range) and a ball joint (a cone for the swing, a range for
//! the twist), on the swing–twist decomposition of a local rotation.
//!
//! Any rotation `q` splits about a unit axis `a` into `q = swing · twist`, where `twist` turns about `a`
//! and `swing` about an axis perpendicular to `a`: `twist = normalize(w, (v·a) a)` for `q = (w, v)`, and
//! `swing = q · twist*`. The twist is the part of `q` that spins a bone lying along `a` about itself;
//! the swing is the part that points it elsewhere.

use crate::{AnimError, quat};
use glam::{DQuat, DVec3};
use std::f64::consts::PI;

/// Below this norm of `(w, (v·a) a)` the twist is undefined: `q` is a half turn about an axis
/// perpendicular to `a` (`w = 0`, `v ⟂ a`), every twist is as right as another, and the identity is used.
pub const TWIST_UNDEFINED_EPSILON: f64 = 1e-12;

/// How a joint's local rotation may turn, relative to the rest pose (the identity).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointLimit {
    /// Any rotation (a ball joint without limits).
    Free,
    /// Only about `axis` (in the parent's frame, unit), by an angle in `[min, max]` ⊂ `[−π, π]`.
    Hinge {
        /// The hinge's axis, in the parent's frame.
        axis: DVec3,
        /// Smallest angle, radians.
        min: f64,
        /// Largest angle, radians.
        max: f64,
    },
    /// A ball joint: the swing away from `axis` (the bone's rest direction, in the parent's frame) at most
    /// `cone` (in `[0, π]`), the twist about `axis` in `[twist_min, twist_max]` ⊂ `[−π, π]`.
    Ball {
        /// The bone's rest direction, in the parent's frame.
        axis: DVec3,
        /// The cone's half-angle, radians.
        cone: f64,
        /// Smallest twist, radians.
        twist_min: f64,
        /// Largest twist, radians.
        twist_max: f64,
    },
}

/// `q = swing · twist` about the unit axis `axis`; both unit quaternions. `q` must be unit.
#[must_use]
pub fn swing_twist(q: DQuat, axis: DVec3) -> (DQuat, DQuat) {
    let v = DVec3::new(q.x, q.y, q.z);
    let p = axis * v.dot(axis);
    let raw = DQuat::from_xyzw(p.x, p.y, p.z, q.w);
    let n = raw.length();
    // A half turn about an axis ⟂ `axis`: no twist to speak of (see TWIST_UNDEFINED_EPSILON).
    let twist = if n < TWIST_UNDEFINED_EPSILON { DQuat::IDENTITY } else { raw / n };
    ((q * twist.conjugate()).normalize(), twist)
}

/// The signed angle, in `[−π, π]`, of a rotation `q` about the unit axis `axis` (`q`'s twist about it).
#[must_use]
pub fn twist_angle(q: DQuat, axis: DVec3) -> f64 {
    let (_, t) = swing_twist(q, axis);
    let t = if t.w < 0.0 { -t } else { t };
    2.0 * DVec3::new(t.x, t.y, t.z).dot(axis).atan2(t.w)
}

/// The angle, in `[0, π]`, by which `q` turns the direction `axis` (its swing away from it).
#[must_use]
pub fn swing_angle(q: DQuat, axis: DVec3) -> f64 {
    let (s, _) = swing_twist(q, axis);
    2.0 * DVec3::new(s.x, s.y, s.z).length().atan2(s.w.abs())
}

fn check_range(name: &'static str, lo: f64, hi: f64) -> Result<(), AnimError> {
    for v in [lo, hi] {
        if !(-PI..=PI).contains(&v) {
            return Err(AnimError::OutOfRange { name, value: v, range: "[−π, π]" });
        }
    }
    if lo > hi {
        return Err(AnimError::EmptyInterval { u0: lo, u1: hi });
    }
    Ok(())
}

impl JointLimit {
    /// The same limit with its axis normalised, or why it is not one.
    ///
    /// # Errors
    /// [`AnimError::ZeroVector`] for a zero or non-finite axis; [`AnimError::OutOfRange`] for an angle
    /// outside `[−π, π]` (a cone outside `[0, π]`); [`AnimError::EmptyInterval`] for `min > max`.
    pub fn validate(self) -> Result<Self, AnimError> {
        let unit = |a: DVec3| {
            if a.is_finite() { quat::unit_vector(a, quat::ZERO_AXIS_EPSILON) } else { None }
                .ok_or(AnimError::ZeroVector)
        };
        Ok(match self {
            Self::Free => Self::Free,
            Self::Hinge { axis, min, max } => {
                check_range("min, max", min, max)?;
                Self::Hinge { axis: unit(axis)?, min, max }
            }
            Self::Ball { axis, cone, twist_min, twist_max } => {
                if !(0.0..=PI).contains(&cone) {
                    return Err(AnimError::OutOfRange { name: "cone", value: cone, range: "[0, π]" });
                }
                check_range("twistMin, twistMax", twist_min, twist_max)?;
                Self::Ball { axis: unit(axis)?, cone, twist_min, twist_max }
            }
        })
    }

    /// The rotation nearest `q` (unit) that the limit allows, by clamping each part of the swing–twist
    /// decomposition: a hinge keeps only the twist about its axis, clamped; a ball joint shortens a swing
    /// past the cone to the cone's edge (about the same axis) and clamps the twist.
    #[must_use]
    pub fn apply(&self, q: DQuat) -> DQuat {
        match *self {
            Self::Free => q,
            Self::Hinge { axis, min, max } => {
                let a = twist_angle(q, axis).clamp(min, max);
                DQuat::from_axis_angle(axis, a)
            }
            Self::Ball { axis, cone, twist_min, twist_max } => {
                let (swing, _) = swing_twist(q, axis);
                let swing = if swing.w < 0.0 { -swing } else { swing };
                let sv = DVec3::new(swing.x, swing.y, swing.z);
                let s_angle = 2.0 * sv.length().atan2(swing.w);
                let swing = if s_angle > cone {
                    // sv ≠ 0 here: s_angle > cone ≥ 0.
                    DQuat::from_axis_angle(sv.normalize(), cone)
                } else {
                    swing
                };
                let t = twist_angle(q, axis).clamp(twist_min, twist_max);
                (swing * DQuat::from_axis_angle(axis, t)).normalize()
            }
        }
    }

    /// Whether `q` is within the limit, to `tolerance` radians.
    #[must_use]
    pub fn contains(&self, q: DQuat, tolerance: f64) -> bool {
        quat::rotation_angle_between(self.apply(q), q) <= tolerance
    }
}
