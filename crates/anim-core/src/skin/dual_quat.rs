//! Unit dual quaternions: a rigid transform (rotation and translation) as one algebraic object,
//! `q̂ = r + ε d` with `ε² = 0`, for dual-quaternion skinning (Kavan, Collins, Žára and O'Sullivan,
//! "Geometric Skinning with Approximate Dual Quaternion Blending", 2008).
//!
//! - From a rotation `r` (unit) and a translation `t`: `q̂ = r + ε ½ t r`, with `t` the pure quaternion
//!   `(0, t)`; the transform is `x ↦ r x r* + t`.
//! - Product: `(r₁ + ε d₁)(r₂ + ε d₂) = r₁r₂ + ε (r₁d₂ + d₁r₂)` — the transform of `q̂₂` first, then `q̂₁`'s,
//!   as for rotation quaternions and matrices.
//! - Unit: `‖r‖ = 1` and `r · d = 0` (as 4-vectors). A blend `Σ wᵢ q̂ᵢ` is not unit; [`DualQuat::normalize`]
//!   divides by `‖r‖` and removes the part of `d` along `r`, the nearest unit dual quaternion.
//! - Translation back: `t = 2 d r*` (its vector part; its scalar part is `2 r·d = 0` for a unit one).
//! - Screw (Chasles): every rigid motion is a turn by `θ` about a line (direction `l`, moment `m = p × l` for
//!   any point `p` on it) and a slide `d` along it: `r = (cos θ/2, l sin θ/2)`,
//!   `d = (−d/2 sin θ/2, m sin θ/2 + l d/2 cos θ/2)`.

use glam::{DMat4, DQuat, DVec3};

/// A dual quaternion `real + ε dual` (unit when it is a rigid transform).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualQuat {
    /// The rotation part `r`.
    pub real: DQuat,
    /// The dual part `d = ½ t r` for a translation `t`.
    pub dual: DQuat,
}

/// The screw parameters of a rigid transform (see the module's documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Screw {
    /// The turn, radians, in `[0, π]` (the axis chosen so that it is not negative).
    pub angle: f64,
    /// The slide along the axis.
    pub pitch: f64,
    /// The axis's direction (unit); for a pure translation, the translation's direction; zero for the
    /// identity.
    pub axis: DVec3,
    /// The axis's moment `p × axis` for any point `p` on it (zero for a pure translation or the identity).
    pub moment: DVec3,
}

/// Below this `sin θ/2` the turn is treated as none: a pure translation, whose axis is its direction.
/// (At `1e-12` the line's moment, divided by it, would carry the rounding of `d` magnified 10¹².)
const NO_TURN: f64 = 1e-9;

impl DualQuat {
    /// The identity transform.
    pub const IDENTITY: Self = Self { real: DQuat::IDENTITY, dual: DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0) };

    /// The transform `x ↦ r x r* + t`; `r` must be a unit quaternion.
    #[must_use]
    pub fn from_rotation_translation(r: DQuat, t: DVec3) -> Self {
        Self { real: r, dual: DQuat::from_xyzw(t.x, t.y, t.z, 0.0) * r * 0.5 }
    }

    /// The rigid part of a matrix whose upper 3×3 is a rotation (a skinning matrix without scale).
    #[must_use]
    pub fn from_mat4(m: &DMat4) -> Self {
        let (_, r, t) = m.to_scale_rotation_translation();
        Self::from_rotation_translation(r, t)
    }

    /// The rotation `r`.
    #[must_use]
    pub fn rotation(&self) -> DQuat {
        self.real
    }

    /// The translation `t = 2 d r*` (vector part).
    #[must_use]
    pub fn translation(&self) -> DVec3 {
        let t = self.dual * self.real.conjugate() * 2.0;
        DVec3::new(t.x, t.y, t.z)
    }

    /// `self · other`: `other`'s transform first, then `self`'s.
    #[must_use]
    pub fn mul(&self, other: &Self) -> Self {
        Self { real: self.real * other.real, dual: self.real * other.dual + self.dual * other.real }
    }

    /// The inverse transform (for a unit dual quaternion: the conjugate `r* + ε d*`).
    #[must_use]
    pub fn inverse(&self) -> Self {
        Self { real: self.real.conjugate(), dual: self.dual.conjugate() }
    }

    /// `w·self` (a term of a blend).
    #[must_use]
    pub fn scale(&self, w: f64) -> Self {
        Self { real: self.real * w, dual: self.dual * w }
    }

    /// `self + other` (a blend's sum).
    #[must_use]
    pub fn add(&self, other: &Self) -> Self {
        Self { real: self.real + other.real, dual: self.dual + other.dual }
    }

    /// The nearest unit dual quaternion: `r/‖r‖ + ε (d/‖r‖ − (r̂·d/‖r‖) r̂)`. None when `‖r‖` is zero or not
    /// finite (a blend of opposite rotations that cancel: nothing to normalise).
    #[must_use]
    pub fn normalize(&self) -> Option<Self> {
        let n = self.real.length();
        if !(n.is_finite() && n > 0.0) {
            return None;
        }
        let real = self.real / n;
        let dual = self.dual / n;
        Some(Self { real, dual: dual - real * real.dot(dual) })
    }

    /// The point `p` transformed: `r p r* + t` (for a unit dual quaternion).
    #[must_use]
    pub fn transform_point(&self, p: DVec3) -> DVec3 {
        self.real * p + self.translation()
    }

    /// The direction `v` turned (a normal): `r v r*`.
    #[must_use]
    pub fn transform_vector(&self, v: DVec3) -> DVec3 {
        self.real * v
    }

    /// The same transform as a matrix.
    #[must_use]
    pub fn to_mat4(&self) -> DMat4 {
        DMat4::from_rotation_translation(self.real, self.translation())
    }

    /// The screw parameters (for a unit dual quaternion; see the module's documentation).
    #[must_use]
    pub fn screw(&self) -> Screw {
        // The hemisphere with w ≥ 0: the angle in [0, π] (q̂ and −q̂ are one transform).
        let (r, d) = if self.real.w < 0.0 { (-self.real, -self.dual) } else { (self.real, self.dual) };
        let v = DVec3::new(r.x, r.y, r.z);
        let s = v.length();
        if s < NO_TURN {
            // No turn: a slide along the translation (or nothing at all).
            let t = self.translation();
            let len = t.length();
            let axis = if len > 0.0 { t / len } else { DVec3::ZERO };
            return Screw { angle: 0.0, pitch: len, axis, moment: DVec3::ZERO };
        }
        let angle = 2.0 * s.atan2(r.w);
        let axis = v / s;
        let pitch = -2.0 * d.w / s;
        let moment = (DVec3::new(d.x, d.y, d.z) - axis * (pitch * 0.5 * r.w)) / s;
        Screw { angle, pitch, axis, moment }
    }
}
