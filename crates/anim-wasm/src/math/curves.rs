//! Hermite, ease-in, Bézier and the camera filters. Points are numbers or arrays of numbers (any
//! dimension, all of one shape); a number in gives a number out, arrays give a `Float64Array`.

use crate::args::{self, NumberArray, NumberOrArray};
use anim_core::{DVec3, ErrorParam, follow, hermite};
use wasm_bindgen::prelude::*;

/// `[H0(u), H1(u), H2(u), H3(u)]`, the Hermite basis of slide 5.
#[wasm_bindgen(js_name = hermiteBasis)]
pub fn hermite_basis(u: f64) -> Result<Vec<f64>, JsValue> {
    Ok(hermite::basis(args::number("u", u)?).to_vec())
}

/// `[H0'(u), H1'(u), H2'(u), H3'(u)]`, the derivatives of the basis.
#[wasm_bindgen(js_name = hermiteBasisDerivative)]
pub fn hermite_basis_derivative(u: f64) -> Result<Vec<f64>, JsValue> {
    Ok(hermite::basis_derivative(args::number("u", u)?).to_vec())
}

/// The Hermite curve `x0·H0(u) + v0·H1(u) + v1·H2(u) + x1·H3(u)`.
#[wasm_bindgen(unchecked_return_type = "number | Float64Array")]
pub fn hermite(
    x0: NumberOrArray,
    v0: NumberOrArray,
    v1: NumberOrArray,
    x1: NumberOrArray,
    u: f64,
) -> Result<JsValue, JsValue> {
    let u = args::number("u", u)?;
    let (p, scalar) = args::points(&[("x0", &x0), ("v0", &v0), ("v1", &v1), ("x1", &x1)])?;
    args::map_components(&p, scalar, |c| Ok(hermite::curve(c[0], c[1], c[2], c[3], u)))
}

/// Slide 4's ease-in: at `u0` at `p0` with velocity `v0`, stopped at `p1` at `u1`; `u` clamped to `[u0, u1]`.
#[wasm_bindgen(js_name = easeIn, unchecked_return_type = "number | Float64Array")]
pub fn ease_in(
    p0: NumberOrArray,
    v0: NumberOrArray,
    p1: NumberOrArray,
    u0: f64,
    u1: f64,
    u: f64,
) -> Result<JsValue, JsValue> {
    ease(&p0, &v0, &p1, u0, u1, u, hermite::ease_in)
}

/// Checks the ease-in arguments of [`ease_in`] and [`ease_in_velocity`] and applies `f` per component.
fn ease(
    p0: &JsValue,
    v0: &JsValue,
    p1: &JsValue,
    u0: f64,
    u1: f64,
    u: f64,
    f: fn(f64, f64, f64, f64, f64, f64) -> Result<f64, anim_core::AnimError>,
) -> Result<JsValue, JsValue> {
    // anim-core checks the interval (u1 > u0) and says so with AnimError::EmptyInterval.
    let (u0, u1, u) = (args::number("u0", u0)?, args::number("u1", u1)?, args::number("u", u)?);
    let (p, scalar) = args::points(&[("p0", p0), ("v0", v0), ("p1", p1)])?;
    args::map_components(&p, scalar, |c| f(c[0], c[1], c[2], u0, u1, u).map_err(|e| args::core_error("u1", e)))
}

/// The velocity of [`ease_in`] at `u` (per unit of `u`).
#[wasm_bindgen(js_name = easeInVelocity, unchecked_return_type = "number | Float64Array")]
pub fn ease_in_velocity(
    p0: NumberOrArray,
    v0: NumberOrArray,
    p1: NumberOrArray,
    u0: f64,
    u1: f64,
    u: f64,
) -> Result<JsValue, JsValue> {
    ease(&p0, &v0, &p1, u0, u1, u, hermite::ease_in_velocity)
}

/// The cubic Bézier point with control points `p0 … p3`, computed through the Hermite form of slide 5.
#[wasm_bindgen(js_name = bezierPoint, unchecked_return_type = "number | Float64Array")]
pub fn bezier_point(
    p0: NumberOrArray,
    p1: NumberOrArray,
    p2: NumberOrArray,
    p3: NumberOrArray,
    u: f64,
) -> Result<JsValue, JsValue> {
    let u = args::number("u", u)?;
    let (p, scalar) = args::points(&[("p0", &p0), ("p1", &p1), ("p2", &p2), ("p3", &p3)])?;
    args::map_components(&p, scalar, |c| Ok(hermite::bezier(c[0], c[1], c[2], c[3], u)))
}

/// Slide 6: `(1 − α)·c + α·target`, `α ∈ [0, 1]`.
#[wasm_bindgen(js_name = followStep, unchecked_return_type = "number | Float64Array")]
pub fn follow_step(c: NumberOrArray, target: NumberOrArray, alpha: f64) -> Result<JsValue, JsValue> {
    let alpha = args::in_range("alpha", alpha, 0.0, 1.0)?;
    let (p, scalar) = args::points(&[("c", &c), ("target", &target)])?;
    args::map_components(&p, scalar, |x| Ok(follow::step(x[0], x[1], alpha)))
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
    args::map_components(&p, scalar, |x| Ok(follow::step_predictive(x[0], x[1], x[2], alpha)))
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

/// Bézier control points `[p0, p1, p2, p3]` of the Hermite curve `(x0, v0, v1, x1)`: `p1 = x0 + v0/3`,
/// `p2 = x1 − v1/3` (each point a number or an array, as given).
#[wasm_bindgen(js_name = hermiteToBezier, unchecked_return_type = "Array<number | Float64Array>")]
pub fn hermite_to_bezier(
    x0: NumberOrArray,
    v0: NumberOrArray,
    v1: NumberOrArray,
    x1: NumberOrArray,
) -> Result<js_sys::Array, JsValue> {
    let (p, scalar) = args::points(&[("x0", &x0), ("v0", &v0), ("v1", &v1), ("x1", &x1)])?;
    let out = js_sys::Array::new();
    for k in 0..4 {
        out.push(&args::map_components(&p, scalar, |c| {
            let b = hermite::hermite_to_bezier(c[0], c[1], c[2], c[3]);
            Ok([b.0, b.1, b.2, b.3][k])
        })?);
    }
    Ok(out)
}

/// Hermite data `[x0, v0, v1, x1]` of the Bézier curve `p0 … p3`: `v0 = 3(p1 − p0)`, `v1 = 3(p3 − p2)`.
#[wasm_bindgen(js_name = bezierToHermite, unchecked_return_type = "Array<number | Float64Array>")]
pub fn bezier_to_hermite(
    p0: NumberOrArray,
    p1: NumberOrArray,
    p2: NumberOrArray,
    p3: NumberOrArray,
) -> Result<js_sys::Array, JsValue> {
    let (p, scalar) = args::points(&[("p0", &p0), ("p1", &p1), ("p2", &p2), ("p3", &p3)])?;
    let out = js_sys::Array::new();
    for k in 0..4 {
        out.push(&args::map_components(&p, scalar, |c| {
            let h = hermite::bezier_to_hermite(c[0], c[1], c[2], c[3]);
            Ok([h.0, h.1, h.2, h.3][k])
        })?);
    }
    Ok(out)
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
    if t.len() % dim != 0 {
        return Err(args::fail(
            "targets",
            "wrong-length",
            format!("targets must hold {dim} numbers per sample (like start), got {}", t.len()),
            &[("expected", ErrorParam::Count(dim)), ("actual", ErrorParam::Count(t.len()))],
        ));
    }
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
            format!("period must be positive, got {period}"),
            &[("value", ErrorParam::Number(period))],
        ));
    }
    let points: Vec<[f64; 2]> = match &drawn {
        Some(d) => {
            let v = args::any_numbers("drawn", d)?;
            if v.len() % 2 != 0 {
                return Err(args::fail(
                    "drawn",
                    "not-pairs",
                    format!("drawn must hold [x, z] pairs, got {} numbers", v.len()),
                    &[("actual", ErrorParam::Count(v.len()))],
                ));
            }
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
    Ok(args::out_vec3(follow::target_position(path, t, period)))
}

/// The distance from camera to target after each step, `‖c_{i+1} − T_{i+1}‖`: `cameras` as
/// [`follow_simulate`] returns them (`n + 1` positions of 3), `targets` its `n` targets (flat, 3 each).
#[wasm_bindgen(js_name = followLagDistances)]
pub fn follow_lag_distances(cameras: NumberArray, targets: NumberArray) -> Result<Vec<f64>, JsValue> {
    let vecs = |name: &str, v: &JsValue| -> Result<Vec<DVec3>, JsValue> {
        let n = args::any_numbers(name, v)?;
        if n.len() % 3 != 0 {
            return Err(args::fail(
                name,
                "not-vectors",
                format!("{name} must hold 3 numbers per position, got {}", n.len()),
                &[("actual", ErrorParam::Count(n.len()))],
            ));
        }
        Ok(n.chunks_exact(3).map(|c| DVec3::new(c[0], c[1], c[2])).collect())
    };
    let (c, t) = (vecs("cameras", &cameras)?, vecs("targets", &targets)?);
    follow::lag_distances(&c, &t).map_err(|e| args::core_error("cameras", e))
}

/// The orientation of a target flying nose first (+z) along `velocity`; the identity at rest.
#[wasm_bindgen(js_name = followHeading)]
pub fn follow_heading(velocity: NumberArray) -> Result<Vec<f64>, JsValue> {
    Ok(args::out_quat(follow::heading(args::vector("velocity", &velocity)?)))
}
