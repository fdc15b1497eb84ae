//! Reading JS arguments: arrays or typed arrays of finite numbers of a fixed length, each failure a
//! JS `Error` whose message names the argument and what is wrong with it.

use anim_core::{AnimError, DMat3, DQuat, DVec3, quat};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

/// A JS `Error` with `message`.
pub fn error(message: impl AsRef<str>) -> JsValue {
    js_sys::Error::new(message.as_ref()).into()
}

/// A JS `Error` for an anim-core error about argument `name`.
pub fn core_error(name: &str, e: AnimError) -> JsValue {
    error(format!("{name}: {e}"))
}

/// A finite number.
pub fn number(name: &str, v: f64) -> Result<f64, JsValue> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(error(format!("{name} must be a finite number, got {v}")))
    }
}

/// The numbers of an `Array`, `Float64Array` or `Float32Array`, all finite, exactly `len` of them.
pub fn numbers(name: &str, v: &JsValue, len: usize) -> Result<Vec<f64>, JsValue> {
    let values = any_numbers(name, v)?;
    if values.len() != len {
        return Err(error(format!(
            "{name} must have {len} numbers, got {}",
            values.len()
        )));
    }
    Ok(values)
}

/// The numbers of an `Array`, `Float64Array` or `Float32Array`, all finite, any length.
pub fn any_numbers(name: &str, v: &JsValue) -> Result<Vec<f64>, JsValue> {
    let values: Vec<f64> = if let Some(a) = v.dyn_ref::<js_sys::Float64Array>() {
        a.to_vec()
    } else if let Some(a) = v.dyn_ref::<js_sys::Float32Array>() {
        a.to_vec().into_iter().map(f64::from).collect()
    } else if js_sys::Array::is_array(v) {
        let a: &js_sys::Array = v.unchecked_ref();
        let mut out = Vec::with_capacity(a.length() as usize);
        for (i, item) in a.iter().enumerate() {
            match item.as_f64() {
                Some(x) => out.push(x),
                None => {
                    return Err(error(format!(
                        "{name}[{i}] must be a number, got {}",
                        type_name(&item)
                    )));
                }
            }
        }
        out
    } else {
        return Err(error(format!(
            "{name} must be an array of numbers, got {}",
            type_name(v)
        )));
    };
    if let Some(i) = values.iter().position(|x| !x.is_finite()) {
        return Err(error(format!(
            "{name}[{i}] must be a finite number, got {}",
            values[i]
        )));
    }
    Ok(values)
}

fn type_name(v: &JsValue) -> String {
    v.js_typeof()
        .as_string()
        .unwrap_or_else(|| "unknown".into())
}

/// A quaternion `[w, x, y, z]`, any norm.
pub fn quaternion(name: &str, v: &JsValue) -> Result<DQuat, JsValue> {
    let n = numbers(name, v, 4)?;
    Ok(quat::from_wxyz([n[0], n[1], n[2], n[3]]))
}

/// A non-zero quaternion `[w, x, y, z]`.
pub fn nonzero_quaternion(name: &str, v: &JsValue) -> Result<DQuat, JsValue> {
    let q = quaternion(name, v)?;
    if quat::normalize(q).is_err() {
        return Err(error(format!(
            "{name} must be a non-zero quaternion, got [0, 0, 0, 0]"
        )));
    }
    Ok(q)
}

/// A vector `[x, y, z]`.
pub fn vector(name: &str, v: &JsValue) -> Result<DVec3, JsValue> {
    let n = numbers(name, v, 3)?;
    Ok(DVec3::new(n[0], n[1], n[2]))
}

/// A 3×3 matrix, 9 numbers row-major.
pub fn matrix(name: &str, v: &JsValue) -> Result<DMat3, JsValue> {
    let n = numbers(name, v, 9)?;
    Ok(DMat3::from_cols_array(&[
        n[0], n[3], n[6], n[1], n[4], n[7], n[2], n[5], n[8],
    ]))
}

/// `q` as `[w, x, y, z]`.
pub fn out_quat(q: DQuat) -> Vec<f64> {
    quat::to_wxyz(q).to_vec()
}

/// `m` as 9 numbers row-major.
pub fn out_mat3(m: DMat3) -> Vec<f64> {
    m.transpose().to_cols_array().to_vec()
}

/// `v` as `[x, y, z]`.
pub fn out_vec3(v: DVec3) -> Vec<f64> {
    v.to_array().to_vec()
}
