//! Quaternion ↔ rotation matrix, rotation tests, the nearest rotation, slide 9's average (anim-core's
//! `matrix`; slides 9, 17). Matrices 9 numbers row-major.

use crate::args::{self, NumberArray, out_mat3, out_quat};
use anim_core::matrix;
use wasm_bindgen::prelude::*;

/// The rotation matrix of slide 17 (q normalised first).
#[wasm_bindgen(js_name = quatToMat3)]
pub fn quat_to_mat3(q: NumberArray) -> Result<Vec<f64>, JsValue> {
    Ok(out_mat3(matrix::quat_to_mat3(args::nonzero_quaternion("q", &q)?)))
}

/// The unit quaternion (w ≥ 0) of a rotation matrix, robust near 180°; throws unless `m` is a rotation.
#[wasm_bindgen(js_name = mat3ToQuat)]
pub fn mat3_to_quat(m: NumberArray) -> Result<Vec<f64>, JsValue> {
    let m = args::rotation_matrix("m", &m)?;
    Ok(out_quat(matrix::mat3_to_quat_unchecked(&m).0))
}

/// `{ q, branch, trace, candidates }`: [`mat3_to_quat`], which component it recovered first (`"w"`, `"x"`,
/// `"y"`, `"z"`), the trace, and `[4q0², 4q1², 4q2², 4q3²]` from the diagonal (the largest picks the branch).
#[wasm_bindgen(js_name = mat3ToQuatDetailed, unchecked_return_type = "{ q: Float64Array; branch: 'w' | 'x' | 'y' | 'z'; trace: number; candidates: Float64Array }")]
pub fn mat3_to_quat_detailed(m: NumberArray) -> Result<JsValue, JsValue> {
    let m = args::rotation_matrix("m", &m)?;
    let (q, branch) = matrix::mat3_to_quat_unchecked(&m);
    let name = match branch {
        matrix::QuatBranch::W => "w",
        matrix::QuatBranch::X => "x",
        matrix::QuatBranch::Y => "y",
        matrix::QuatBranch::Z => "z",
    };
    let obj = js_sys::Object::new();
    js_sys::Reflect::set(&obj, &"q".into(), &js_sys::Float64Array::from(out_quat(q).as_slice()))?;
    js_sys::Reflect::set(&obj, &"branch".into(), &name.into())?;
    js_sys::Reflect::set(&obj, &"trace".into(), &(m.x_axis.x + m.y_axis.y + m.z_axis.z).into())?;
    js_sys::Reflect::set(
        &obj,
        &"candidates".into(),
        &js_sys::Float64Array::from(matrix::branch_candidates(&m).as_slice()),
    )?;
    Ok(obj.into())
}

/// The textbook trace formula only (divides by `4q0`): for showing why it fails near 180° (may return NaN).
#[wasm_bindgen(js_name = mat3ToQuatNaive)]
pub fn mat3_to_quat_naive(m: NumberArray) -> Result<Vec<f64>, JsValue> {
    Ok(out_quat(matrix::mat3_to_quat_naive(&args::matrix("m", &m)?)))
}

/// Whether `m` is a rotation (orthonormal, det +1) within `tolerance` (default 1e-6).
#[wasm_bindgen(js_name = isRotation)]
pub fn is_rotation(m: NumberArray, tolerance: Option<f64>) -> Result<bool, JsValue> {
    let tol = args::number("tolerance", tolerance.unwrap_or(matrix::ROTATION_TOLERANCE))?;
    Ok(matrix::is_rotation(&args::matrix("m", &m)?, tol))
}

/// The determinant of a 3×3 matrix.
#[wasm_bindgen(js_name = mat3Determinant)]
pub fn mat3_determinant(m: NumberArray) -> Result<f64, JsValue> {
    args::finite_number("m", args::matrix("m", &m)?.determinant())
}

/// `{ q, m }`: the rotation nearest to any matrix (Frobenius norm), as quaternion (w ≥ 0) and matrix.
#[wasm_bindgen(js_name = nearestRotation, unchecked_return_type = "{ q: Float64Array; m: Float64Array }")]
pub fn nearest_rotation(m: NumberArray) -> Result<JsValue, JsValue> {
    let (q, r) = matrix::nearest_rotation(&args::matrix("m", &m)?);
    let obj = js_sys::Object::new();
    js_sys::Reflect::set(&obj, &"q".into(), &js_sys::Float64Array::from(out_quat(q).as_slice()))?;
    js_sys::Reflect::set(&obj, &"m".into(), &js_sys::Float64Array::from(out_mat3(r).as_slice()))?;
    Ok(obj.into())
}

/// `{ orthogonality, determinant, columnLengths }`: how far any 3×3 matrix is from a rotation.
#[wasm_bindgen(js_name = mat3Defect, unchecked_return_type = "{ orthogonality: number; determinant: number; columnLengths: Float64Array }")]
pub fn mat3_defect(m: NumberArray) -> Result<JsValue, JsValue> {
    let m = args::matrix("m", &m)?;
    let (e, det) = matrix::rotation_defect(&m);
    let e = args::finite_number("m", e)?;
    let det = args::finite_number("m", det)?;
    let lengths = args::finite("m", matrix::column_lengths(&m).to_vec())?;
    let obj = js_sys::Object::new();
    js_sys::Reflect::set(&obj, &"orthogonality".into(), &e.into())?;
    js_sys::Reflect::set(&obj, &"determinant".into(), &det.into())?;
    js_sys::Reflect::set(&obj, &"columnLengths".into(), &js_sys::Float64Array::from(lengths.as_slice()))?;
    Ok(obj.into())
}

/// Slide 9's naive average `(A + B)/2` of two matrices (9 numbers row-major each); not a rotation in general.
#[wasm_bindgen(js_name = mat3Average)]
pub fn mat3_average(a: NumberArray, b: NumberArray) -> Result<Vec<f64>, JsValue> {
    args::finite("a, b", out_mat3(matrix::average(&args::matrix("a", &a)?, &args::matrix("b", &b)?)))
}
