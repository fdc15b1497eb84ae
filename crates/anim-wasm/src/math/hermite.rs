//! The Hermite basis, Hermite and Bézier curves, and slide 4's ease-in (anim-core's `hermite`; slides 4–5).
//! Points are numbers or arrays of any dimension, all of one shape.

use crate::args::{self, NumberOrArray};
use anim_core::hermite;
use wasm_bindgen::prelude::*;

/// `[H0(u), H1(u), H2(u), H3(u)]`, the Hermite basis of slide 5.
#[wasm_bindgen(js_name = hermiteBasis)]
pub fn hermite_basis(u: f64) -> Result<Vec<f64>, JsValue> {
    args::finite("u", hermite::basis(args::number("u", u)?).to_vec())
}

/// `[H0'(u), H1'(u), H2'(u), H3'(u)]`, the derivatives of the basis.
#[wasm_bindgen(js_name = hermiteBasisDerivative)]
pub fn hermite_basis_derivative(u: f64) -> Result<Vec<f64>, JsValue> {
    args::finite("u", hermite::basis_derivative(args::number("u", u)?).to_vec())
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
    curve_point([("x0", &x0), ("v0", &v0), ("v1", &v1), ("x1", &x1)], u, hermite::curve)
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
    let names = "p0, v0, p1, u0, u1, u";
    args::map_components(names, &p, scalar, |c| f(c[0], c[1], c[2], u0, u1, u).map_err(|e| args::core_error("u1", e)))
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
    curve_point([("p0", &p0), ("p1", &p1), ("p2", &p2), ("p3", &p3)], u, hermite::bezier)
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
    convert([("x0", &x0), ("v0", &v0), ("v1", &v1), ("x1", &x1)], hermite::hermite_to_bezier)
}

/// Hermite data `[x0, v0, v1, x1]` of the Bézier curve `p0 … p3`: `v0 = 3(p1 − p0)`, `v1 = 3(p3 − p2)`.
#[wasm_bindgen(js_name = bezierToHermite, unchecked_return_type = "Array<number | Float64Array>")]
pub fn bezier_to_hermite(
    p0: NumberOrArray,
    p1: NumberOrArray,
    p2: NumberOrArray,
    p3: NumberOrArray,
) -> Result<js_sys::Array, JsValue> {
    convert([("p0", &p0), ("p1", &p1), ("p2", &p2), ("p3", &p3)], hermite::bezier_to_hermite)
}

/// A curve of four points of one shape at `u`, component by component (a number or a `Float64Array`).
fn curve_point(
    points: [(&str, &JsValue); 4],
    u: f64,
    f: fn(f64, f64, f64, f64, f64) -> f64,
) -> Result<JsValue, JsValue> {
    let u = args::number("u", u)?;
    let (p, scalar) = args::points(&points)?;
    let names = format!("{}, {}, {}, {}, u", points[0].0, points[1].0, points[2].0, points[3].0);
    args::map_components(&names, &p, scalar, |c| Ok(f(c[0], c[1], c[2], c[3], u)))
}

/// Four points of one shape turned into four others, component by component (between Hermite data and
/// Bézier control points).
type Convert4 = fn(f64, f64, f64, f64) -> (f64, f64, f64, f64);

fn convert(points: [(&str, &JsValue); 4], f: Convert4) -> Result<js_sys::Array, JsValue> {
    let (p, scalar) = args::points(&points)?;
    let names = format!("{}, {}, {}, {}", points[0].0, points[1].0, points[2].0, points[3].0);
    let out = js_sys::Array::new();
    for k in 0..4 {
        out.push(&args::map_components(&names, &p, scalar, |c| {
            let r = f(c[0], c[1], c[2], c[3]);
            Ok([r.0, r.1, r.2, r.3][k])
        })?);
    }
    Ok(out)
}
