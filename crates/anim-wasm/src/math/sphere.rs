//! The unit 3-sphere drawn in 3D: stereographic projection and its inverse, great circles and the slices'
//! images (anim-core's `sphere`; slides 13, 14, 16, 18). Quaternions `[w, x, y, z]`; a `pole` left out is −1.

use crate::args::{self, NumberArray, out_quat, out_vec3};
use anim_core::sphere::{self, Projected};
use anim_core::{DQuat, DVec4, ErrorParam};
use wasm_bindgen::prelude::*;

/// The most points one `greatCircle` call returns.
const MAX_CIRCLE_SAMPLES: f64 = 100_000.0;

/// The pole argument: a non-zero quaternion, or −1 when left out.
fn pole_of(v: Option<NumberArray>) -> Result<DQuat, JsValue> {
    v.map_or(Ok(sphere::MINUS_ONE), |p| args::unit_quaternion("pole", &p))
}

/// `q`'s image in ℝ³ seen from `pole` (default −1: then `[x, y, z] / (1 + w)`, 1 at the origin, i, j, k on the
/// unit sphere's axes); `q` and `pole` are normalised first. `undefined` within 1e-6 of the pole, whose image
/// is at infinity.
#[wasm_bindgen(js_name = stereographic)]
pub fn stereographic(q: NumberArray, pole: Option<NumberArray>) -> Result<Option<Vec<f64>>, JsValue> {
    let q = args::unit_quaternion("q", &q)?;
    Ok(sphere::project(q, pole_of(pole)?).map(out_vec3))
}

/// The unit quaternion whose image from `pole` (default −1) is the point `x`: `((1 − |x|²), 2x) / (1 + |x|²)`
/// turned back; beyond 1e100 from the origin, the pole itself.
#[wasm_bindgen(js_name = stereographicInverse)]
pub fn stereographic_inverse(x: NumberArray, pole: Option<NumberArray>) -> Result<Vec<f64>, JsValue> {
    let x = args::vector("x", &x)?;
    Ok(out_quat(sphere::unproject(x, pole_of(pole)?)))
}

/// `samples` (3 to 100,000) points spread evenly around the whole great circle of S³ through `a` and `b`,
/// from `a` towards `b` (the circle slerp runs on), 4 numbers each; `a` and `b` are normalised first. Refused
/// for `b = ±a`, which lie on every great circle through `a`.
#[wasm_bindgen(js_name = greatCircle)]
pub fn great_circle(a: NumberArray, b: NumberArray, samples: f64) -> Result<Vec<f64>, JsValue> {
    let (a, b) = (args::unit_quaternion("a", &a)?, args::unit_quaternion("b", &b)?);
    let n = args::whole("samples", samples, 3.0, MAX_CIRCLE_SAMPLES)?;
    let points = sphere::great_circle(a, b, n).ok_or_else(|| {
        args::fail(
            "b",
            "no-great-circle",
            "b: a and b are equal or opposite (±a): no single great circle passes through both",
            &[],
        )
    })?;
    Ok(points.into_iter().flat_map(out_quat).collect())
}

/// The image from `pole` (default −1) of the great 2-sphere of unit quaternions orthogonal to `n` (the slice of
/// 1, i, j is `n = k = [0, 0, 0, 1]`; of i, j, k, `n = 1`): `{ kind: "sphere", center, radius }`, or
/// `{ kind: "plane", normal }` (through the origin) when the slice passes through the pole.
#[wasm_bindgen(
    js_name = sphereSlice,
    unchecked_return_type = "{ kind: 'sphere'; center: Float64Array; radius: number } | { kind: 'plane'; normal: Float64Array }"
)]
pub fn sphere_slice(n: NumberArray, pole: Option<NumberArray>) -> Result<JsValue, JsValue> {
    let n = args::unit_quaternion("n", &n)?;
    let image = sphere::slice(n, pole_of(pole)?).ok_or_else(|| args::overflow("n, pole"))?;
    let o = js_sys::Object::new();
    match image {
        Projected::Sphere { center, radius } => {
            args::set_field(&o, "kind", JsValue::from_str("sphere"));
            args::set_field(&o, "center", js_sys::Float64Array::from(out_vec3(center).as_slice()));
            args::set_field(&o, "radius", JsValue::from_f64(radius));
        }
        Projected::Plane { normal } => {
            args::set_field(&o, "kind", JsValue::from_str("plane"));
            args::set_field(&o, "normal", js_sys::Float64Array::from(out_vec3(normal).as_slice()));
        }
    }
    Ok(o.into())
}

/// The most points one `stereographicSegments` call projects.
const MAX_PATH_POINTS: usize = 1_000_000;

/// The image of any point `x` of ℝ⁴ (`[w, x, y, z]`, not normalised: a point of lerp's chord too) by the
/// central projection from `pole` (default −1) onto the 3-space orthogonal to it, `[x, y, z] / (1 + w)` from
/// −1: on the unit sphere the stereographic projection, and straight lines of ℝ⁴ go to straight lines.
/// `undefined` where the point has no finite image (`1 + w` below 1e-12 after the turn: the pole and beyond).
#[wasm_bindgen(js_name = centralProjection)]
pub fn central_projection(x: NumberArray, pole: Option<NumberArray>) -> Result<Option<Vec<f64>>, JsValue> {
    let x = args::quaternion("x", &x)?;
    Ok(sphere::project_point(x.into(), pole_of(pole)?).map(out_vec3))
}

/// The path through `points` (flat `[w, x, y, z]` per point, in ℝ⁴, up to 1,000,000 points) drawn in ℝ³ as
/// straight segments, 6 numbers each (two ends): the `centralProjection` images of consecutive points, kept
/// where both lie within `radius` (default 1e6) of the origin, so a path through the pole is cut into the
/// pieces that can be drawn.
#[wasm_bindgen(js_name = stereographicSegments)]
pub fn stereographic_segments(
    points: NumberArray,
    pole: Option<NumberArray>,
    radius: Option<f64>,
) -> Result<Vec<f64>, JsValue> {
    let v = args::any_numbers("points", &points)?;
    args::whole_items("points", v.len(), 4, "point")?;
    if v.len() / 4 > MAX_PATH_POINTS {
        return Err(args::fail(
            "points",
            "too-many",
            format!("points holds at most {MAX_PATH_POINTS}"),
            &[("max", ErrorParam::Count(MAX_PATH_POINTS))],
        ));
    }
    let pole = pole_of(pole)?;
    let radius = match radius {
        Some(r) => args::in_range("radius", r, 1e-6, 1e12)?,
        None => 1e6,
    };
    let path: Vec<_> = v.chunks_exact(4).map(|c| DVec4::new(c[1], c[2], c[3], c[0])).collect();
    Ok(sphere::project_segments(&path, pole, radius)
        .into_iter()
        .flat_map(|[a, b]| [a.x, a.y, a.z, b.x, b.y, b.z])
        .collect())
}
