//! Euler angles: the lecture's yaw/pitch/roll (slides 10–12), all 24 axis orders, the aviation convention,
//! angle wrapping, the equivalent triple and gimbal lock.
//!
//! The lecture's convention (Buss, *3D Computer Graphics*, XII.1): yaw `θy` about y, pitch `θp` about x,
//! roll `θr` about z, composed as `R = R_yaw · R_pitch · R_roll` (moving axes: yaw first; fixed axes: roll
//! first). A body looks along +z with its top along +y, so positive yaw steers left, positive pitch dips the
//! nose, positive roll dips the right wing (−x).

use crate::{AnimError, quat};
use glam::{DMat3, DQuat, DVec3, EulerRot};
use std::f64::consts::{PI, TAU};

/// `|cos θp|` below which [`mat3_to_ypr`] treats the pose as gimbal-locked (pitch ±90°).
///
/// Then only `θy − θr` (pitch +90°) or `θy + θr` (pitch −90°) is determined, and roll is set to 0.
/// `1e-9` is about 6·10⁻⁸ degrees from the lock: below it yaw's entries `s_y c_p`, `c_y c_p` are within a
/// few million ulps of rounding noise and yaw alone would be meaningless; no pose a student sets with a
/// slider is that close.
pub const GIMBAL_LOCK_EPSILON: f64 = 1e-9;

/// Yaw, pitch and roll in radians, in the lecture's convention.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ypr {
    /// Rotation about y.
    pub yaw: f64,
    /// Rotation about x.
    pub pitch: f64,
    /// Rotation about z.
    pub roll: f64,
}

impl Ypr {
    /// The triple `(yaw, pitch, roll)`.
    #[must_use]
    pub const fn new(yaw: f64, pitch: f64, roll: f64) -> Self {
        Self { yaw, pitch, roll }
    }
}

/// `R_yaw · R_pitch · R_roll`, the matrix of slide 11 (with its misprints corrected, see below).
///
/// Entry by entry, with `s_y = sin θy`, `c_p = cos θp`, …:
/// ```text
/// ⎛ s_y s_p s_r + c_y c_r   s_y s_p c_r − c_y s_r   s_y c_p ⎞
/// ⎜ c_p s_r                 c_p c_r                 −s_p    ⎟
/// ⎝ c_y s_p s_r − s_y c_r   c_y s_p c_r + s_y s_r   c_y c_p ⎠
/// ```
/// The slide prints `s_y s_p c_r − c_y c_p` at (1, 2) and `c_y s_p c_r + s_y c_r` at (3, 2): both are
/// misprints (they make the matrix non-orthogonal); the product of the three rotations gives `c_y s_r`
/// and `s_y s_r` there.
#[must_use]
pub fn ypr_to_mat3(yaw: f64, pitch: f64, roll: f64) -> DMat3 {
    let (sy, cy) = yaw.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (sr, cr) = roll.sin_cos();
    DMat3::from_cols(
        DVec3::new(sy * sp * sr + cy * cr, cp * sr, cy * sp * sr - sy * cr),
        DVec3::new(sy * sp * cr - cy * sr, cp * cr, cy * sp * cr + sy * sr),
        DVec3::new(sy * cp, -sp, cy * cp),
    )
}

/// The unit quaternion of `R_yaw · R_pitch · R_roll`: `q_yaw · q_pitch · q_roll`, with `w ≥ 0` not enforced
/// (it is the product of the three half-angle quaternions as they come).
#[must_use]
pub fn ypr_to_quat(yaw: f64, pitch: f64, roll: f64) -> DQuat {
    let (sy, cy) = (yaw * 0.5).sin_cos();
    let (sp, cp) = (pitch * 0.5).sin_cos();
    let (sr, cr) = (roll * 0.5).sin_cos();
    let qy = DQuat::from_xyzw(0.0, sy, 0.0, cy);
    let qp = DQuat::from_xyzw(sp, 0.0, 0.0, cp);
    let qr = DQuat::from_xyzw(0.0, 0.0, sr, cr);
    quat::mul(quat::mul(qy, qp), qr)
}

/// Yaw, pitch and roll of a rotation matrix, with `pitch ∈ [−π/2, π/2]` and yaw, roll in `(−π, π]`.
///
/// From the entries of [`ypr_to_mat3`] (0-based row, column): `θp = asin(−m₁₂)` (computed as
/// `atan2(−m₁₂, √(m₀₂² + m₂₂²))`, accurate near ±90°) and `θy = atan2(m₀₂, m₂₂)`. Roll is not taken from
/// `atan2(m₁₀, m₁₁)`, whose entries vanish near the lock, but from the sum or difference that stays well
/// defined there: `m₀₀ − m₂₁ = (1 − s_p)·cos(θy + θr)`, `m₀₁ + m₂₀ = (s_p − 1)·sin(θy + θr)` for
/// `θp < 0`, and `m₀₀ + m₂₁ = (1 + s_p)·cos(θy − θr)`, `m₀₁ − m₂₀ = (1 + s_p)·sin(θy − θr)` for `θp ≥ 0`.
/// So whatever rounding does to yaw near the lock, roll compensates and `ypr_to_mat3(mat3_to_ypr(m))`
/// reproduces `m` to rounding everywhere. Continuous in `m` away from the lock.
///
/// At the gimbal lock (`|cos θp| < GIMBAL_LOCK_EPSILON`) yaw and roll turn about the same axis and only
/// `θy + θr` (pitch −90°) or `θy − θr` (pitch +90°) is defined: yaw is that whole turn and roll is 0.
/// `m` should be a rotation; for others the result has no meaning.
#[must_use]
pub fn mat3_to_ypr(m: &DMat3) -> Ypr {
    // glam is column-major: m.col(c)[r] is row r, column c.
    let e = |r: usize, c: usize| m.col(c)[r];
    let cp = e(0, 2).hypot(e(2, 2));
    let pitch = (-e(1, 2)).atan2(cp);
    let locked = cp < GIMBAL_LOCK_EPSILON;
    let yaw = if locked { 0.0 } else { e(0, 2).atan2(e(2, 2)) };
    if pitch < 0.0 {
        let sum = (-(e(0, 1) + e(2, 0))).atan2(e(0, 0) - e(2, 1));
        if locked { Ypr::new(sum, pitch, 0.0) } else { Ypr::new(yaw, pitch, wrap_angle(sum - yaw)) }
    } else {
        let diff = (e(0, 1) - e(2, 0)).atan2(e(0, 0) + e(2, 1));
        if locked { Ypr::new(diff, pitch, 0.0) } else { Ypr::new(yaw, pitch, wrap_angle(yaw - diff)) }
    }
}

/// Yaw, pitch and roll of a quaternion (normalised first), as [`mat3_to_ypr`] of its matrix.
///
/// # Errors
/// [`AnimError::ZeroQuaternion`] for a zero quaternion.
pub fn quat_to_ypr(q: DQuat) -> Result<Ypr, AnimError> {
    let q = quat::normalize(q)?;
    Ok(mat3_to_ypr(&crate::matrix::quat_to_mat3(q)))
}

/// `|cos θp| < epsilon`: yaw and roll act about the same axis (slide 12's gimbal lock).
#[must_use]
pub fn is_gimbal_locked(pitch: f64, epsilon: f64) -> bool {
    pitch.cos().abs() < epsilon
}

/// The other triple of the same rotation (slide 12): `(θy + 180°, 180° − θp, θr + 180°)`, wrapped into
/// `(−π, π]`. The slide writes `θy ± 180°, −θp ± 180°, θr ± 180°`; any choice of the signs gives the
/// same rotation, this one keeps each angle in range.
#[must_use]
pub fn equivalent_ypr(a: Ypr) -> Ypr {
    Ypr::new(wrap_angle(a.yaw + PI), wrap_angle(PI - a.pitch), wrap_angle(a.roll + PI))
}

/// `a` wrapped into `(−π, π]`.
#[must_use]
pub fn wrap_angle(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(TAU) - PI;
    // rem_euclid gives [0, 2π), so w ∈ [−π, π); move −π to π.
    if w <= -PI { w + TAU } else { w }
}

/// Naive angle interpolation `(1 − t)·a + t·b`: from 170° to −170° it turns 340° through 0°.
#[must_use]
pub fn lerp_angle_naive(a: f64, b: f64, t: f64) -> f64 {
    a + (b - a) * t
}

/// Wrap-aware angle interpolation: the short way, through ±180° when that is shorter
/// (170° → −170° turns 20°, like 170° → 190°). At exactly 180° apart it turns positively.
/// The result is not wrapped: it runs continuously from `a` to `a + wrap_angle(b − a)`.
#[must_use]
pub fn lerp_angle_shortest(a: f64, b: f64, t: f64) -> f64 {
    a + wrap_angle(b - a) * t
}

/// Component-wise naive interpolation of two triples (the "Euler interpolation" of slide 12).
#[must_use]
pub fn lerp_ypr(a: Ypr, b: Ypr, t: f64) -> Ypr {
    Ypr::new(
        lerp_angle_naive(a.yaw, b.yaw, t),
        lerp_angle_naive(a.pitch, b.pitch, t),
        lerp_angle_naive(a.roll, b.roll, t),
    )
}

/// An axis order and kind for the general Euler angles: 12 sequences, each intrinsic or extrinsic.
///
/// Intrinsic `XYZ` means `R = R_x(a) · R_y(b) · R_z(c)` (rotate about x, then about the moved y, then the
/// twice-moved z); extrinsic `XYZ` applies the same rotations about the fixed axes, which is
/// `R = R_z(c) · R_y(b) · R_x(a)`. The lecture's yaw/pitch/roll is intrinsic `YXZ` (= extrinsic `ZXY` read
/// backwards).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerOrder {
    /// The three axes in the order they are named, 0 = x, 1 = y, 2 = z; consecutive axes differ.
    pub axes: [u8; 3],
    /// `true` for rotations about the moving (body) axes.
    pub intrinsic: bool,
}

impl EulerOrder {
    /// The lecture's yaw, pitch, roll.
    pub const YPR: Self = Self { axes: [1, 0, 2], intrinsic: true };

    /// The order of `axes` (0 = x, 1 = y, 2 = z), or `None` unless they are three valid axes with no two
    /// consecutive ones equal (the 12 sequences).
    #[must_use]
    pub fn new(axes: [u8; 3], intrinsic: bool) -> Option<Self> {
        let order = Self { axes, intrinsic };
        order.is_valid().then_some(order)
    }

    /// Whether the (public) fields name one of the 12 sequences: axes below 3, consecutive ones different.
    #[must_use]
    pub fn is_valid(&self) -> bool {
        let [a, b, c] = self.axes;
        a < 3 && b < 3 && c < 3 && a != b && b != c
    }

    /// All 24: the 6 Tait–Bryan and 6 proper-Euler sequences, intrinsic and extrinsic.
    #[must_use]
    pub fn all() -> Vec<Self> {
        let mut v = Vec::with_capacity(24);
        for intrinsic in [true, false] {
            for a in 0..3u8 {
                for b in 0..3u8 {
                    for c in 0..3u8 {
                        if a != b && b != c {
                            v.push(Self { axes: [a, b, c], intrinsic });
                        }
                    }
                }
            }
        }
        v
    }

    /// The name, e.g. `"YXZ"` with `" (intrinsic)"` or `" (extrinsic)"`.
    #[must_use]
    pub fn name(&self) -> String {
        let n: String = self.axes.iter().map(|a| ['X', 'Y', 'Z'][*a as usize]).collect();
        format!("{n} ({})", if self.intrinsic { "intrinsic" } else { "extrinsic" })
    }

    fn glam(&self) -> EulerRot {
        use EulerRot::*;
        let table = [
            ([0, 1, 2], XYZ, XYZEx),
            ([0, 2, 1], XZY, XZYEx),
            ([1, 0, 2], YXZ, YXZEx),
            ([1, 2, 0], YZX, YZXEx),
            ([2, 0, 1], ZXY, ZXYEx),
            ([2, 1, 0], ZYX, ZYXEx),
            ([0, 1, 0], XYX, XYXEx),
            ([0, 2, 0], XZX, XZXEx),
            ([1, 0, 1], YXY, YXYEx),
            ([1, 2, 1], YZY, YZYEx),
            ([2, 0, 2], ZXZ, ZXZEx),
            ([2, 1, 2], ZYZ, ZYZEx),
        ];
        let (_, i, e) =
            table.iter().find(|(a, _, _)| *a == self.axes).expect("EulerOrder: not one of the 12 sequences");
        if self.intrinsic { *i } else { *e }
    }

    /// The rotation of angles `(a, b, c)` (radians) about this order's axes, as a unit quaternion.
    ///
    /// # Panics
    /// When the order is not valid ([`EulerOrder::is_valid`]; build orders with [`EulerOrder::new`]).
    #[must_use]
    pub fn to_quat(&self, a: f64, b: f64, c: f64) -> DQuat {
        assert!(self.is_valid(), "EulerOrder::to_quat: axes {:?} are not one of the 12 sequences", self.axes);
        let axis = |i: u8| [DVec3::X, DVec3::Y, DVec3::Z][i as usize];
        let r = |i: usize, angle: f64| DQuat::from_axis_angle(axis(self.axes[i]), angle);
        let (ra, rb, rc) = (r(0, a), r(1, b), r(2, c));
        if self.intrinsic { quat::mul(quat::mul(ra, rb), rc) } else { quat::mul(quat::mul(rc, rb), ra) }
    }

    /// Angles `(a, b, c)` of a unit quaternion in this order, such that `to_quat(a, b, c)` is `±q`.
    /// Middle angle in `[−π/2, π/2]` (Tait–Bryan) or `[0, π]` (proper Euler); at its lock, one of the
    /// outer angles is set to 0.
    ///
    /// # Panics
    /// When the order is not valid ([`EulerOrder::is_valid`]; build orders with [`EulerOrder::new`]).
    #[must_use]
    pub fn from_quat(&self, q: DQuat) -> (f64, f64, f64) {
        assert!(self.is_valid(), "EulerOrder::from_quat: axes {:?} are not one of the 12 sequences", self.axes);
        quat::normalize(q).unwrap_or(q).to_euler(self.glam())
    }
}

impl EulerOrder {
    /// Whether the first and last axes are the same (`ZXZ`, …: proper Euler angles) rather than all three
    /// different (`YXZ`, …: Tait–Bryan angles).
    #[must_use]
    pub fn is_proper(&self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// How far the middle angle `b` is from this order's gimbal lock, where the first and last rotations
    /// turn about one axis and a degree of freedom is lost: `|cos b|` for Tait–Bryan orders (lock at
    /// `b = ±90°`), `|sin b|` for proper Euler orders (lock at `b = 0°` or `180°`). 0 at the lock, 1 farthest.
    #[must_use]
    pub fn lock_distance(&self, b: f64) -> f64 {
        if self.is_proper() { b.sin().abs() } else { b.cos().abs() }
    }

    /// The other triple of the same rotation (slide 12's pair, for any order): `(a + π, π − b, c + π)` for
    /// Tait–Bryan orders, `(a + π, −b, c + π)` for proper Euler orders, each wrapped into `(−π, π]`.
    ///
    /// Intrinsic Tait–Bryan: `R_a(π)·R_b(π − b)·R_c(π) = R_a(π)·R_b(π)·R_c(π)·R_b(b) = R_b(b)`, since
    /// conjugating by a half turn about one axis reverses the other two and `R_x(π)R_y(π)R_z(π) = I`
    /// in any order; proper: `R_a(π)·R_b(−b)·R_a(π) = R_b(b)`. Extrinsic orders compose the same three
    /// factors reversed, and the same identities hold.
    #[must_use]
    pub fn equivalent(&self, a: f64, b: f64, c: f64) -> (f64, f64, f64) {
        let pi = core::f64::consts::PI;
        let middle = if self.is_proper() { -b } else { pi - b };
        (wrap_angle(a + pi), wrap_angle(middle), wrap_angle(c + pi))
    }
}

/// The aviation convention of the slide-10 caption: yaw `ψ` positive to the right, pitch `θ` positive nose
/// up, roll `φ` positive right wing down, about axes z forward, x right, y down.
///
/// As a rotation of the same body in the lecture's world this is `R_y(−ψ) · R_x(−θ) · R_z(φ)`:
/// the lecture's triple is `(−ψ, −θ, φ)`.
#[must_use]
pub fn ypr_from_aviation(yaw_right: f64, pitch_up: f64, roll_right_down: f64) -> Ypr {
    Ypr::new(-yaw_right, -pitch_up, roll_right_down)
}

/// The inverse of [`ypr_from_aviation`]: `(ψ, θ, φ) = (−θy, −θp, θr)`.
#[must_use]
pub fn ypr_to_aviation(a: Ypr) -> (f64, f64, f64) {
    (-a.yaw, -a.pitch, a.roll)
}

/// The orientations of the three gimbal rings that realise a yaw/pitch/roll triple, outermost first
/// (slide 12): the yaw ring turns about the world's y, the pitch ring inside it about the yaw ring's x, the
/// roll ring inside that about the pitch ring's z (which is the body's z).
///
/// Each is the rotation of a ring drawn in its own xy-plane about its own z axis, turned so that its z is
/// the ring's axis: `yaw ring = R_yaw · R_x(−90°)`, `pitch ring = R_yaw · R_pitch · R_y(90°)`,
/// `roll ring = R_yaw · R_pitch · R_roll`. At the gimbal lock (`cos pitch = 0`) the roll ring's axis lies
/// along the yaw ring's axis: two rings turn about one axis and a degree of freedom is lost.
#[must_use]
pub fn gimbal_rings(a: Ypr) -> [DQuat; 3] {
    let to_y = DQuat::from_rotation_x(-core::f64::consts::FRAC_PI_2);
    let to_x = DQuat::from_rotation_y(core::f64::consts::FRAC_PI_2);
    [
        crate::quat::mul(ypr_to_quat(a.yaw, 0.0, 0.0), to_y),
        crate::quat::mul(ypr_to_quat(a.yaw, a.pitch, 0.0), to_x),
        ypr_to_quat(a.yaw, a.pitch, a.roll),
    ]
}
