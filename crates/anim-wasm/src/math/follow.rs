//! The camera following a target (anim-core's `follow`; slides 6–7): both filters, α from a time constant,
//! whole runs, and the follow demo's target paths, lags and headings.

use crate::args::{self, NumberArray, NumberOrArray};
use anim_core::{DVec3, ErrorParam, follow};
use wasm_bindgen::prelude::*;

/// Slide 6: `(1 − α)·c + α·target`, `α ∈ [0, 1]`.
#[wasm_bindgen(js_name = followStep, unchecked_return_type = "number | Float64Array")]
pub fn follow_step(c: NumberOrArray, target: NumberOrArray, alpha: f64) -> Result<JsValue, JsValue> {
    let alpha = args::in_range("alpha", alpha, 0.0, 1.0)?;
    let (p, scalar) = args::points(&[("c", &c), ("target", &target)])?;
    args::map_components("c, target", &p, scalar, |x| Ok(follow::step(x[0], x[1], alpha)))
}

/// Slide 7: `(1 − α)·(2c − cPrev) + α·target`, `α ∈ [0, 1]`.
#[wasm_bindgen(js_name = followStepPredictive, unchecked_return_type = "number | Float64Array")]
pub fn follow_step_predictive(
    #[wasm_bindgen(js_name = cPrev)] c_prev: NumberOrArray,
    c: NumberOrArray,
    target: NumberOrArray,
    alpha: f64,
) -> Result<JsValue, JsValue> {
    let alpha = args::in_range("alpha", alpha, 0.0, 1.0)?;
    let (p, scalar) = args::points(&[("cPrev", &c_prev), ("c", &c), ("target", &target)])?;
    args::map_components("cPrev, c, target", &p, scalar, |x| Ok(follow::step_predictive(x[0], x[1], x[2], alpha)))
}

/// `α = 1 − exp(−dt/τ)`: the same smoothing at every frame rate (τ and dt in seconds, both > 0).
#[wasm_bindgen(js_name = alphaFromTimeConstant)]
pub fn alpha_from_time_constant(tau: f64, dt: f64) -> Result<f64, JsValue> {
    let (tau, dt) = (args::number("tau", tau)?, args::number("dt", dt)?);
    follow::alpha_from_time_constant(tau, dt).map_err(|e| {
        let name = if matches!(e, anim_core::AnimError::OutOfRange { name: "dt", .. }) { "dt" } else { "tau" };
        args::core_error(name, e)
    })
}

/// The camera's positions for a target path: `targets` flat, `dim` numbers per sample (`T_1, T_2, …`),
/// `start` the camera's first position (`dim` numbers, at rest). Returns `(n + 1)·dim` numbers, `c_0` first;
/// `predictive` picks slide 7's filter over slide 6's. `α ∈ (0, 1)`.
#[wasm_bindgen(js_name = followSimulate)]
pub fn follow_simulate(
    start: NumberArray,
    targets: NumberArray,
    alpha: f64,
    predictive: bool,
) -> Result<Vec<f64>, JsValue> {
    let start = args::any_numbers("start", &start)?;
    let dim = start.len();
    if dim == 0 {
        return Err(args::fail("start", "empty", "start must not be empty", &[]));
    }
    let t = args::any_numbers("targets", &targets)?;
    args::whole_items("targets", t.len(), dim, "sample (like start)")?;
    // anim-core checks 0 < α < 1 (AnimError::OutOfRange).
    let alpha = args::number("alpha", alpha)?;
    let filter = if predictive { follow::Filter::Predictive } else { follow::Filter::Simple };
    // Component by component: the filters are linear and act on each coordinate alone.
    let n = t.len() / dim;
    let mut out = vec![0.0; (n + 1) * dim];
    for k in 0..dim {
        let series: Vec<f64> = (0..n).map(|i| t[i * dim + k]).collect();
        let c = follow::simulate(start[k], &series, alpha, filter).map_err(|e| args::core_error("alpha", e))?;
        for (i, v) in c.into_iter().enumerate() {
            out[i * dim + k] = v;
        }
    }
    Ok(out)
}

/// Where the follow demo's target is at time `t` (seconds), `period` seconds a lap, on `path`: `"circle"`,
/// `"eight"`, `"stop"` (stop and go along a square) or `"drawn"` (the polyline `drawn`, flat `[x, z]`
/// pairs in the ground plane, walked at constant speed). Returns `[x, y, z]`.
#[wasm_bindgen(js_name = followTarget)]
pub fn follow_target(
    #[wasm_bindgen(unchecked_param_type = "'circle' | 'eight' | 'stop' | 'drawn'")] path: JsValue,
    t: f64,
    period: f64,
    drawn: Option<NumberArray>,
) -> Result<Vec<f64>, JsValue> {
    let (t, period) = (args::number("t", t)?, args::number("period", period)?);
    if period <= 0.0 {
        return Err(args::fail(
            "period",
            "not-positive",
            format!("period must be positive, got {}", args::num(period)),
            &[("value", ErrorParam::Number(period))],
        ));
    }
    let points: Vec<[f64; 2]> = match &drawn {
        Some(d) => {
            let v = args::any_numbers("drawn", d)?;
            args::whole_items("drawn", v.len(), 2, "[x, z] point")?;
            v.chunks_exact(2).map(|c| [c[0], c[1]]).collect()
        }
        None => Vec::new(),
    };
    let path = match args::choice("path", &path, &["circle", "eight", "stop", "drawn"])? {
        "circle" => follow::TargetPath::Circle,
        "eight" => follow::TargetPath::FigureEight,
        "stop" => follow::TargetPath::StopAndGo,
        _ => follow::TargetPath::Drawn(&points),
    };
    // t/period is the phase: a tiny period overflows it.
    args::finite("t, period", args::out_vec3(follow::target_position(path, t, period)))
}

/// The distance from camera to target after each step, `‖c_{i+1} − T_{i+1}‖`: `cameras` as
/// `followSimulate` returns them (`n + 1` positions of 3), `targets` its `n` targets (flat, 3 each).
#[wasm_bindgen(js_name = followLagDistances)]
pub fn follow_lag_distances(cameras: NumberArray, targets: NumberArray) -> Result<Vec<f64>, JsValue> {
    let vecs = |name: &str, v: &JsValue| -> Result<Vec<DVec3>, JsValue> {
        let n = args::any_numbers(name, v)?;
        args::whole_items(name, n.len(), 3, "position")?;
        Ok(n.chunks_exact(3).map(|c| DVec3::new(c[0], c[1], c[2])).collect())
    };
    let (c, t) = (vecs("cameras", &cameras)?, vecs("targets", &targets)?);
    let lags = follow::lag_distances(&c, &t).map_err(|e| args::core_error("cameras", e))?;
    args::finite("cameras, targets", lags)
}

/// The orientation of a target flying nose first (+z) along `velocity`; the identity at rest.
#[wasm_bindgen(js_name = followHeading)]
pub fn follow_heading(velocity: NumberArray) -> Result<Vec<f64>, JsValue> {
    Ok(args::out_quat(follow::heading(args::vector("velocity", &velocity)?)))
}
