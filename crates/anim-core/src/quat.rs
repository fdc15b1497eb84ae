//! The quaternion algebra of slides 13–16, on any quaternion (unit or not).
//!
//! `q = q0 + q1·i + q2·j + q3·k` is written `[w, x, y, z] = [q0, q1, q2, q3]`, scalar first as on the slides.
//! glam's [`DQuat`] stores the same numbers as `x, y, z, w`; [`from_wxyz`] and [`to_wxyz`] convert.
//! glam's own `inverse` and `Mul` assume unit quaternions in places; the functions here do not.

use crate::AnimError;
use glam::{DQuat, DVec3};

/// Below this norm a quaternion counts as zero: it has no inverse and no direction. (Defined beside the
/// error that quotes it, so that `error` imports no other module.)
pub use crate::error::ZERO_NORM_EPSILON;

/// Below this length an axis counts as zero and has no direction.
pub const ZERO_AXIS_EPSILON: f64 = 1e-300;

/// The quaternion `w + x·i + y·j + z·k` from its components, scalar first.
#[inline]
#[must_use]
pub fn from_wxyz(q: [f64; 4]) -> DQuat {
    DQuat::from_xyzw(q[1], q[2], q[3], q[0])
}

/// The components of `q`, scalar first: `[w, x, y, z]`.
#[inline]
#[must_use]
pub fn to_wxyz(q: DQuat) -> [f64; 4] {
    [q.w, q.x, q.y, q.z]
}

/// The pure quaternion `v1·i + v2·j + v3·k`: ℝ³ inside the quaternions (slide 14).
#[inline]
#[must_use]
pub fn from_vector(v: DVec3) -> DQuat {
    DQuat::from_xyzw(v.x, v.y, v.z, 0.0)
}

/// `a + b`, component-wise.
#[inline]
#[must_use]
pub fn add(a: DQuat, b: DQuat) -> DQuat {
    a + b
}

/// `a − b`, component-wise.
#[inline]
#[must_use]
pub fn sub(a: DQuat, b: DQuat) -> DQuat {
    a - b
}

/// `s·q`: a real number times a quaternion (ℝ inside the quaternions commutes with everything).
#[inline]
#[must_use]
pub fn scale(q: DQuat, s: f64) -> DQuat {
    q * s
}

/// The Hamilton product `a·b`, by the table `i² = j² = k² = −1, ij = k, jk = i, ki = j` (slide 14).
///
/// Not commutative: `ij = k` but `ji = −k`. Exact for any quaternions, unit or not.
#[inline]
#[must_use]
pub fn mul(a: DQuat, b: DQuat) -> DQuat {
    let (a0, a1, a2, a3) = (a.w, a.x, a.y, a.z);
    let (b0, b1, b2, b3) = (b.w, b.x, b.y, b.z);
    DQuat::from_xyzw(
        a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
        a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
        a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
        a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
    )
}

/// The conjugate `q* = q0 − q1·i − q2·j − q3·k`.
#[inline]
#[must_use]
pub fn conj(q: DQuat) -> DQuat {
    DQuat::from_xyzw(-q.x, -q.y, -q.z, q.w)
}

/// The norm `‖q‖ = √(q0² + q1² + q2² + q3²)`, computed without overflow or underflow of the squares.
#[inline]
#[must_use]
pub fn norm(q: DQuat) -> f64 {
    q.x.hypot(q.y).hypot(q.z.hypot(q.w))
}

/// The inverse `q⁻¹ = q* / ‖q‖²`, so that `q·q⁻¹ = q⁻¹·q = 1`.
///
/// # Errors
/// [`AnimError::ZeroQuaternion`] when `‖q‖ < ZERO_NORM_EPSILON`.
pub fn inverse(q: DQuat) -> Result<DQuat, AnimError> {
    let n = norm(q);
    if n.is_nan() || n < ZERO_NORM_EPSILON {
        return Err(AnimError::ZeroQuaternion);
    }
    // Divide twice by n rather than once by n², so that tiny and huge norms do not under/overflow.
    Ok(conj(q) * (1.0 / n) * (1.0 / n))
}

/// `q / ‖q‖`, for every finite non-zero `q`: also when `‖q‖` itself is beyond `f64` (components near
/// `±1.8e308`, whose norm overflows), by dividing by the largest component first.
///
/// # Errors
/// [`AnimError::ZeroQuaternion`] when `‖q‖ < ZERO_NORM_EPSILON`.
pub fn normalize(q: DQuat) -> Result<DQuat, AnimError> {
    let n = norm(q);
    if n.is_nan() || n < ZERO_NORM_EPSILON {
        return Err(AnimError::ZeroQuaternion);
    }
    // Overflowed norm: q / max|qᵢ| has norm in [1, 2], and the same direction.
    if n.is_infinite() {
        let q = q / glam::DVec4::from(q).abs().max_element();
        return Ok(q * (1.0 / norm(q)));
    }
    Ok(q * (1.0 / n))
}

/// `v / ‖v‖` for every finite `v` whose length is at least `min_length`, also when `‖v‖` overflows
/// (components near `±1.8e308`): the largest component is divided out first. `None` below `min_length`.
#[must_use]
pub fn unit_vector(v: DVec3, min_length: f64) -> Option<DVec3> {
    let m = v.abs().max_element();
    // 0/0 and NaN: no direction.
    if m.is_nan() || m == 0.0 {
        return None;
    }
    let s = v / m;
    let len = s.length();
    if (len * m).is_nan() || len * m < min_length {
        return None;
    }
    Some(s / len)
}

/// The unit quaternion of the rotation by `angle` (radians, right-hand rule) about `axis` (slide 13):
/// `q = (cos θ/2, sin θ/2 · u)` with `u = axis / ‖axis‖`.
///
/// Any angle is accepted; `angle + 2π` gives `−q`, the same rotation.
///
/// # Errors
/// [`AnimError::ZeroVector`] when `‖axis‖ < ZERO_AXIS_EPSILON`.
pub fn from_axis_angle(axis: DVec3, angle: f64) -> Result<DQuat, AnimError> {
    let u = unit_vector(axis, ZERO_AXIS_EPSILON).ok_or(AnimError::ZeroVector)?;
    let (s, c) = (angle * 0.5).sin_cos();
    Ok(DQuat::from_xyzw(u.x * s, u.y * s, u.z * s, c))
}

/// The axis and angle of a quaternion, as on slide 13: `θ = 2·arccos q0`, `u = (q1, q2, q3) / sin(θ/2)`.
///
/// `q` is normalised first, so any non-zero quaternion is accepted. The angle lies in `[0, 2π]`
/// (`−q` gives `2π − θ` about `−u`, which is the same rotation). It is computed as `2·atan2(‖(q1,q2,q3)‖, q0)`,
/// which equals `2·arccos q0` but keeps full precision near 0 and 2π, where `arccos` loses half its digits.
///
/// When the angle is 0 or 2π (`(q1, q2, q3) = 0`, the identity rotation) every axis is right;
/// the x axis `(1, 0, 0)` is returned.
///
/// # Errors
/// [`AnimError::ZeroQuaternion`] when `‖q‖ < ZERO_NORM_EPSILON`.
pub fn to_axis_angle(q: DQuat) -> Result<(DVec3, f64), AnimError> {
    let q = normalize(q)?;
    let v = DVec3::new(q.x, q.y, q.z);
    let s = v.length();
    let angle = 2.0 * s.atan2(q.w);
    // The identity: sin(θ/2) = 0, the slide's division by √(1 − q0²) is 0/0.
    if s == 0.0 {
        return Ok((DVec3::X, angle));
    }
    Ok((v / s, angle))
}

/// The rotation vector `θ·u` of a rotation (the "scaled axis", the log map doubled): `θ ∈ [0, π]` about the
/// unit axis `u`, so of `q` and `−q` the one with `w ≥ 0` is read (one rotation, one vector). The angle is
/// `2·atan2(‖v‖, |w|)`, full precision near 0, where `2·arccos w` loses half its digits; the identity gives 0.
/// At `θ = π` both `u` and `−u` are right; the one of `q`'s sign with `w ≥ 0` (or `−q` at `w = 0`'s first
/// non-zero component positive, [`canonical`]) is returned.
///
/// # Errors
/// [`AnimError::ZeroQuaternion`] when `‖q‖ < ZERO_NORM_EPSILON`.
pub fn to_rotation_vector(q: DQuat) -> Result<DVec3, AnimError> {
    let q = canonical(normalize(q)?);
    let v = DVec3::new(q.x, q.y, q.z);
    let s = v.length();
    // The identity: no axis, the zero vector.
    if s == 0.0 {
        return Ok(DVec3::ZERO);
    }
    Ok(v * (2.0 * s.atan2(q.w) / s))
}

/// The rotation of the rotation vector `r = θ·u` (angle `‖r‖` radians about `r`'s direction); the zero vector
/// is the identity. Any length is accepted: `‖r‖ + 2π` is the same rotation (as `−q`).
///
/// A length beyond the largest double (about 1.8e308) has no angle: then the result is NaN.
#[must_use]
pub fn from_rotation_vector(r: DVec3) -> DQuat {
    // ‖r‖ from r over its largest component: r's squares would overflow from about 1e154.
    let big = r.abs().max_element();
    let angle = if big > 0.0 && big.is_finite() { big * (r / big).length() } else { r.length() };
    // Below this the axis is lost in round-off; sin(θ/2)/θ = 1/2 to every digit there (its next term is θ²/48).
    if angle < 1e-8 {
        return DQuat::from_xyzw(r.x * 0.5, r.y * 0.5, r.z * 0.5, 1.0).normalize();
    }
    let (s, c) = (angle * 0.5).sin_cos();
    let u = r / angle;
    DQuat::from_xyzw(u.x * s, u.y * s, u.z * s, c)
}

/// Rotates `v` by `q`: `q·v·q⁻¹` with `v` as the pure quaternion `v1·i + v2·j + v3·k` (slide 16).
///
/// Any non-zero `q` is accepted: its norm cancels in `q·v·q⁻¹`, so `q` and `s·q` rotate alike; it is
/// normalised first (`q⁻¹ = q*` then), so that a huge or tiny `q` cannot overflow the products.
///
/// # Errors
/// [`AnimError::ZeroQuaternion`] when `‖q‖ < ZERO_NORM_EPSILON`.
pub fn rotate(q: DQuat, v: DVec3) -> Result<DVec3, AnimError> {
    let u = normalize(q)?;
    let r = mul(mul(u, from_vector(v)), conj(u));
    Ok(DVec3::new(r.x, r.y, r.z))
}

/// `q` or `−q`, whichever has `w ≥ 0` (for `w = 0`: the first non-zero of x, y, z positive).
///
/// Both are the same rotation; this picks one so that rotations can be compared component by component.
#[must_use]
pub fn canonical(q: DQuat) -> DQuat {
    let key = [q.w, q.x, q.y, q.z].into_iter().find(|c| *c != 0.0).unwrap_or(0.0);
    if key < 0.0 { -q } else { q }
}

/// The angle (radians, in `[0, π]`) of the rotation that takes `a` to `b`: the distance between two
/// orientations, with `q` and `−q` counted as one. Both must be non-zero; they are normalised.
///
/// # Panics
/// In debug builds, when `a` or `b` is zero (norm below [`ZERO_NORM_EPSILON`]): there is no rotation to
/// measure, and release builds would return NaN.
#[must_use]
pub fn rotation_angle_between(a: DQuat, b: DQuat) -> f64 {
    debug_assert!(
        norm(a) >= ZERO_NORM_EPSILON && norm(b) >= ZERO_NORM_EPSILON,
        "rotation_angle_between: a and b must be non-zero quaternions"
    );
    // Zero inputs are the caller's error (see # Panics); `unwrap_or` keeps release builds from panicking.
    let (a, b) = (normalize(a).unwrap_or(a), normalize(b).unwrap_or(b));
    // 2·atan2(‖a − b‖, ‖a + b‖) is the 4D angle accurate at 0 and π; folding picks the shorter of q, −q.
    let d = (a - b).length();
    let s = (a + b).length();
    let half = d.atan2(s).min(s.atan2(d));
    4.0 * half
}

/// The shortest rotation taking the direction of `from` to the direction of `to`, as a unit quaternion:
/// `rotate(from_rotation_arc(a, b), a)` is parallel to `b`.
/// Within [`ANTIPARALLEL_EPSILON`] of opposite (`1 + cos` below it) the directions count as opposite.
///
/// Opposite directions (180°): every axis perpendicular to `from` works; the one from
/// `DVec3::any_orthonormal_vector` is used.
///
/// # Errors
/// [`AnimError::ZeroVector`] when either vector has zero length.
pub fn from_rotation_arc(from: DVec3, to: DVec3) -> Result<DQuat, AnimError> {
    let unit = |v| unit_vector(v, ZERO_AXIS_EPSILON).ok_or(AnimError::ZeroVector);
    let (a, b) = (unit(from)?, unit(to)?);
    let d = a.dot(b);
    // Antiparallel: 1 + d = 0, the half-way vector is undefined; turn 180° about any perpendicular axis.
    if d < -1.0 + ANTIPARALLEL_EPSILON {
        let axis = a.any_orthonormal_vector();
        return Ok(DQuat::from_xyzw(axis.x, axis.y, axis.z, 0.0));
    }
    let c = a.cross(b);
    Ok(DQuat::from_xyzw(c.x, c.y, c.z, 1.0 + d).normalize())
}

/// How close to −1 the cosine of two unit directions must come for [`from_rotation_arc`] to treat them as
/// opposite: there the half-way vector `a + b` has lost its digits (its length is about `√(2(1 + cos))`, so
/// below 1e-12 fewer than 6 of 16 digits are left) and any perpendicular axis is as right as another.
pub const ANTIPARALLEL_EPSILON: f64 = 1e-12;

/// Below this sine of the angle between `up` and `forward`, [`look_rotation`] counts them as parallel: the
/// roll would be fixed by rounding alone (1e-12 rad is far below anything a student can set).
pub const PARALLEL_EPSILON: f64 = 1e-12;

/// The orientation whose +z axis points along `forward` and whose +y axis is as close to `up` as a right
/// angle to `forward` allows (a camera or spaceship "looking at" something with a given "up", slide 8).
///
/// # Errors
/// [`AnimError::ZeroVector`] when `forward` or `up` is zero; [`AnimError::ParallelVectors`] when `up` is
/// parallel to `forward` within [`PARALLEL_EPSILON`] (no unique roll then).
pub fn look_rotation(forward: DVec3, up: DVec3) -> Result<DQuat, AnimError> {
    let f = unit_vector(forward, ZERO_AXIS_EPSILON).ok_or(AnimError::ZeroVector)?;
    let up = unit_vector(up, ZERO_AXIS_EPSILON).ok_or(AnimError::ZeroVector)?;
    // The body's x axis (its left, for the lecture's bodies) is up × forward; zero when they are parallel.
    let c = up.cross(f);
    if c.length() < PARALLEL_EPSILON {
        return Err(AnimError::ParallelVectors);
    }
    // Nearly parallel, the cross product's rounding tilts it out of the plane ⟂ f (by ~1e-16/‖c‖):
    // one Gram–Schmidt step puts it back, so that the matrix, and the quaternion, stay orthonormal.
    let x = (c - f * c.dot(f)).normalize();
    let y = f.cross(x);
    Ok(DQuat::from_mat3(&glam::DMat3::from_cols(x, y, f)))
}

/// The 4D dot product `a·b = a0b0 + a1b1 + a2b2 + a3b3`: for unit quaternions `cos φ`, with `φ` the angle
/// between them on the unit sphere of ℝ⁴ (slide 18). Its sign says which of `b` and `−b` is nearer `a`.
#[must_use]
#[inline]
pub fn dot(a: DQuat, b: DQuat) -> f64 {
    a.dot(b)
}
