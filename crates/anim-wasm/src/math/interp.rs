//! Quaternion interpolation (slide 18).

use crate::args::{self, out_quat};
use anim_core::interp;
use wasm_bindgen::prelude::*;

macro_rules! interpolation {
    ($(#[$m:meta])* $js:literal, $name:ident, $f:path, $check:path) => {
        $(#[$m])*
        #[wasm_bindgen(js_name = $js)]
        pub fn $name(
            #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] a: JsValue,
            #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] b: JsValue,
            t: f64,
        ) -> Result<Vec<f64>, JsValue> {
            let (a, b) = ($check("a", &a)?, $check("b", &b)?);
            Ok(out_quat($f(a, b, args::number("t", t)?)))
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
pub fn squad(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q1: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] s1: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] s2: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q2: JsValue,
    t: f64,
) -> Result<Vec<f64>, JsValue> {
    let q = |n, v| args::nonzero_quaternion(n, v);
    Ok(out_quat(interp::squad(q("q1", &q1)?, q("s1", &s1)?, q("s2", &s2)?, q("q2", &q2)?, args::number("t", t)?)))
}

/// Squad's inner control at key `q` between `prev` and `next` (evenly spaced keys).
#[wasm_bindgen(js_name = squadControl)]
pub fn squad_control(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] prev: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] next: JsValue,
) -> Result<Vec<f64>, JsValue> {
    let n = |name, v| args::nonzero_quaternion(name, v).map(|q| q.normalize());
    Ok(out_quat(interp::squad_control(n("prev", &prev)?, n("q", &q)?, n("next", &next)?)))
}

/// Angular speed along samples (4 numbers each, flat) spaced `dt` apart: `n − 1` values for `n` samples.
#[wasm_bindgen(js_name = angularSpeed)]
pub fn angular_speed(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] samples: JsValue,
    dt: f64,
) -> Result<Vec<f64>, JsValue> {
    let v = args::any_numbers("samples", &samples)?;
    if v.len() % 4 != 0 {
        return Err(args::error(format!("samples must hold 4 numbers per quaternion, got {} numbers", v.len())));
    }
    let dt = args::number("dt", dt)?;
    if dt <= 0.0 {
        return Err(args::error(format!("dt must be positive, got {dt}")));
    }
    let qs: Vec<_> = v.chunks_exact(4).map(|c| anim_core::quat::from_wxyz([c[0], c[1], c[2], c[3]])).collect();
    if let Some(i) = qs.iter().position(|q| anim_core::quat::norm(*q) < anim_core::quat::ZERO_NORM_EPSILON) {
        return Err(args::error(format!("samples: quaternion {i} is zero")));
    }
    Ok(interp::angular_speed(&qs, dt))
}
