//! Hermite curves (slides 4–5): the cubic basis, the Hermite curve, the slide's ease-in, and the Bézier
//! curve through its Hermite form.
//!
//! Functions are generic over the value type ([`Point`]: `f64`, [`glam::DVec3`], …), so the same formula
//! moves a number, a position or a colour.

use crate::AnimError;
use core::ops::{Add, Mul, Sub};

/// A value a curve can move: closed under addition, subtraction and scaling by `f64`.
pub trait Point: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<f64, Output = Self> {}
impl<T: Copy + Add<Output = T> + Sub<Output = T> + Mul<f64, Output = T>> Point for T {}

/// `[H0(u), H1(u), H2(u), H3(u)]`, the cubic Hermite basis of slide 5:
/// `H0 = (1 + 2u)(1 − u)²`, `H1 = u(1 − u)²`, `H2 = −u²(1 − u)`, `H3 = u²(3 − 2u)`.
///
/// At the ends: `H0(0) = H3(1) = 1`, `H1'(0) = H2'(1) = 1`, every other value and slope at 0 and 1 is 0
/// (the slide's table). `H0 + H3 = 1` for every `u`.
#[inline]
#[must_use]
pub fn basis(u: f64) -> [f64; 4] {
    let v = 1.0 - u;
    [(1.0 + 2.0 * u) * v * v, u * v * v, -u * u * v, u * u * (3.0 - 2.0 * u)]
}

/// `[H0'(u), H1'(u), H2'(u), H3'(u)]`: `6u² − 6u`, `3u² − 4u + 1`, `3u² − 2u`, `6u − 6u²`.
#[inline]
#[must_use]
pub fn basis_derivative(u: f64) -> [f64; 4] {
    [6.0 * u * u - 6.0 * u, 3.0 * u * u - 4.0 * u + 1.0, 3.0 * u * u - 2.0 * u, 6.0 * u - 6.0 * u * u]
}

/// `[H0''(u), H1''(u), H2''(u), H3''(u)]`: `12u − 6`, `6u − 4`, `6u − 2`, `6 − 12u` (the accelerations an
/// inverse-dynamics solve needs of an eased motion).
#[inline]
#[must_use]
pub fn basis_second_derivative(u: f64) -> [f64; 4] {
    [12.0 * u - 6.0, 6.0 * u - 4.0, 6.0 * u - 2.0, 6.0 - 12.0 * u]
}

/// The Hermite curve `q(u) = x0·H0(u) + v0·H1(u) + v1·H2(u) + x1·H3(u)` (slide 5): from `x0` with velocity
/// `v0` at `u = 0` to `x1` with velocity `v1` at `u = 1`. Any `u` is accepted (outside `[0, 1]` the cubic
/// extrapolates).
#[inline]
pub fn curve<P: Point>(x0: P, v0: P, v1: P, x1: P, u: f64) -> P {
    let [h0, h1, h2, h3] = basis(u);
    x0 * h0 + v0 * h1 + v1 * h2 + x1 * h3
}

/// The velocity `q'(u)` of [`curve`].
#[inline]
pub fn curve_velocity<P: Point>(x0: P, v0: P, v1: P, x1: P, u: f64) -> P {
    let [d0, d1, d2, d3] = basis_derivative(u);
    x0 * d0 + v0 * d1 + v1 * d2 + x1 * d3
}

/// The slide-4 ease-in on `[u0, u1]`: at `u0` the object is at `p0` with velocity `v0`, at `u1` it stops at
/// `p1`. `q(u) = p0·J0(u) + (u1 − u0)·v0·J1(u) + p1·J3(u)` with `J_i(u) = H_i((u − u0)/(u1 − u0))`.
///
/// The factor `u1 − u0` is what makes `v0` a velocity per unit of `u` (the chain rule: `J1'(u0) = 1/(u1 − u0)`).
/// `u` is clamped to `[u0, u1]`: before `u0` the object waits at `p0`, after `u1` it stays stopped at `p1`.
///
/// # Errors
/// [`AnimError::EmptyInterval`] when `u1 <= u0` (or either is NaN).
pub fn ease_in<P: Point>(p0: P, v0: P, p1: P, u0: f64, u1: f64, u: f64) -> Result<P, AnimError> {
    let d = interval(u0, u1)?;
    let s = ((u - u0) / d).clamp(0.0, 1.0);
    let [j0, j1, _, j3] = basis(s);
    Ok(p0 * j0 + v0 * (d * j1) + p1 * j3)
}

/// The velocity (per unit of `u`) of [`ease_in`]: `v0` at `u0`, zero at `u1`, zero outside `[u0, u1]`.
///
/// # Errors
/// [`AnimError::EmptyInterval`] when `u1 <= u0`.
pub fn ease_in_velocity<P: Point>(p0: P, v0: P, p1: P, u0: f64, u1: f64, u: f64) -> Result<P, AnimError> {
    let d = interval(u0, u1)?;
    let s = (u - u0) / d;
    if !(0.0..=1.0).contains(&s) {
        return Ok(p0 * 0.0);
    }
    let [d0, d1, _, d3] = basis_derivative(s);
    Ok(p0 * (d0 / d) + v0 * d1 + p1 * (d3 / d))
}

/// The acceleration (per unit of `u`, squared) of [`ease_in`] inside `[u0, u1]`, zero outside it (where
/// the object waits or has stopped): `p0·J0'' + (u1 − u0)·v0·J1'' + p1·J3''`, each `J_i'' = H_i''/(u1 − u0)²`.
/// It jumps at both ends (from 0 to `(6(p1 − p0) − 4 v0 (u1 − u0))/(u1 − u0)²` at `u0`): a cubic has no
/// continuous acceleration at a start from rest, which is what a torque plot of the motion shows.
///
/// # Errors
/// [`AnimError::EmptyInterval`] when `u1 <= u0`.
pub fn ease_in_acceleration<P: Point>(p0: P, v0: P, p1: P, u0: f64, u1: f64, u: f64) -> Result<P, AnimError> {
    let d = interval(u0, u1)?;
    let s = (u - u0) / d;
    if !(0.0..=1.0).contains(&s) {
        return Ok(p0 * 0.0);
    }
    let [a0, a1, _, a3] = basis_second_derivative(s);
    Ok(p0 * (a0 / (d * d)) + v0 * (a1 / d) + p1 * (a3 / (d * d)))
}

fn interval(u0: f64, u1: f64) -> Result<f64, AnimError> {
    let d = u1 - u0;
    if d > 0.0 && d.is_finite() { Ok(d) } else { Err(AnimError::EmptyInterval { u0, u1 }) }
}

/// The cubic Bézier curve with control points `p0 … p3`, evaluated through its Hermite form (slide 5):
/// `q(u) = p0·H0 + 3(p1 − p0)·H1 + 3(p3 − p2)·H2 + p3·H3`.
#[inline]
pub fn bezier<P: Point>(p0: P, p1: P, p2: P, p3: P, u: f64) -> P {
    let (x0, v0, v1, x1) = bezier_to_hermite(p0, p1, p2, p3);
    curve(x0, v0, v1, x1, u)
}

/// The Bézier curve by de Casteljau's construction (repeated linear interpolation): an independent
/// evaluation, for checking [`bezier`] and for drawing the construction.
pub fn bezier_de_casteljau<P: Point>(p0: P, p1: P, p2: P, p3: P, u: f64) -> P {
    let l = |a: P, b: P| a + (b - a) * u;
    let (a, b, c) = (l(p0, p1), l(p1, p2), l(p2, p3));
    let (d, e) = (l(a, b), l(b, c));
    l(d, e)
}

/// Bézier control points to Hermite data `(x0, v0, v1, x1) = (p0, 3(p1 − p0), 3(p3 − p2), p3)`.
#[inline]
pub fn bezier_to_hermite<P: Point>(p0: P, p1: P, p2: P, p3: P) -> (P, P, P, P) {
    (p0, (p1 - p0) * 3.0, (p3 - p2) * 3.0, p3)
}

/// Hermite data to Bézier control points `(p0, p1, p2, p3) = (x0, x0 + v0/3, x1 − v1/3, x1)`.
#[inline]
pub fn hermite_to_bezier<P: Point>(x0: P, v0: P, v1: P, x1: P) -> (P, P, P, P) {
    (x0, x0 + v0 * (1.0 / 3.0), x1 - v1 * (1.0 / 3.0), x1)
}
