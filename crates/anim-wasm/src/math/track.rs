//! Keyframe tracks, sampled at many times in one call.

use crate::args::{self, NumberArray, out_quat};
use anim_core::track::{
    OrientationInterp, OrientationKey, OrientationTrack, PositionInterp, PositionKey, PositionTrack,
};
use anim_core::{DVec3, quat};
use wasm_bindgen::prelude::*;

fn times(name: &str, v: &JsValue) -> Result<Vec<f64>, JsValue> {
    args::any_numbers(name, v)
}

/// Positions (flat, 3 numbers per time) of a position track sampled at `at`. Keys: `times` (strictly
/// increasing), `values` and `tangents` (3 numbers per key; tangents used by `"hermite"` only).
/// `mode`: `"linear"`, `"hermite"`, `"catmull-rom"` or `"ease-in-out"`. Clamped outside the keys.
#[wasm_bindgen(js_name = samplePositionTrack)]
pub fn sample_position_track(
    key_times: NumberArray,
    values: NumberArray,
    tangents: NumberArray,
    #[wasm_bindgen(unchecked_param_type = "'linear' | 'hermite' | 'catmull-rom' | 'ease-in-out'")] mode: JsValue,
    at: NumberArray,
) -> Result<Vec<f64>, JsValue> {
    let track = position_track(&key_times, &values, &tangents, &mode)?;
    let at = times("at", &at)?;
    Ok(at.iter().flat_map(|&s| track.sample(s).to_array()).collect())
}

/// Each key's velocity (units per second, 3 numbers per key) as the track's `mode` sets it: the key's
/// own tangent for `"hermite"`; `(p_{i+1} − p_{i−1}) / (t_{i+1} − t_{i−1})` for `"catmull-rom"` (one-sided
/// at the ends); 0 for `"ease-in-out"` (and for `"linear"`, whose segments are straight lines, not Hermite
/// curves). For `"hermite"`, `"catmull-rom"` and `"ease-in-out"` the track is the Hermite curve through the
/// keys with these velocities: what a glTF `CUBICSPLINE` sampler holds as its in- and out-tangents.
#[wasm_bindgen(js_name = positionTrackTangents)]
pub fn position_track_tangents(
    key_times: NumberArray,
    values: NumberArray,
    tangents: NumberArray,
    #[wasm_bindgen(unchecked_param_type = "'linear' | 'hermite' | 'catmull-rom' | 'ease-in-out'")] mode: JsValue,
) -> Result<Vec<f64>, JsValue> {
    let track = position_track(&key_times, &values, &tangents, &mode)?;
    let out: Vec<f64> = (0..track.keys().len()).flat_map(|i| track.key_velocity(i).to_array()).collect();
    // A difference of values near ±1.8e308, or a tiny time step, passes f64's range.
    args::finite("times, values", out)
}

/// A position track from the JS arguments (see [`sample_position_track`]).
fn position_track(
    key_times: &JsValue,
    values: &JsValue,
    tangents: &JsValue,
    mode: &JsValue,
) -> Result<PositionTrack, JsValue> {
    let t = times("times", key_times)?;
    let v = args::numbers("values", values, 3 * t.len())?;
    let g = args::numbers("tangents", tangents, 3 * t.len())?;
    let mode = match args::choice("mode", mode, &["linear", "hermite", "catmull-rom", "ease-in-out"])? {
        "linear" => PositionInterp::Linear,
        "hermite" => PositionInterp::Hermite,
        "catmull-rom" => PositionInterp::CatmullRom,
        _ => PositionInterp::EaseInOut,
    };
    let keys = (0..t.len())
        .map(|i| PositionKey {
            time: t[i],
            value: DVec3::new(v[3 * i], v[3 * i + 1], v[3 * i + 2]),
            tangent: DVec3::new(g[3 * i], g[3 * i + 1], g[3 * i + 2]),
        })
        .collect();
    PositionTrack::new(keys, mode).map_err(|e| args::core_error("times", e))
}

/// Orientations (flat, 4 numbers `w, x, y, z` per time) of an orientation track sampled at `at`. Keys:
/// `times` (strictly increasing) and `rotations` (4 numbers per key, non-zero). `mode`: `"slerp"`,
/// `"squad"` or `"euler"` (naive yaw/pitch/roll interpolation, for comparison).
#[wasm_bindgen(js_name = sampleOrientationTrack)]
pub fn sample_orientation_track(
    key_times: NumberArray,
    rotations: NumberArray,
    #[wasm_bindgen(unchecked_param_type = "'slerp' | 'squad' | 'euler'")] mode: JsValue,
    at: NumberArray,
) -> Result<Vec<f64>, JsValue> {
    let t = times("times", &key_times)?;
    let r = args::numbers("rotations", &rotations, 4 * t.len())?;
    let mode = match args::choice("mode", &mode, &["slerp", "squad", "euler"])? {
        "slerp" => OrientationInterp::Slerp,
        "squad" => OrientationInterp::Squad,
        _ => OrientationInterp::Euler,
    };
    let keys: Vec<OrientationKey> = (0..t.len())
        .map(|i| OrientationKey {
            time: t[i],
            rotation: quat::from_wxyz([r[4 * i], r[4 * i + 1], r[4 * i + 2], r[4 * i + 3]]),
        })
        .collect();
    let track = OrientationTrack::new(&keys, mode).map_err(|e| args::core_error("rotations", e))?;
    let at = times("at", &at)?;
    Ok(at.iter().flat_map(|&s| out_quat(track.sample(s))).collect())
}
