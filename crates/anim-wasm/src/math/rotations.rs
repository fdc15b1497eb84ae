//! Euler angles, quaternions and rotation matrices. Quaternions `[w, x, y, z]`, matrices 9 numbers
//! row-major, angles in radians.

use crate::args::{self, NumberArray, out_mat3, out_quat, out_vec3};
use anim_core::euler::{self, EulerOrder, Ypr};
use anim_core::{matrix, quat};
use wasm_bindgen::prelude::*;

fn angles(yaw: f64, pitch: f64, roll: f64) -> Result<(f64, f64, f64), JsValue> {
    Ok((args::number("yaw", yaw)?, args::number("pitch", pitch)?, args::number("roll", roll)?))
}

fn ypr_out(a: Ypr) -> Vec<f64> {
    vec![a.yaw, a.pitch, a.roll]
}

/// The matrix of `R_yaw · R_pitch · R_roll` (slide 11, with its misprints corrected).
#[wasm_bindgen(js_name = yprToMat3)]
pub fn ypr_to_mat3(yaw: f64, pitch: f64, roll: f64) -> Result<Vec<f64>, JsValue> {
    let (y, p, r) = angles(yaw, pitch, roll)?;
    Ok(out_mat3(euler::ypr_to_mat3(y, p, r)))
}

/// `[yaw, pitch, roll]` of a rotation matrix; pitch in [−π/2, π/2]; at the gimbal lock roll is 0.
/// Throws unless `m` is a rotation.
#[wasm_bindgen(js_name = mat3ToYpr)]
pub fn mat3_to_ypr(m: NumberArray) -> Result<Vec<f64>, JsValue> {
    Ok(ypr_out(euler::mat3_to_ypr(&args::rotation_matrix("m", &m)?)))
}

/// `q_yaw · q_pitch · q_roll`, the quaternion of `R_yaw · R_pitch · R_roll`.
#[wasm_bindgen(js_name = yprToQuat)]
pub fn ypr_to_quat(yaw: f64, pitch: f64, roll: f64) -> Result<Vec<f64>, JsValue> {
    let (y, p, r) = angles(yaw, pitch, roll)?;
    Ok(out_quat(euler::ypr_to_quat(y, p, r)))
}

/// `[yaw, pitch, roll]` of a non-zero quaternion (normalised first).
#[wasm_bindgen(js_name = quatToYpr)]
pub fn quat_to_ypr(q: NumberArray) -> Result<Vec<f64>, JsValue> {
    let q = args::nonzero_quaternion("q", &q)?;
    Ok(ypr_out(euler::quat_to_ypr(q).map_err(|e| args::core_error("q", e))?))
}

/// The other triple of the same rotation: `(yaw + π, π − pitch, roll + π)`, wrapped into (−π, π] (slide 12).
#[wasm_bindgen(js_name = equivalentYpr)]
pub fn equivalent_ypr(yaw: f64, pitch: f64, roll: f64) -> Result<Vec<f64>, JsValue> {
    let (y, p, r) = angles(yaw, pitch, roll)?;
    Ok(ypr_out(euler::equivalent_ypr(Ypr::new(y, p, r))))
}

/// Whether `|cos pitch| < epsilon` (default: anim-core's `GIMBAL_LOCK_EPSILON`, 1e-9).
#[wasm_bindgen(js_name = isGimbalLocked)]
pub fn is_gimbal_locked(pitch: f64, epsilon: Option<f64>) -> Result<bool, JsValue> {
    let eps = args::number("epsilon", epsilon.unwrap_or(euler::GIMBAL_LOCK_EPSILON))?;
    Ok(euler::is_gimbal_locked(args::number("pitch", pitch)?, eps))
}

/// The lecture's `[yaw, pitch, roll]` of aviation angles (yaw right, pitch up, roll right wing down).
#[wasm_bindgen(js_name = yprFromAviation)]
pub fn ypr_from_aviation(yaw: f64, pitch: f64, roll: f64) -> Result<Vec<f64>, JsValue> {
    let (y, p, r) = angles(yaw, pitch, roll)?;
    Ok(ypr_out(euler::ypr_from_aviation(y, p, r)))
}

/// Aviation `[yaw, pitch, roll]` of the lecture's angles.
#[wasm_bindgen(js_name = yprToAviation)]
pub fn ypr_to_aviation(yaw: f64, pitch: f64, roll: f64) -> Result<Vec<f64>, JsValue> {
    let (y, p, r) = angles(yaw, pitch, roll)?;
    let (a, b, c) = euler::ypr_to_aviation(Ypr::new(y, p, r));
    Ok(vec![a, b, c])
}

/// The Euler order named by `axes` (a string such as `"YXZ"`; anything else, strings or not, is refused)
/// and whether it is intrinsic (a JS boolean; anything else is refused rather than read as truthy).
fn order(axes: &js_sys::JsString, intrinsic: &JsValue) -> Result<EulerOrder, JsValue> {
    let text = axes.as_string();
    let a: Vec<u8> = text
        .as_deref()
        .unwrap_or("")
        .chars()
        .filter_map(|c| "XYZ".find(c.to_ascii_uppercase()).map(|i| i as u8))
        .collect();
    if a.len() != 3 || text.as_ref().is_none_or(|t| t.len() != 3) || a[0] == a[1] || a[1] == a[2] {
        let got = text
            .map_or_else(|| format!("a {}", axes.js_typeof().as_string().unwrap_or_default()), |t| format!("{t:?}"));
        return Err(args::fail(
            "axes",
            "bad-euler-axes",
            format!("axes must be three of X, Y, Z with no two neighbours equal (like \"YXZ\" or \"ZXZ\"), got {got}"),
            &[],
        ));
    }
    let Some(intrinsic) = intrinsic.as_bool() else {
        return Err(args::fail("intrinsic", "not-a-boolean", "intrinsic must be true or false", &[]));
    };
    Ok(EulerOrder { axes: [a[0], a[1], a[2]], intrinsic })
}

/// The quaternion of Euler angles `a, b, c` about `axes` (e.g. `"YXZ"`), intrinsic (moving axes) or extrinsic.
#[wasm_bindgen(js_name = eulerToQuat)]
pub fn euler_to_quat(
    axes: js_sys::JsString,
    intrinsic: js_sys::Boolean,
    a: f64,
    b: f64,
    c: f64,
) -> Result<Vec<f64>, JsValue> {
    let o = order(&axes, &intrinsic)?;
    Ok(out_quat(o.to_quat(args::number("a", a)?, args::number("b", b)?, args::number("c", c)?)))
}

/// Euler angles `[a, b, c]` about `axes` of a non-zero quaternion.
#[wasm_bindgen(js_name = quatToEuler)]
pub fn quat_to_euler(axes: js_sys::JsString, intrinsic: js_sys::Boolean, q: NumberArray) -> Result<Vec<f64>, JsValue> {
    let o = order(&axes, &intrinsic)?;
    let (a, b, c) = o.from_quat(args::nonzero_quaternion("q", &q)?);
    Ok(vec![a, b, c])
}

/// The unit quaternion of the rotation by `angle` about `axis` (any non-zero length): `(cos θ/2, sin θ/2·u)`.
#[wasm_bindgen(js_name = quatFromAxisAngle)]
pub fn quat_from_axis_angle(axis: NumberArray, angle: f64) -> Result<Vec<f64>, JsValue> {
    let axis = args::vector("axis", &axis)?;
    let angle = args::number("angle", angle)?;
    quat::from_axis_angle(axis, angle).map(out_quat).map_err(|e| args::core_error("axis", e))
}

/// `{ axis, angle }` of a non-zero quaternion: angle `2·arccos q0` in [0, 2π], unit axis (x for the identity).
#[wasm_bindgen(js_name = quatToAxisAngle, unchecked_return_type = "{ axis: Float64Array; angle: number }")]
pub fn quat_to_axis_angle(q: NumberArray) -> Result<JsValue, JsValue> {
    let q = args::nonzero_quaternion("q", &q)?;
    let (axis, angle) = quat::to_axis_angle(q).map_err(|e| args::core_error("q", e))?;
    let obj = js_sys::Object::new();
    js_sys::Reflect::set(&obj, &"axis".into(), &js_sys::Float64Array::from(out_vec3(axis).as_slice()))?;
    js_sys::Reflect::set(&obj, &"angle".into(), &angle.into())?;
    Ok(obj.into())
}

macro_rules! binary {
    ($(#[$m:meta])* $js:literal, $name:ident, $f:path) => {
        $(#[$m])*
        #[wasm_bindgen(js_name = $js)]
        pub fn $name(
            a: NumberArray,
            b: NumberArray,
        ) -> Result<Vec<f64>, JsValue> {
            Ok(out_quat($f(args::quaternion("a", &a)?, args::quaternion("b", &b)?)))
        }
    };
}

binary!(/// `a + b`.
    "quatAdd", quat_add, quat::add);
binary!(/// `a − b`.
    "quatSub", quat_sub, quat::sub);
binary!(/// The Hamilton product `a·b` (not commutative).
    "quatMul", quat_mul, quat::mul);

/// The conjugate `q*`.
#[wasm_bindgen(js_name = quatConj)]
pub fn quat_conj(q: NumberArray) -> Result<Vec<f64>, JsValue> {
    Ok(out_quat(quat::conj(args::quaternion("q", &q)?)))
}

/// The norm `‖q‖`.
#[wasm_bindgen(js_name = quatNorm)]
pub fn quat_norm(q: NumberArray) -> Result<f64, JsValue> {
    Ok(quat::norm(args::quaternion("q", &q)?))
}

/// The inverse `q* / ‖q‖²`; throws for a zero quaternion.
#[wasm_bindgen(js_name = quatInv)]
pub fn quat_inv(q: NumberArray) -> Result<Vec<f64>, JsValue> {
    let q = args::nonzero_quaternion("q", &q)?;
    quat::inverse(q).map(out_quat).map_err(|e| args::core_error("q", e))
}

/// `q·v·q⁻¹` (slide 16) for any non-zero `q`.
#[wasm_bindgen(js_name = quatRotate)]
pub fn quat_rotate(q: NumberArray, v: NumberArray) -> Result<Vec<f64>, JsValue> {
    let q = args::nonzero_quaternion("q", &q)?;
    let v = args::vector("v", &v)?;
    quat::rotate(q, v).map(out_vec3).map_err(|e| args::core_error("q", e))
}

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
    Ok(args::matrix("m", &m)?.determinant())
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

/// The angle (radians, [0, π]) of the rotation from `a` to `b`, with `q` and `−q` as one.
#[wasm_bindgen(js_name = rotationAngleBetween)]
pub fn rotation_angle_between(a: NumberArray, b: NumberArray) -> Result<f64, JsValue> {
    Ok(quat::rotation_angle_between(args::nonzero_quaternion("a", &a)?, args::nonzero_quaternion("b", &b)?))
}

/// `a` wrapped into (−π, π].
#[wasm_bindgen(js_name = wrapAngle)]
pub fn wrap_angle(a: f64) -> Result<f64, JsValue> {
    Ok(euler::wrap_angle(args::number("a", a)?))
}

/// Naive angle interpolation `a + (b − a)·t`.
#[wasm_bindgen(js_name = lerpAngleNaive)]
pub fn lerp_angle_naive(a: f64, b: f64, t: f64) -> Result<f64, JsValue> {
    Ok(euler::lerp_angle_naive(args::number("a", a)?, args::number("b", b)?, args::number("t", t)?))
}

/// Wrap-aware angle interpolation: the short way round (170° → −170° turns 20°).
#[wasm_bindgen(js_name = lerpAngleShortest)]
pub fn lerp_angle_shortest(a: f64, b: f64, t: f64) -> Result<f64, JsValue> {
    Ok(euler::lerp_angle_shortest(args::number("a", a)?, args::number("b", b)?, args::number("t", t)?))
}

/// The shortest rotation taking the direction of `from` to that of `to` (180°: about some perpendicular axis).
#[wasm_bindgen(js_name = quatFromTwoVectors)]
pub fn quat_from_two_vectors(from: NumberArray, to: NumberArray) -> Result<Vec<f64>, JsValue> {
    let (a, b) = (args::vector("from", &from)?, args::vector("to", &to)?);
    quat::from_rotation_arc(a, b)
        .map(out_quat)
        .map_err(|e| args::core_error(if a == anim_core::DVec3::ZERO { "from" } else { "to" }, e))
}

/// The orientation whose +z looks along `forward` with +y as close to `up` as possible (a camera's "up").
#[wasm_bindgen(js_name = lookRotation)]
pub fn look_rotation(forward: NumberArray, up: NumberArray) -> Result<Vec<f64>, JsValue> {
    let (f, u) = (args::vector("forward", &forward)?, args::vector("up", &up)?);
    quat::look_rotation(f, u)
        .map(|q| out_quat(quat::canonical(q)))
        .map_err(|e| args::core_error(if f == anim_core::DVec3::ZERO { "forward" } else { "up" }, e))
}

/// `{ orthogonality, determinant, columnLengths }`: how far any 3×3 matrix is from a rotation.
#[wasm_bindgen(js_name = mat3Defect, unchecked_return_type = "{ orthogonality: number; determinant: number; columnLengths: Float64Array }")]
pub fn mat3_defect(m: NumberArray) -> Result<JsValue, JsValue> {
    let m = args::matrix("m", &m)?;
    let (e, det) = matrix::rotation_defect(&m);
    let lengths: Vec<f64> = (0..3).map(|c| m.col(c).length()).collect();
    let obj = js_sys::Object::new();
    js_sys::Reflect::set(&obj, &"orthogonality".into(), &e.into())?;
    js_sys::Reflect::set(&obj, &"determinant".into(), &det.into())?;
    js_sys::Reflect::set(&obj, &"columnLengths".into(), &js_sys::Float64Array::from(lengths.as_slice()))?;
    Ok(obj.into())
}

/// Slide 12's "Euler interpolation": each of yaw, pitch, roll interpolated on its own (no wrapping),
/// `a` and `b` as `[yaw, pitch, roll]`.
#[wasm_bindgen(js_name = lerpYpr)]
pub fn lerp_ypr(a: NumberArray, b: NumberArray, t: f64) -> Result<Vec<f64>, JsValue> {
    let (a, b) = (args::numbers("a", &a, 3)?, args::numbers("b", &b, 3)?);
    Ok(ypr_out(euler::lerp_ypr(Ypr::new(a[0], a[1], a[2]), Ypr::new(b[0], b[1], b[2]), args::number("t", t)?)))
}

/// The orientations of the gimbal rings of a yaw/pitch/roll triple, outermost (yaw) first: 12 numbers,
/// 3 quaternions, each turning a ring drawn about its own z onto its gimbal axis (slide 12).
#[wasm_bindgen(js_name = gimbalRings)]
pub fn gimbal_rings(yaw: f64, pitch: f64, roll: f64) -> Result<Vec<f64>, JsValue> {
    let (y, p, r) = angles(yaw, pitch, roll)?;
    Ok(euler::gimbal_rings(Ypr::new(y, p, r)).iter().flat_map(|q| out_quat(*q)).collect())
}

/// Slide 9's naive average `(A + B)/2` of two matrices (9 numbers row-major each); not a rotation in general.
#[wasm_bindgen(js_name = mat3Average)]
pub fn mat3_average(a: NumberArray, b: NumberArray) -> Result<Vec<f64>, JsValue> {
    Ok(out_mat3(matrix::average(&args::matrix("a", &a)?, &args::matrix("b", &b)?)))
}
