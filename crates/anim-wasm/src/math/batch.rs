//! Batches over `Float32Array`s: 4 floats per quaternion `w, x, y, z`, 9 per matrix (row-major).
//! Inputs are copied into wasm memory once per call and the result copied into `out`.

use crate::args::{self, F32Array, NumberOrF32Array};
use anim_core::{ErrorParam, batch};
use wasm_bindgen::prelude::*;

fn read(name: &str, v: &JsValue) -> Result<Vec<f32>, JsValue> {
    let d = args::f32_array(name, v)?.to_vec();
    // One (vectorised) pass to keep the promise of no silent NaN: a non-finite input is named, not propagated.
    if let Some(i) = batch::first_non_finite(&d) {
        return Err(args::not_finite_at(name, i, f64::from(d[i])));
    }
    Ok(d)
}

fn write(out: &js_sys::Float32Array, data: &[f32]) {
    out.copy_from(data);
}

fn out_array(name: &str, v: &JsValue, len: usize) -> Result<js_sys::Float32Array, JsValue> {
    let out = args::f32_array(name, v)?;
    if out.length() as usize != len {
        return Err(args::wrong_length(name, len, out.length() as usize, "floats"));
    }
    Ok(out)
}

/// Quaternions: whole ones, every component finite and within ±`batch::MAX_COMPONENT` (one vectorised pass).
fn quats(name: &str, v: &JsValue) -> Result<Vec<f32>, JsValue> {
    let d = args::f32_array(name, v)?.to_vec();
    args::batch_components(name, &d)?;
    args::whole_items(name, d.len(), 4, "quaternion")?;
    Ok(d)
}

fn same_len(name: &str, d: &[f32], len: usize) -> Result<(), JsValue> {
    if d.len() == len {
        Ok(())
    } else {
        Err(args::fail(
            name,
            "wrong-length",
            format!("{name} must have {len} floats like a, got {}", d.len()),
            &[("expected", ErrorParam::Count(len)), ("actual", ErrorParam::Count(d.len()))],
        ))
    }
}

/// Two input arrays, the caller's output array, and a zeroed buffer for the result.
type Pair = (Vec<f32>, Vec<f32>, js_sys::Float32Array, Vec<f32>);

/// The quaternion arrays `a`, `b` (4n floats each), the output array (4n), and a zeroed result buffer.
fn pair(a: &JsValue, b: &JsValue, out: &JsValue) -> Result<Pair, JsValue> {
    let a = quats("a", a)?;
    let b = quats("b", b)?;
    same_len("b", &b, a.len())?;
    let out = out_array("out", out, a.len())?;
    let result = vec![0.0f32; a.len()];
    Ok((a, b, out, result))
}

/// `n` slerps **by the shortest arc** (each `b[i]` flipped to `−b[i]` when `a[i]·b[i] < 0`, unlike
/// [`crate::math::interp::slerp`], the slide's formula) into `out`: `t` one number for all, or a
/// `Float32Array` of `n`, each in `[0, 1]`. Components must lie within ±1.15e18 (`batch::MAX_COMPONENT`).
#[wasm_bindgen(js_name = slerpBatch)]
pub fn slerp_batch(a: F32Array, b: F32Array, t: NumberOrF32Array, out: F32Array) -> Result<(), JsValue> {
    let (a, b, out, mut result) = pair(&a, &b, &out)?;
    if let Some(t) = t.as_f64() {
        let t = args::in_range("t", t, 0.0, 1.0)? as f32;
        batch::slerp(&a, &b, t, &mut result).map_err(|e| args::core_error("a", e))?;
    } else {
        if !t.is_instance_of::<js_sys::Float32Array>() {
            return Err(args::fail("t", "not-a-number-or-float32array", "t must be a number or a Float32Array", &[]));
        }
        let ts = read("t", &t)?;
        args::fractions("t", &ts)?;
        if ts.len() * 4 != a.len() {
            return Err(args::fail(
                "t",
                "wrong-length",
                format!("t must have {} floats (one per quaternion), got {}", a.len() / 4, ts.len()),
                &[("expected", ErrorParam::Count(a.len() / 4)), ("actual", ErrorParam::Count(ts.len()))],
            ));
        }
        batch::slerp_each(&a, &b, &ts, &mut result).map_err(|e| args::core_error("t", e))?;
    }
    write(&out, &result);
    Ok(())
}

/// `n` normalised lerps **by the shortest arc** (with the same flip as [`slerp_batch`], unlike
/// [`crate::math::interp::nlerp`]) into `out`; `t` in `[0, 1]`.
#[wasm_bindgen(js_name = nlerpBatch)]
pub fn nlerp_batch(a: F32Array, b: F32Array, t: f64, out: F32Array) -> Result<(), JsValue> {
    let (a, b, out, mut result) = pair(&a, &b, &out)?;
    batch::nlerp(&a, &b, args::in_range("t", t, 0.0, 1.0)? as f32, &mut result)
        .map_err(|e| args::core_error("a", e))?;
    write(&out, &result);
    Ok(())
}

/// `n` Hamilton products `a[i]·b[i]` into `out`.
#[wasm_bindgen(js_name = quatMulBatch)]
pub fn quat_mul_batch(a: F32Array, b: F32Array, out: F32Array) -> Result<(), JsValue> {
    let (a, b, out, mut result) = pair(&a, &b, &out)?;
    batch::mul(&a, &b, &mut result).map_err(|e| args::core_error("a", e))?;
    write(&out, &result);
    Ok(())
}

/// `n` rotation matrices (9 floats each, row-major) of unit quaternions into `out` (9n floats).
#[wasm_bindgen(js_name = quatToMat3Batch)]
pub fn quat_to_mat3_batch(q: F32Array, out: F32Array) -> Result<(), JsValue> {
    let q = quats("q", &q)?;
    let out = out_array("out", &out, q.len() / 4 * 9)?;
    let mut result = vec![0.0f32; q.len() / 4 * 9];
    batch::quat_to_mat3(&q, &mut result).map_err(|e| args::core_error("q", e))?;
    write(&out, &result);
    Ok(())
}
