//! Yaw/pitch/roll in the lecture's convention, the aviation convention, any of the 24 Euler orders, angle
//! wrapping, Euler interpolation and the gimbal rings (anim-core's `euler`; slides 10–12). Angles in radians.

use crate::args::{self, NumberArray, out_mat3, out_quat};
use anim_core::euler::{self, EulerOrder, Ypr};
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
    // The check above is EulerOrder::new's: three axes, no two neighbours equal.
    EulerOrder::new([a[0], a[1], a[2]], intrinsic).ok_or_else(|| {
        args::fail("axes", "bad-euler-axes", "axes must be three of X, Y, Z with no two neighbours equal", &[])
    })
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

/// `a` wrapped into (−π, π].
#[wasm_bindgen(js_name = wrapAngle)]
pub fn wrap_angle(a: f64) -> Result<f64, JsValue> {
    Ok(euler::wrap_angle(args::number("a", a)?))
}

/// Naive angle interpolation `a + (b − a)·t`.
#[wasm_bindgen(js_name = lerpAngleNaive)]
pub fn lerp_angle_naive(a: f64, b: f64, t: f64) -> Result<f64, JsValue> {
    args::finite_number(
        "a, b, t",
        euler::lerp_angle_naive(args::number("a", a)?, args::number("b", b)?, args::number("t", t)?),
    )
}

/// Wrap-aware angle interpolation: the short way round (170° → −170° turns 20°).
#[wasm_bindgen(js_name = lerpAngleShortest)]
pub fn lerp_angle_shortest(a: f64, b: f64, t: f64) -> Result<f64, JsValue> {
    args::finite_number(
        "a, b, t",
        euler::lerp_angle_shortest(args::number("a", a)?, args::number("b", b)?, args::number("t", t)?),
    )
}

/// Slide 12's "Euler interpolation": each of yaw, pitch, roll interpolated on its own (no wrapping),
/// `a` and `b` as `[yaw, pitch, roll]`.
#[wasm_bindgen(js_name = lerpYpr)]
pub fn lerp_ypr(a: NumberArray, b: NumberArray, t: f64) -> Result<Vec<f64>, JsValue> {
    let (a, b) = (args::numbers("a", &a, 3)?, args::numbers("b", &b, 3)?);
    let r = euler::lerp_ypr(Ypr::new(a[0], a[1], a[2]), Ypr::new(b[0], b[1], b[2]), args::number("t", t)?);
    args::finite("a, b, t", ypr_out(r))
}

/// The orientations of the gimbal rings of a yaw/pitch/roll triple, outermost (yaw) first: 12 numbers,
/// 3 quaternions, each turning a ring drawn about its own z onto its gimbal axis (slide 12).
#[wasm_bindgen(js_name = gimbalRings)]
pub fn gimbal_rings(yaw: f64, pitch: f64, roll: f64) -> Result<Vec<f64>, JsValue> {
    let (y, p, r) = angles(yaw, pitch, roll)?;
    Ok(euler::gimbal_rings(Ypr::new(y, p, r)).iter().flat_map(|q| out_quat(*q)).collect())
}

/// The other triple `[a, b, c]` of the same rotation in the order `axes` (slide 12's pair, for any of the 24):
/// `(a + π, π − b, c + π)` for Tait–Bryan orders, `(a + π, −b, c + π)` for proper Euler orders, wrapped
/// into (−π, π].
#[wasm_bindgen(js_name = equivalentEuler)]
pub fn equivalent_euler(
    axes: js_sys::JsString,
    intrinsic: js_sys::Boolean,
    a: f64,
    b: f64,
    c: f64,
) -> Result<Vec<f64>, JsValue> {
    let o = order(&axes, &intrinsic)?;
    let (a, b, c) = o.equivalent(args::number("a", a)?, args::number("b", b)?, args::number("c", c)?);
    Ok(vec![a, b, c])
}

/// How far the middle angle `b` of the order `axes` is from its gimbal lock: `|cos b|` for Tait–Bryan orders
/// (lock at ±90°), `|sin b|` for proper Euler orders (lock at 0° and 180°); 0 at the lock.
#[wasm_bindgen(js_name = eulerLockDistance)]
pub fn euler_lock_distance(axes: js_sys::JsString, b: f64) -> Result<f64, JsValue> {
    let o = order(&axes, &JsValue::TRUE)?;
    Ok(o.lock_distance(args::number("b", b)?))
}
