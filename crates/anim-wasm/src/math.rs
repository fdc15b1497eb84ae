//! The JS math API (exported to JavaScript). Each function only checks its arguments and calls anim-core.

use crate::args::{self, out_mat3, out_quat};
use anim_core::{euler, interp, matrix, quat};
use wasm_bindgen::prelude::*;

/// `[w, x, y, z]` of `R_yaw · R_pitch · R_roll` (radians; the lecture's yaw about y, pitch about x, roll about z).
#[wasm_bindgen(js_name = yprToQuat)]
pub fn ypr_to_quat(yaw: f64, pitch: f64, roll: f64) -> Result<Vec<f64>, JsValue> {
    let (y, p, r) = (
        args::number("yaw", yaw)?,
        args::number("pitch", pitch)?,
        args::number("roll", roll)?,
    );
    Ok(out_quat(euler::ypr_to_quat(y, p, r)))
}

/// The 3×3 matrix (9 numbers, row-major) of `R_yaw · R_pitch · R_roll`.
#[wasm_bindgen(js_name = yprToMat3)]
pub fn ypr_to_mat3(yaw: f64, pitch: f64, roll: f64) -> Result<Vec<f64>, JsValue> {
    let (y, p, r) = (
        args::number("yaw", yaw)?,
        args::number("pitch", pitch)?,
        args::number("roll", roll)?,
    );
    Ok(out_mat3(euler::ypr_to_mat3(y, p, r)))
}

/// The rotation matrix (9 numbers, row-major) of the quaternion `q = [w, x, y, z]` (normalised first).
#[wasm_bindgen(js_name = quatToMat3)]
pub fn quat_to_mat3(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
) -> Result<Vec<f64>, JsValue> {
    let q = args::nonzero_quaternion("q", &q)?;
    Ok(out_mat3(matrix::quat_to_mat3(q)))
}

/// Slerp exactly as slide 18's formula (no sign flip: the long way when `a·b < 0`).
#[wasm_bindgen]
pub fn slerp(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] a: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] b: JsValue,
    t: f64,
) -> Result<Vec<f64>, JsValue> {
    let (a, b) = (
        args::nonzero_quaternion("a", &a)?,
        args::nonzero_quaternion("b", &b)?,
    );
    Ok(out_quat(interp::slerp(a, b, args::number("t", t)?)))
}

/// Slerp by the shortest arc (`b` flipped to `−b` when `a·b < 0`).
#[wasm_bindgen(js_name = slerpShortest)]
pub fn slerp_shortest(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] a: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] b: JsValue,
    t: f64,
) -> Result<Vec<f64>, JsValue> {
    let (a, b) = (
        args::nonzero_quaternion("a", &a)?,
        args::nonzero_quaternion("b", &b)?,
    );
    Ok(out_quat(interp::slerp_shortest(
        a,
        b,
        args::number("t", t)?,
    )))
}

/// The angle (radians, `[0, π]`) of the rotation between two orientations, `q` and `−q` as one.
#[wasm_bindgen(js_name = rotationAngleBetween)]
pub fn rotation_angle_between(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] a: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] b: JsValue,
) -> Result<f64, JsValue> {
    let (a, b) = (
        args::nonzero_quaternion("a", &a)?,
        args::nonzero_quaternion("b", &b)?,
    );
    Ok(quat::rotation_angle_between(a, b))
}
