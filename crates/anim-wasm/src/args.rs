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
    if v.is_finite() { Ok(v) } else { Err(error(format!("{name} must be a finite number, got {v}"))) }
}

/// The numbers of an `Array`, `Float64Array` or `Float32Array`, all finite, exactly `len` of them.
pub fn numbers(name: &str, v: &JsValue, len: usize) -> Result<Vec<f64>, JsValue> {
    let values = any_numbers(name, v)?;
    if values.len() != len {
        return Err(error(format!("{name} must have {len} numbers, got {}", values.len())));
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
                    return Err(error(format!("{name}[{i}] must be a number, got {}", type_name(&item))));
                }
            }
        }
        out
    } else {
        return Err(error(format!("{name} must be an array of numbers, got {}", type_name(v))));
    };
    if let Some(i) = values.iter().position(|x| !x.is_finite()) {
        return Err(error(format!("{name}[{i}] must be a finite number, got {}", values[i])));
    }
    Ok(values)
}

fn type_name(v: &JsValue) -> String {
    v.js_typeof().as_string().unwrap_or_else(|| "unknown".into())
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
        return Err(error(format!("{name} must be a non-zero quaternion, got [0, 0, 0, 0]")));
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
    Ok(DMat3::from_cols_array(&[n[0], n[3], n[6], n[1], n[4], n[7], n[2], n[5], n[8]]))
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

/// A curve point: a number, or an array of numbers (any dimension).
#[derive(Clone, Debug, PartialEq)]
pub enum Point {
    /// A plain number.
    Scalar(f64),
    /// An array's components.
    Vector(Vec<f64>),
}

impl Point {
    fn components(&self) -> &[f64] {
        match self {
            Self::Scalar(x) => core::slice::from_ref(x),
            Self::Vector(v) => v,
        }
    }
}

/// A number or an array of finite numbers.
pub fn point(name: &str, v: &JsValue) -> Result<Point, JsValue> {
    if let Some(x) = v.as_f64() {
        return Ok(Point::Scalar(number(name, x)?));
    }
    let values = any_numbers(name, v)
        .map_err(|_| error(format!("{name} must be a number or an array of numbers, got {}", type_name(v))))?;
    if values.is_empty() {
        return Err(error(format!("{name} must not be empty")));
    }
    Ok(Point::Vector(values))
}

/// Points of one shape (all numbers, or arrays of one length), as component lists, and whether they are
/// scalars. The first point's shape is the one the others must match.
pub fn points(named: &[(&str, &JsValue)]) -> Result<(Vec<Vec<f64>>, bool), JsValue> {
    let mut out = Vec::with_capacity(named.len());
    let mut shape: Option<(bool, usize, &str)> = None;
    for (name, v) in named {
        let p = point(name, v)?;
        let this = (matches!(p, Point::Scalar(_)), p.components().len());
        match shape {
            None => shape = Some((this.0, this.1, name)),
            Some((s, n, first)) if (s, n) != this => {
                let describe = |s: bool, n: usize| {
                    if s { "a number".to_string() } else { format!("an array of {n}") }
                };
                return Err(error(format!(
                    "{name} must have the shape of {first} ({}), got {}",
                    describe(s, n),
                    describe(this.0, this.1)
                )));
            }
            _ => {}
        }
        out.push(p.components().to_vec());
    }
    Ok((out, shape.map(|s| s.0).unwrap_or(true)))
}

/// Applies `f` component by component and returns a number (scalar points) or a `Float64Array`.
pub fn map_components(
    points: &[Vec<f64>],
    scalar: bool,
    f: impl Fn(&[f64]) -> Result<f64, JsValue>,
) -> Result<JsValue, JsValue> {
    let n = points.first().map_or(0, Vec::len);
    let mut out = Vec::with_capacity(n);
    let mut args = vec![0.0; points.len()];
    for k in 0..n {
        for (a, p) in args.iter_mut().zip(points) {
            *a = p[k];
        }
        out.push(f(&args)?);
    }
    Ok(if scalar { JsValue::from_f64(out[0]) } else { js_sys::Float64Array::from(out.as_slice()).into() })
}

/// A parameter that must lie in `[lo, hi]`.
pub fn in_range(name: &str, v: f64, lo: f64, hi: f64) -> Result<f64, JsValue> {
    let v = number(name, v)?;
    if (lo..=hi).contains(&v) { Ok(v) } else { Err(error(format!("{name} must lie in [{lo}, {hi}], got {v}"))) }
}

/// A `Float32Array`.
pub fn f32_array(name: &str, v: &JsValue) -> Result<js_sys::Float32Array, JsValue> {
    v.dyn_ref::<js_sys::Float32Array>()
        .cloned()
        .ok_or_else(|| error(format!("{name} must be a Float32Array, got {}", type_name(v))))
}

/// A rotation matrix: 9 numbers row-major, orthonormal with determinant +1 within `ROTATION_TOLERANCE`.
pub fn rotation_matrix(name: &str, v: &JsValue) -> Result<DMat3, JsValue> {
    let m = matrix(name, v)?;
    let (e, det) = anim_core::matrix::rotation_defect(&m);
    if e > anim_core::matrix::ROTATION_TOLERANCE || (det - 1.0).abs() > anim_core::matrix::ROTATION_TOLERANCE {
        return Err(core_error(name, AnimError::NotARotation { orthogonality_error: e, determinant: det }));
    }
    Ok(m)
}
