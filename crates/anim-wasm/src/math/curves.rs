//! Hermite, ease-in, Bézier and the camera filters. Points are numbers or arrays of numbers (any
//! dimension, all of one shape); a number in gives a number out, arrays give a `Float64Array`.

use crate::args;
use anim_core::{follow, hermite};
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
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] x0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] v0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] v1: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] x1: JsValue,
    u: f64,
) -> Result<JsValue, JsValue> {
    let u = args::number("u", u)?;
    let (p, scalar) = args::points(&[("x0", &x0), ("v0", &v0), ("v1", &v1), ("x1", &x1)])?;
    args::map_components(&p, scalar, |c| Ok(hermite::curve(c[0], c[1], c[2], c[3], u)))
}

/// Slide 4's ease-in: at `u0` at `p0` with velocity `v0`, stopped at `p1` at `u1`; `u` clamped to `[u0, u1]`.
#[wasm_bindgen(js_name = easeIn, unchecked_return_type = "number | Float64Array")]
pub fn ease_in(
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] p0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] v0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] p1: JsValue,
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
    let (u0, u1, u) = (args::number("u0", u0)?, args::number("u1", u1)?, args::number("u", u)?);
    if u1 <= u0 {
        return Err(args::error(format!("u1 must be greater than u0, got u0 = {u0}, u1 = {u1}")));
    }
    let (p, scalar) = args::points(&[("p0", p0), ("v0", v0), ("p1", p1)])?;
    args::map_components(&p, scalar, |c| f(c[0], c[1], c[2], u0, u1, u).map_err(|e| args::core_error("u1", e)))
}

/// The velocity of [`ease_in`] at `u` (per unit of `u`).
#[wasm_bindgen(js_name = easeInVelocity, unchecked_return_type = "number | Float64Array")]
pub fn ease_in_velocity(
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] p0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] v0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] p1: JsValue,
    u0: f64,
    u1: f64,
    u: f64,
) -> Result<JsValue, JsValue> {
    ease(&p0, &v0, &p1, u0, u1, u, hermite::ease_in_velocity)
}

/// The cubic Bézier point with control points `p0 … p3`, computed through the Hermite form of slide 5.
#[wasm_bindgen(js_name = bezierPoint, unchecked_return_type = "number | Float64Array")]
pub fn bezier_point(
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] p0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] p1: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] p2: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] p3: JsValue,
    u: f64,
) -> Result<JsValue, JsValue> {
    let u = args::number("u", u)?;
    let (p, scalar) = args::points(&[("p0", &p0), ("p1", &p1), ("p2", &p2), ("p3", &p3)])?;
    args::map_components(&p, scalar, |c| Ok(hermite::bezier(c[0], c[1], c[2], c[3], u)))
}

/// Slide 6: `(1 − α)·c + α·target`, `α ∈ [0, 1]`.
#[wasm_bindgen(js_name = followStep, unchecked_return_type = "number | Float64Array")]
pub fn follow_step(
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] c: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] target: JsValue,
    alpha: f64,
) -> Result<JsValue, JsValue> {
    let alpha = args::in_range("alpha", alpha, 0.0, 1.0)?;
    let (p, scalar) = args::points(&[("c", &c), ("target", &target)])?;
    args::map_components(&p, scalar, |x| Ok(follow::step(x[0], x[1], alpha)))
}

/// Slide 7: `(1 − α)·(2c − cPrev) + α·target`, `α ∈ [0, 1]`.
#[wasm_bindgen(js_name = followStepPredictive, unchecked_return_type = "number | Float64Array")]
pub fn follow_step_predictive(
    #[wasm_bindgen(js_name = cPrev, unchecked_param_type = "number | ArrayLike<number>")] c_prev: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] c: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] target: JsValue,
    alpha: f64,
) -> Result<JsValue, JsValue> {
    let alpha = args::in_range("alpha", alpha, 0.0, 1.0)?;
    let (p, scalar) = args::points(&[("cPrev", &c_prev), ("c", &c), ("target", &target)])?;
    args::map_components(&p, scalar, |x| Ok(follow::step_predictive(x[0], x[1], x[2], alpha)))
}

/// `α = 1 − exp(−dt/τ)`: the same smoothing at every frame rate (τ and dt in seconds, both > 0).
#[wasm_bindgen(js_name = alphaFromTimeConstant)]
pub fn alpha_from_time_constant(tau: f64, dt: f64) -> Result<f64, JsValue> {
    follow::alpha_from_time_constant(tau, dt).map_err(|e| args::error(e.to_string()))
}

/// Bézier control points `[p0, p1, p2, p3]` of the Hermite curve `(x0, v0, v1, x1)`: `p1 = x0 + v0/3`,
/// `p2 = x1 − v1/3` (each point a number or an array, as given).
#[wasm_bindgen(js_name = hermiteToBezier, unchecked_return_type = "Array<number | Float64Array>")]
pub fn hermite_to_bezier(
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] x0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] v0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] v1: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] x1: JsValue,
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
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] p0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] p1: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] p2: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] p3: JsValue,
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
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] start: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] targets: JsValue,
    alpha: f64,
    predictive: bool,
) -> Result<Vec<f64>, JsValue> {
    let start = args::any_numbers("start", &start)?;
    let dim = start.len();
    if dim == 0 {
        return Err(args::error("start must not be empty"));
    }
    let t = args::any_numbers("targets", &targets)?;
    if t.len() % dim != 0 {
        return Err(args::error(format!("targets must hold {dim} numbers per sample (like start), got {}", t.len())));
    }
    let alpha = args::number("alpha", alpha)?;
    if !(alpha > 0.0 && alpha < 1.0) {
        return Err(args::error(format!("alpha must lie in (0, 1), got {alpha}")));
    }
    let filter = if predictive { follow::Filter::Predictive } else { follow::Filter::Simple };
    // Component by component: the filters are linear and act on each coordinate alone.
    let n = t.len() / dim;
    let mut out = vec![0.0; (n + 1) * dim];
    for k in 0..dim {
        let series: Vec<f64> = (0..n).map(|i| t[i * dim + k]).collect();
        let c = follow::simulate(start[k], &series, alpha, filter).map_err(|e| args::error(e.to_string()))?;
        for (i, v) in c.into_iter().enumerate() {
            out[i * dim + k] = v;
        }
    }
    Ok(out)
}
