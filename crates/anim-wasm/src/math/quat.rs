//! The quaternion algebra, axis–angle, `q·v·q⁻¹`, the angle between rotations, rotation arcs and "look at"
//! (anim-core's `quat`; slides 13–16). Quaternions `[w, x, y, z]`.

use crate::args::{self, NumberArray, out_quat, out_vec3};
use anim_core::quat;
use wasm_bindgen::prelude::*;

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
            args::finite("a, b", out_quat($f(args::quaternion("a", &a)?, args::quaternion("b", &b)?)))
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
    args::finite_number("q", quat::norm(args::quaternion("q", &q)?))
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
    let r = quat::rotate(q, v).map(out_vec3).map_err(|e| args::core_error("q", e))?;
    args::finite("v", r)
}

/// The angle (radians, [0, π]) of the rotation from `a` to `b`, with `q` and `−q` as one.
#[wasm_bindgen(js_name = rotationAngleBetween)]
pub fn rotation_angle_between(a: NumberArray, b: NumberArray) -> Result<f64, JsValue> {
    Ok(quat::rotation_angle_between(args::nonzero_quaternion("a", &a)?, args::nonzero_quaternion("b", &b)?))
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

/// The rotation vector `θ·u` of a non-zero quaternion (`θ` in [0, π] radians about the unit axis `u`; `q` and
/// `−q` give one vector, the identity the zero vector).
#[wasm_bindgen(js_name = quatToRotationVector)]
pub fn quat_to_rotation_vector(q: NumberArray) -> Result<Vec<f64>, JsValue> {
    let q = args::nonzero_quaternion("q", &q)?;
    quat::to_rotation_vector(q).map(out_vec3).map_err(|e| args::core_error("q", e))
}

/// The unit quaternion of the rotation vector `r` (angle `‖r‖` radians about `r`; the zero vector is the
/// identity).
#[wasm_bindgen(js_name = quatFromRotationVector)]
pub fn quat_from_rotation_vector(r: NumberArray) -> Result<Vec<f64>, JsValue> {
    let r = args::vector("r", &r)?;
    // NaN only where ‖r‖ itself passes the largest double.
    args::finite("r", out_quat(quat::from_rotation_vector(r)))
}

/// The rotation `q` written in the frame with `axis` (`"x"`, `"y"` or `"z"`) mirrored, a left-handed frame:
/// `(w, −M v)`, the mirrored axis's component kept and the other two negated. Unity's frame is ours with x
/// mirrored (same up y, same forward z): `quatMirror(q, "x")`.
#[wasm_bindgen(js_name = quatMirror)]
pub fn quat_mirror(
    q: NumberArray,
    #[wasm_bindgen(unchecked_param_type = "'x' | 'y' | 'z'")] axis: JsValue,
) -> Result<Vec<f64>, JsValue> {
    let q = args::quaternion("q", &q)?;
    let axis = match args::choice("axis", &axis, &["x", "y", "z"])? {
        "x" => 0,
        "y" => 1,
        _ => 2,
    };
    Ok(out_quat(anim_core::convention::mirror(q, axis)))
}
