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
    args::map_components(&p, scalar, |c| {
        Ok(hermite::curve(c[0], c[1], c[2], c[3], u))
    })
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
    let (u0, u1, u) = (
        args::number("u0", u0)?,
        args::number("u1", u1)?,
        args::number("u", u)?,
    );
    if u1 <= u0 {
        return Err(args::error(format!(
            "u1 must be greater than u0, got u0 = {u0}, u1 = {u1}"
        )));
    }
    let (p, scalar) = args::points(&[("p0", &p0), ("v0", &v0), ("p1", &p1)])?;
    args::map_components(&p, scalar, |c| {
        hermite::ease_in(c[0], c[1], c[2], u0, u1, u).map_err(|e| args::core_error("u1", e))
    })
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
    let (u0, u1, u) = (
        args::number("u0", u0)?,
        args::number("u1", u1)?,
        args::number("u", u)?,
    );
    if u1 <= u0 {
        return Err(args::error(format!(
            "u1 must be greater than u0, got u0 = {u0}, u1 = {u1}"
        )));
    }
    let (p, scalar) = args::points(&[("p0", &p0), ("v0", &v0), ("p1", &p1)])?;
    args::map_components(&p, scalar, |c| {
        hermite::ease_in_velocity(c[0], c[1], c[2], u0, u1, u)
            .map_err(|e| args::core_error("u1", e))
    })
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
    args::map_components(&p, scalar, |c| {
        Ok(hermite::bezier(c[0], c[1], c[2], c[3], u))
    })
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
    #[wasm_bindgen(js_name = cPrev, unchecked_param_type = "number | ArrayLike<number>")]
    c_prev: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] c: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] target: JsValue,
    alpha: f64,
) -> Result<JsValue, JsValue> {
    let alpha = args::in_range("alpha", alpha, 0.0, 1.0)?;
    let (p, scalar) = args::points(&[("cPrev", &c_prev), ("c", &c), ("target", &target)])?;
    args::map_components(&p, scalar, |x| {
        Ok(follow::step_predictive(x[0], x[1], x[2], alpha))
    })
}

/// `α = 1 − exp(−dt/τ)`: the same smoothing at every frame rate (τ and dt in seconds, both > 0).
#[wasm_bindgen(js_name = alphaFromTimeConstant)]
pub fn alpha_from_time_constant(tau: f64, dt: f64) -> Result<f64, JsValue> {
    follow::alpha_from_time_constant(tau, dt).map_err(|e| args::error(e.to_string()))
}
