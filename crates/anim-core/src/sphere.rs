//! Where a quaternion lives: the unit 3-sphere S³ in ℝ⁴, drawn in three dimensions by stereographic
//! projection (slides 13, 14, 16 and 18).
//!
//! From a pole `P` (a unit quaternion; the usual one is `−1`) each other point `q` of S³ is sent into ℝ³
//! along the line from `P` through `q`. This module first turns the sphere so that the pole becomes `−1`
//! — left multiplication by `−P̄` (`= (−P)⁻¹`), an isometry of ℝ⁴ that keeps S³, its great circles and its
//! great 2-spheres — and then projects from `−1`:
//! ```text
//! σ(w, v) = v / (1 + w),      σ⁻¹(X) = ((1 − |X|²), 2X) / (1 + |X|²).
//! ```
//! The pole's antipode `−P` lands at the origin, the pole itself at infinity. The projection is conformal
//! and takes circles to circles: a great circle (where slerp runs) becomes a circle in ℝ³, or a straight
//! line when it passes through the pole; a great 2-sphere (a "slice" such as the unit quaternions with
//! no `k` part, spanned by 1, i, j) becomes a sphere, or a plane when it passes through the pole. With the
//! pole at `−1`, the pure quaternions (the slice of i, j, k) land on the unit sphere and every slice
//! through 1 on a plane through the origin.

use crate::quat;
use glam::{DQuat, DVec3, DVec4};

/// Within this distance (in ℝ⁴) of the pole a point has no finite image: `project` returns `None`.
/// There `1 + w` of the turned point is below about `(1e-6)²/2`, and the image lies beyond 10⁶.
pub const POLE_DISTANCE: f64 = 1e-6;

/// The pole of the usual projection, `−1`: then `1` lands at the origin and the pure quaternions on the
/// unit sphere.
pub const MINUS_ONE: DQuat = DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0);

/// The isometry of ℝ⁴ that takes `pole` to `−1`: `q ↦ −P̄ q` (left multiplication by a unit quaternion).
fn turn(pole: DQuat) -> DQuat {
    -pole.conjugate()
}

/// `q`'s image in ℝ³ as seen from `pole` (see the module's documentation); `q` and `pole` are normalised
/// first. `None` within [`POLE_DISTANCE`] of the pole, or for a zero or non-finite quaternion.
#[must_use]
pub fn project(q: DQuat, pole: DQuat) -> Option<DVec3> {
    let (q, pole) = (quat::normalize(q).ok()?, quat::normalize(pole).ok()?);
    if DVec4::from(q).distance(DVec4::from(pole)) < POLE_DISTANCE {
        return None;
    }
    let t = turn(pole) * q;
    // 1 + w with the round-off of w near −1 avoided: (1 + w) = |t − (−1)|² / 2 on the unit sphere.
    let denom = 0.5 * DVec4::from(t).distance_squared(DVec4::from(MINUS_ONE));
    Some(DVec3::new(t.x, t.y, t.z) / denom)
}

/// Beyond this distance from the origin `unproject` returns the pole itself: the true point is within
/// `2 / |x|` of it, below 1e-100.
pub const FAR: f64 = 1e100;

/// The point of S³ whose image from `pole` is `x`: `σ⁻¹` and the turn back. Every finite `x` has one; beyond
/// [`FAR`] (or for a non-finite `x`) the pole.
#[must_use]
pub fn unproject(x: DVec3, pole: DQuat) -> DQuat {
    let pole = quat::normalize(pole).unwrap_or(MINUS_ONE);
    // |x|² would overflow, and the point is the pole to every digit.
    if !x.is_finite() || x.length() > FAR {
        return pole;
    }
    let r2 = x.length_squared();
    let s = 1.0 / (1.0 + r2);
    let t = DQuat::from_xyzw(2.0 * x.x * s, 2.0 * x.y * s, 2.0 * x.z * s, (1.0 - r2) * s);
    // The turn's inverse: −P̄ q = t  ⇔  q = −P t.
    -(pole * t)
}

/// `samples` points spread evenly around the whole great circle through the unit quaternions `a` and `b`
/// (the circle slerp runs on), starting at `a` towards `b`; `None` when `b = ±a` (no single circle).
#[must_use]
pub fn great_circle(a: DQuat, b: DQuat, samples: usize) -> Option<Vec<DQuat>> {
    let a = quat::normalize(a).ok()?;
    let b = quat::normalize(b).ok()?;
    // b's part orthogonal to a: with a, an orthonormal basis of the circle's plane.
    let ortho = b - a * quat::dot(a, b);
    let e = quat::normalize(ortho).ok().filter(|_| ortho.length() > 1e-12)?;
    Some(
        (0..samples)
            .map(|k| {
                let (s, c) = (core::f64::consts::TAU * k as f64 / samples as f64).sin_cos();
                a * c + e * s
            })
            .collect(),
    )
}

/// What a great 2-sphere of S³ becomes in ℝ³.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projected {
    /// A sphere: the 2-sphere misses the pole.
    Sphere {
        /// Its centre.
        center: DVec3,
        /// Its radius.
        radius: f64,
    },
    /// A plane through the origin (the image of the pole's antipode, which such a 2-sphere holds too):
    /// the 2-sphere passes through the pole.
    Plane {
        /// Its unit normal.
        normal: DVec3,
    },
}

/// The image from `pole` of the great 2-sphere of unit quaternions orthogonal to `n` (in ℝ⁴): the slice
/// of 1, i, j is `n = k`, of i, j, k is `n = 1`. `None` for a zero `n`.
///
/// Turned, the 2-sphere is `{t : t · m = 0}` with `m = −P̄ n`; on `t = σ⁻¹(X)` that is
/// `m_w (1 − |X|²) + 2 X · m_v = 0`: the plane `X · m_v = 0` when `m_w = 0` (the slice passes through
/// the pole), else the sphere of centre `m_v / m_w` and radius `√(1 + |m_v / m_w|²)`.
#[must_use]
pub fn slice(n: DQuat, pole: DQuat) -> Option<Projected> {
    let n = quat::normalize(n).ok()?;
    let pole = quat::normalize(pole).ok()?;
    let m = turn(pole) * n;
    let v = DVec3::new(m.x, m.y, m.z);
    // A slice within round-off of the pole: its image is the plane (a sphere of radius beyond 1e12).
    if m.w.abs() < 1e-12 {
        return Some(Projected::Plane { normal: v.normalize() });
    }
    let center = v / m.w;
    Some(Projected::Sphere { center, radius: (1.0 + center.length_squared()).sqrt() })
}

/// The image of any point `x` of ℝ⁴ (not only of S³) by the central projection from `pole` onto the 3-space
/// through the origin orthogonal to it: the line from the pole through `x` meets that 3-space at
/// `v / (1 + w)` (`(w, v)` the turned point). On S³ it is [`project`]'s stereographic projection; a straight
/// line of ℝ⁴ — lerp's chord from `q₁` to `q₂`, or the ray from the origin through a chord point to nlerp's
/// point on S³ — becomes a straight line of ℝ³. `pole` is normalised first, `x` is not. `None` for points
/// with no finite image: on (or past) the 3-space through the pole parallel to the target one (`1 + w` below
/// 1e-12, the pole itself among them), non-finite, or so far out that the image passes the largest double.
#[must_use]
pub fn project_point(x: DVec4, pole: DQuat) -> Option<DVec3> {
    let pole = quat::normalize(pole).ok()?;
    if !x.is_finite() {
        return None;
    }
    let t = DVec4::from(turn(pole) * DQuat::from_vec4(x));
    // 1 + w written as (|t + 1|² + 1 − |t|²) / 2: the same number, but on S³ (|t| = 1 to round-off) it keeps
    // the digits that 1 + w loses to cancellation next to the pole. Far from the sphere (|t| beyond 2, where
    // the squares could overflow) there is nothing to cancel, and 1 + w itself is exact enough.
    let r2 = t.length_squared();
    let denom = if r2 < 4.0 { 0.5 * (t.distance_squared(DVec4::from(MINUS_ONE)) + 1.0 - r2) } else { 1.0 + t.w };
    if denom.is_nan() || denom < 1e-12 {
        return None;
    }
    // A point so far out that its image passes the largest double has none either.
    Some(t.truncate() / denom).filter(|v| v.is_finite())
}

/// The path through `points` (in ℝ⁴, in order) as straight segments of ℝ³: the [`project_point`] images of
/// each two consecutive points, kept where both have an image within `radius` of the origin. A path that runs
/// through (or far towards) the pole is so broken into the pieces that can be drawn; sampled densely, a great
/// circle through the pole comes out as the two ends of its line, cut at `radius`.
#[must_use]
pub fn project_segments(points: &[DVec4], pole: DQuat, radius: f64) -> Vec<[DVec3; 2]> {
    let images: Vec<_> = points.iter().map(|&x| project_point(x, pole).filter(|v| v.length() <= radius)).collect();
    images.windows(2).filter_map(|w| Some([w[0]?, w[1]?])).collect()
}
