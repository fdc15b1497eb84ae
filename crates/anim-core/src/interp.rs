//! Interpolation of orientations (slide 18): lerp, nlerp, slerp as on the slide and by the shortest arc, squad.
//!
//! All functions take `t` anywhere on the real line: `t = 0` gives the first quaternion, `t = 1` the second,
//! values outside `[0, 1]` extrapolate along the same curve.

use crate::quat;
use glam::DQuat;

/// Below this 4D angle (radians) between the two quaternions, slerp's weights `sin((1−t)φ)/sin φ` and
/// `sin(tφ)/sin φ` are replaced by their limits `1 − t` and `t`.
///
/// The weights' error from the replacement is about `φ²/6 · t(1−t)`, under 2⁻⁵³ for `φ < 1e-8`, so the
/// fallback changes no digit of an `f64` result; it only avoids the `0/0` at `φ = 0`.
pub const SLERP_PARALLEL_EPSILON: f64 = 1e-8;

/// The raw chord `(1 − t)·a + t·b`, **not** normalised, exactly as the secant in the slide's figure.
///
/// Between two unit quaternions the result is shorter than 1 (at `t = 1/2` between `1` and `i`, `‖q‖ = √2/2`);
/// as a rotation (after normalising) it moves with non-constant speed.
#[inline]
#[must_use]
pub fn lerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
    a * (1.0 - t) + b * t
}

/// The normalised chord `lerp(a, b, t) / ‖lerp(a, b, t)‖`: the same path as slerp, at non-constant speed.
///
/// Takes the chord as given (no sign flip). When the chord passes through zero (`b = −a` at `t = 1/2`),
/// there is no direction; the chord is returned unnormalised (zero), the one case where the result is
/// not a unit quaternion.
#[must_use]
pub fn nlerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
    let mut c = lerp(a, b, t);
    // Overflow: huge components or a huge `t` (extrapolating far) take the chord past `f64`, though its
    // direction is representable; dividing a, b by a power of two and the weights by max(1, |t|) keeps it.
    if !c.is_finite() {
        let m = glam::DVec4::from(a).abs().max_element().max(glam::DVec4::from(b).abs().max_element());
        let p = m.log2().floor().exp2();
        let w = t.abs().max(1.0);
        c = (a / p) * ((1.0 - t) / w) + (b / p) * (t / w);
    }
    quat::normalize(c).unwrap_or(c)
}

/// Slerp exactly as the slide's formula, with `φ` the 4D angle between `a` and `b`:
/// `slerp(a, b, t) = sin((1 − t)φ)/sin φ · a + sin(tφ)/sin φ · b`.
///
/// No sign flip: when `a·b < 0` this goes the long way, rotating by more than 180° (use [`slerp_shortest`]
/// for the short way). Moves at constant angular speed; `a` and `b` should be unit quaternions
/// (for others of one norm the path is the same arc scaled, with `φ` taken between their directions).
/// Every finite `t` gives a point of the circle: far outside `[0, 1]` see the last two edge cases.
///
/// Edge cases:
/// - near-parallel, `φ < SLERP_PARALLEL_EPSILON`: the weights' limits `1 − t`, `t` (see that constant);
/// - antipodal, `b = −a` (`φ = π`): every great circle from `a` to `−a` is a shortest one, the formula is
///   `0/0`. This takes the circle through `a·k`, which is orthogonal to `a` in 4D for every `a`; as a rotation the
///   path is a full 360° turn of the body about its own z axis;
/// - extrapolating near-parallel, `t` outside `[0, 1]`: the normalised chord (nlerp), which stays unit;
/// - extrapolating, `t` outside `[0, 1]`: the result rescaled to `‖a‖` (the weights' rounding is amplified
///   by `1/sin φ` there), and beyond one turn, `|t| > 2π/φ`, `t` first reduced modulo `2π/φ` (the formula's
///   period), so that it stays on the sphere even for `t = 1e300`.
///
/// `φ` is computed as `2·atan2(‖a − b‖, ‖a + b‖)`, accurate to the last digit at both ends, where
/// `arccos(a·b)` loses half of them.
#[must_use]
pub fn slerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
    let s = (a + b).length();
    let phi = angle_4d(a, b);
    if phi < SLERP_PARALLEL_EPSILON {
        // Extrapolating along the near-parallel chord leaves the sphere (‖a + t(b − a)‖ grows with |t|):
        // outside [0, 1] the chord is normalised (nlerp, overflow-safe), inside it is the slide's limit.
        if !(0.0..=1.0).contains(&t) {
            return nlerp(a, b, t);
        }
        return lerp(a, b, t);
    }
    if s == 0.0 {
        // Antipodal: b = −a exactly. Go through a quaternion orthogonal to a (a·p = 0), half-way there.
        let p = orthogonal(a);
        return slerp_arc(a, p, core::f64::consts::FRAC_PI_2, 2.0 * t);
    }
    slerp_arc(a, b, phi, t)
}

/// `φ`, the angle between `a` and `b` on the unit sphere of ℝ⁴, in `[0, π]` (slide 18: `cos φ = a·b`), for
/// unit quaternions. It is not the rotation angle from `a` to `b`: that is `2φ` when `a·b ≥ 0`
/// ([`crate::quat::rotation_angle_between`] takes `q ≡ −q` into account).
///
/// Computed as `2·atan2(‖a − b‖, ‖a + b‖)`, accurate to the last digit near 0 and π, where `arccos(a·b)`
/// loses half of the digits.
#[must_use]
pub fn angle_4d(a: DQuat, b: DQuat) -> f64 {
    2.0 * (a - b).length().atan2((a + b).length())
}

/// The end that slerp by the shortest arc goes to: `b` when `a·b ≥ 0`, else `−b` (the same rotation, in
/// `a`'s hemisphere). lerp, nlerp and slerp between `a` and this end all take the short way.
#[must_use]
pub fn shortest_end(a: DQuat, b: DQuat) -> DQuat {
    // The q/−q flip: of the two quaternions of b's rotation, the one nearer a.
    if a.dot(b) < 0.0 { -b } else { b }
}

/// Slerp by the shortest arc: `b` is replaced by `−b` when `a·b < 0`, so the body turns by at most 180°.
///
/// This is what animation wants (q and −q are one orientation); glam's `DQuat::slerp` does the same.
/// With the flip, antipodal inputs become parallel ones, and the result is `a` for every `t`.
#[must_use]
pub fn slerp_shortest(a: DQuat, b: DQuat, t: f64) -> DQuat {
    slerp(a, shortest_end(a, b), t)
}

/// The weights of slide 18's formula, `(sin((1−t)φ)/sin φ, sin(tφ)/sin φ)` with `φ = angle_4d(a, b)`, so that
/// `slerp(a, b, t) = w_a·a + w_b·b`; near-parallel (`φ < SLERP_PARALLEL_EPSILON`) their limits `(1 − t, t)`.
///
/// `None` for antipodal `a`, `b` (`b = −a`): there the formula is `0/0` and [`slerp`] takes another way.
#[must_use]
pub fn slerp_weights(a: DQuat, b: DQuat, t: f64) -> Option<(f64, f64)> {
    let phi = angle_4d(a, b);
    if phi < SLERP_PARALLEL_EPSILON {
        return Some((1.0 - t, t));
    }
    if (a + b).length() == 0.0 {
        return None;
    }
    let inv_sin = 1.0 / phi.sin();
    let t = within_one_turn(t, phi);
    Some((((1.0 - t) * phi).sin() * inv_sin, (t * phi).sin() * inv_sin))
}

/// `sin((1−t)φ)/sin φ · a + sin(tφ)/sin φ · b` for a known `φ` that is not near 0 or π.
#[inline]
fn slerp_arc(a: DQuat, b: DQuat, phi: f64, t: f64) -> DQuat {
    let inv_sin = 1.0 / phi.sin();
    let arc = |t: f64| a * (((1.0 - t) * phi).sin() * inv_sin) + b * ((t * phi).sin() * inv_sin);
    if (0.0..=1.0).contains(&t) {
        return arc(t);
    }
    // Extrapolation: the weights grow to about 1/sin φ and cancel, so their rounding moves the point off
    // the sphere (by ~1e-16/sin φ); it is put back on the sphere of a's norm. Beyond one turn (|t| > 2π/φ)
    // the curve repeats, and t is reduced (exactly, by fmod) before (1 − t)φ and tφ lose their digits.
    let q = arc(within_one_turn(t, phi));
    quat::normalize(q).map_or(q, |u| u * quat::norm(a))
}

/// `t`, or for `|t|` beyond one turn of the slerp circle (`2π/φ`) the same point's parameter within it:
/// `t mod 2π/φ` (exact, by fmod). Slerp's weights are periodic in `t` with that period, and for a huge `t`
/// the products `(1 − t)φ`, `tφ` would lose every digit or overflow (`t = 1.8e308`).
fn within_one_turn(t: f64, phi: f64) -> f64 {
    let period = core::f64::consts::TAU / phi;
    if t.abs() > period { t % period } else { t }
}

/// `a·k`: a quaternion of the same norm as `a` and orthogonal to it in 4D, for every `a`
/// (`⟨a, a·k⟩ = ‖a‖²·Re(k) = 0`).
fn orthogonal(a: DQuat) -> DQuat {
    quat::mul(a, DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0))
}

/// Squad, Shoemake's spherical cubic: `slerp(slerp(q1, q2, t), slerp(s1, s2, t), 2t(1 − t))` between keys
/// `q1`, `q2` with inner control quaternions `s1`, `s2` (from [`squad_control`]).
///
/// Passes through `q1` at `t = 0` and `q2` at `t = 1`; with the controls of [`squad_control`] the angular
/// velocity is continuous across keys. Uses the slide's slerp without flips: give keys already made
/// sign-consistent (each `q_{i+1}` on the same side as `q_i`, as [`track`](crate::track) does).
#[must_use]
pub fn squad(q1: DQuat, s1: DQuat, s2: DQuat, q2: DQuat, t: f64) -> DQuat {
    slerp(slerp(q1, q2, t), slerp(s1, s2, t), 2.0 * t * (1.0 - t))
}

/// The inner control point of squad at key `q` between neighbours `prev` and `next` (all unit):
/// `s = q · exp(−(log(q⁻¹·next) + log(q⁻¹·prev)) / 4)`.
#[must_use]
pub fn squad_control(prev: DQuat, q: DQuat, next: DQuat) -> DQuat {
    let qi = quat::conj(q);
    let l = log_unit(quat::mul(qi, next)) + log_unit(quat::mul(qi, prev));
    quat::mul(q, exp_pure(l * -0.25))
}

/// `log q = (0, θ·u)` of a unit quaternion `q = (cos θ, sin θ·u)`, `θ ∈ [0, π]`.
#[must_use]
pub fn log_unit(q: DQuat) -> DQuat {
    let v = glam::DVec3::new(q.x, q.y, q.z);
    let s = v.length();
    let theta = s.atan2(q.w);
    // At s = 0 the direction is undefined and θ·u = 0 (q = 1) or undefined (q = −1, left as 0).
    let k = if s > 0.0 { theta / s } else { 1.0 };
    DQuat::from_xyzw(v.x * k, v.y * k, v.z * k, 0.0)
}

/// `exp` of a pure quaternion `(0, θ·u)`: `(cos θ, sin θ·u)`. The scalar part of `p` is ignored.
#[must_use]
pub fn exp_pure(p: DQuat) -> DQuat {
    let v = glam::DVec3::new(p.x, p.y, p.z);
    let theta = v.length();
    // sin θ / θ → 1 as θ → 0.
    let k = if theta > 0.0 { theta.sin() / theta } else { 1.0 };
    DQuat::from_xyzw(v.x * k, v.y * k, v.z * k, theta.cos())
}

/// Angular speed (radians of body rotation per unit of the parameter) along a sampled path:
/// for samples `q_0 … q_n` at spacing `dt`, entry `i` is `angle(q_i → q_{i+1}) / dt`, `q` and `−q` as one.
///
/// Returns `n` entries for `n + 1` samples (none for fewer than two).
#[must_use]
pub fn angular_speed(samples: &[DQuat], dt: f64) -> Vec<f64> {
    samples.windows(2).map(|w| quat::rotation_angle_between(w[0], w[1]) / dt).collect()
}
