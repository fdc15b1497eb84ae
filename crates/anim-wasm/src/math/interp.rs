//! Quaternion interpolation (slide 18).

use crate::args::{self, NumberArray, out_quat};
use anim_core::{ErrorParam, interp, quat};
use wasm_bindgen::prelude::*;

macro_rules! interpolation {
    ($(#[$m:meta])* $js:literal, $name:ident, $f:path, $check:path) => {
        $(#[$m])*
        #[wasm_bindgen(js_name = $js)]
        pub fn $name(
            a: NumberArray,
            b: NumberArray,
            t: f64,
        ) -> Result<Vec<f64>, JsValue> {
            let (a, b) = ($check("a", &a)?, $check("b", &b)?);
            args::finite("a, b, t", out_quat($f(a, b, args::number("t", t)?)))
        }
    };
}

interpolation!(/// The raw chord `(1 − t)·a + t·b`, not normalised (the secant of slide 18's figure).
    "lerp", lerp, interp::lerp, args::quaternion);
interpolation!(/// The normalised chord (no sign flip; a zero chord stays zero).
    "nlerp", nlerp, interp::nlerp, args::quaternion);
interpolation!(/// Slide 18's formula exactly: `sin((1−t)φ)/sin φ·a + sin(tφ)/sin φ·b`, the long way when `a·b < 0`.
    "slerp", slerp, interp::slerp, args::nonzero_quaternion);
interpolation!(/// Slerp by the shortest arc (`b` replaced by `−b` when `a·b < 0`).
    "slerpShortest", slerp_shortest, interp::slerp_shortest, args::nonzero_quaternion);

/// Shoemake's squad between keys `q1`, `q2` with inner controls `s1`, `s2`.
#[wasm_bindgen]
pub fn squad(q1: NumberArray, s1: NumberArray, s2: NumberArray, q2: NumberArray, t: f64) -> Result<Vec<f64>, JsValue> {
    let q = |n, v| args::nonzero_quaternion(n, v);
    let r = interp::squad(q("q1", &q1)?, q("s1", &s1)?, q("s2", &s2)?, q("q2", &q2)?, args::number("t", t)?);
    args::finite("q1, s1, s2, q2, t", out_quat(r))
}

/// Squad's inner control at key `q` between `prev` and `next` (evenly spaced keys).
#[wasm_bindgen(js_name = squadControl)]
pub fn squad_control(prev: NumberArray, q: NumberArray, next: NumberArray) -> Result<Vec<f64>, JsValue> {
    let n = |name, v| args::unit_quaternion(name, v);
    Ok(out_quat(interp::squad_control(n("prev", &prev)?, n("q", &q)?, n("next", &next)?)))
}

/// Angular speed along samples (4 numbers each, flat) spaced `dt` apart: `n − 1` values for `n` samples.
#[wasm_bindgen(js_name = angularSpeed)]
pub fn angular_speed(samples: NumberArray, dt: f64) -> Result<Vec<f64>, JsValue> {
    let v = args::any_numbers("samples", &samples)?;
    args::whole_items("samples", v.len(), 4, "quaternion")?;
    let dt = args::number("dt", dt)?;
    if dt <= 0.0 {
        return Err(args::fail(
            "dt",
            "not-positive",
            format!("dt must be positive, got {}", args::num(dt)),
            &[("value", ErrorParam::Number(dt))],
        ));
    }
    let qs: Vec<_> = v.chunks_exact(4).map(|c| anim_core::quat::from_wxyz([c[0], c[1], c[2], c[3]])).collect();
    // angular_speed divides by the samples' norms: a zero sample has no rotation to measure.
    if let Some(i) = qs.iter().position(|q| anim_core::quat::norm(*q) < anim_core::quat::ZERO_NORM_EPSILON) {
        return Err(args::fail(
            &format!("samples[{i}]"),
            "zero-quaternion",
            format!("samples: quaternion {i} is zero"),
            &[("index", ErrorParam::Count(i))],
        ));
    }
    args::finite("samples, dt", interp::angular_speed(&qs, dt))
}

/// `φ` in `[0, π]`, the 4D angle between unit quaternions `a` and `b` (slide 18: `cos φ = a·b`); not the
/// rotation angle, which [`crate::math::quat::rotation_angle_between`] gives.
#[wasm_bindgen(js_name = quatAngle4d)]
pub fn quat_angle_4d(a: NumberArray, b: NumberArray) -> Result<f64, JsValue> {
    let unit = |n, v| args::unit_quaternion(n, v);
    Ok(interp::angle_4d(unit("a", &a)?, unit("b", &b)?))
}

/// The 4D dot product `a·b` (slide 18's `cos φ` for unit quaternions).
#[wasm_bindgen(js_name = quatDot)]
pub fn quat_dot(a: NumberArray, b: NumberArray) -> Result<f64, JsValue> {
    args::finite_number("a, b", quat::dot(args::quaternion("a", &a)?, args::quaternion("b", &b)?))
}

/// The end slerp by the shortest arc goes to: `b`, or `−b` when `a·b < 0` (the same rotation).
#[wasm_bindgen(js_name = shortestEnd)]
pub fn shortest_end(a: NumberArray, b: NumberArray) -> Result<Vec<f64>, JsValue> {
    Ok(out_quat(interp::shortest_end(args::quaternion("a", &a)?, args::quaternion("b", &b)?)))
}

/// Slide 18's weights `[sin((1−t)φ)/sin φ, sin(tφ)/sin φ]` of slerp from `a` to `b` (unit quaternions) at `t`:
/// `slerp(a, b, t) = w[0]·a + w[1]·b`; near-parallel their limits `[1 − t, t]`. Throws for antipodal `a`, `b`,
/// where the formula is 0/0.
#[wasm_bindgen(js_name = slerpWeights)]
pub fn slerp_weights(a: NumberArray, b: NumberArray, t: f64) -> Result<Vec<f64>, JsValue> {
    let (a, b) = (args::unit_quaternion("a", &a)?, args::unit_quaternion("b", &b)?);
    let (wa, wb) = interp::slerp_weights(a, b, args::number("t", t)?).ok_or_else(|| {
        args::fail(
            "b",
            "antipodal",
            "b = −a: slide 18's formula is 0/0 there (every great circle is a shortest one)",
            &[],
        )
    })?;
    Ok(vec![wa, wb])
}
