//! Reading JS arguments: arrays or typed arrays of finite numbers of a fixed length, each failure a
//! JS `Error` that names the argument and what is wrong with it.
//!
//! Every error crosses the boundary through [`fail`] (or [`core_error`] for anim-core's own errors): a JS
//! `Error` whose `message` is the English text, with `argument` (the parameter's name), `code` (stable,
//! kebab-case, e.g. `"not-finite"` or anim-core's `"zero-quaternion"`) and `params` (the values the message
//! quotes), so that a page can say the same in its own language.

use anim_core::{AnimError, DMat3, DQuat, DVec3, ErrorParam, matrix, quat};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    /// An `Array` of numbers, a `Float64Array` or a `Float32Array`; checked when read ([`numbers`]).
    #[wasm_bindgen(typescript_type = "ArrayLike<number>")]
    pub type NumberArray;

    /// A number or an [`NumberArray`]: a curve point of any dimension ([`point`]).
    #[wasm_bindgen(typescript_type = "number | ArrayLike<number>")]
    pub type NumberOrArray;

    /// A `Float32Array` (the batch paths); checked when read ([`f32_array`]).
    #[wasm_bindgen(typescript_type = "Float32Array")]
    pub type F32Array;

    /// A number or a `Float32Array` (a batch's `t`: one for all, or one per element).
    #[wasm_bindgen(typescript_type = "number | Float32Array")]
    pub type NumberOrF32Array;
}

/// The JS `Error` for a refused argument: `message` in English, and `argument`, `code` and `params` as
/// properties (see the module's doc).
pub fn fail(argument: &str, code: &str, message: impl AsRef<str>, params: &[(&str, ErrorParam)]) -> JsValue {
    let e = js_sys::Error::new(message.as_ref());
    let p = js_sys::Object::new();
    for (name, value) in params {
        let v = match *value {
            ErrorParam::Number(x) => JsValue::from_f64(x),
            ErrorParam::Count(n) => JsValue::from_f64(n as f64),
            ErrorParam::Text(t) => JsValue::from_str(t),
        };
        // Setting a property on a fresh plain object cannot fail.
        let _ = js_sys::Reflect::set(&p, &JsValue::from_str(name), &v);
    }
    let _ = js_sys::Reflect::set(&e, &JsValue::from_str("argument"), &JsValue::from_str(argument));
    let _ = js_sys::Reflect::set(&e, &JsValue::from_str("code"), &JsValue::from_str(code));
    let _ = js_sys::Reflect::set(&e, &JsValue::from_str("params"), &p);
    e.into()
}

/// The JS `Error` for anim-core's error `e` about argument `name`: `"<name>: <e>"`, with `e`'s code and
/// parameters.
pub fn core_error(name: &str, e: AnimError) -> JsValue {
    fail(name, e.code(), format!("{name}: {}", e.describe(&num)), &e.params())
}

/// `x` as JavaScript writes it (`String(x)`: the shortest digits that read back as `x`; `NaN`, `Infinity`).
/// Every message quotes its numbers through this (or [`nums`]), never through Rust's float formatting
/// (`{}` of an `f32`/`f64`), which would put about 11 kB of gzipped wasm into the render modules for the sake of
/// error messages alone.
pub fn num(x: f64) -> String {
    js_sys::Number::from(x).to_string_with_radix(10).map(String::from).unwrap_or_default()
}

/// Numbers as `[a, b, c]`, each by [`num`].
pub fn nums(xs: &[f64]) -> String {
    let items: Vec<String> = xs.iter().map(|&x| num(x)).collect();
    format!("[{}]", items.join(", "))
}

/// Sets field `key` of `o`, a fresh plain object a function returns (setting a property on one cannot fail).
pub fn set_field(o: &js_sys::Object, key: &str, v: impl Into<JsValue>) {
    let _ = js_sys::Reflect::set(o, &JsValue::from_str(key), &v.into());
}

/// A finite number.
pub fn number(name: &str, v: f64) -> Result<f64, JsValue> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(fail(
            name,
            "not-finite",
            format!("{name} must be a finite number, got {}", num(v)),
            &[("value", ErrorParam::Number(v))],
        ))
    }
}

/// The numbers of an `Array`, `Float64Array` or `Float32Array`, all finite, exactly `len` of them.
pub fn numbers(name: &str, v: &JsValue, len: usize) -> Result<Vec<f64>, JsValue> {
    let values = any_numbers(name, v)?;
    if values.len() != len {
        return Err(wrong_length(name, len, values.len(), "numbers"));
    }
    Ok(values)
}

/// The numbers of an `Array`, `Float64Array` or `Float32Array`, all finite, any length.
pub fn any_numbers(name: &str, v: &JsValue) -> Result<Vec<f64>, JsValue> {
    let values: Vec<f64> = if let Some(a) = v.dyn_ref::<js_sys::Float64Array>() {
        a.to_vec()
    } else if let Some(a) = v.dyn_ref::<js_sys::Float32Array>() {
        a.to_vec().into_iter().map(f64::from).collect()
    } else if is_integer_typed_array(v) {
        // Every function takes what another returns: `Bvh.parents()` is an Int32Array. The copy converts
        // each integer exactly.
        js_sys::Float64Array::new(v).to_vec()
    } else if js_sys::Array::is_array(v) {
        let a: &js_sys::Array = v.unchecked_ref();
        let mut out = Vec::with_capacity(a.length() as usize);
        for (i, item) in a.iter().enumerate() {
            match item.as_f64() {
                Some(x) => out.push(x),
                None => {
                    let got = type_name(&item);
                    return Err(fail(
                        &format!("{name}[{i}]"),
                        "not-a-number",
                        format!("{name}[{i}] must be a number, got {got}"),
                        &[("index", ErrorParam::Count(i))],
                    ));
                }
            }
        }
        out
    } else {
        return Err(fail(
            name,
            "not-an-array",
            format!("{name} must be an array of numbers, got {}", type_name(v)),
            &[],
        ));
    };
    if let Some(i) = values.iter().position(|x| !x.is_finite()) {
        return Err(not_finite_at(name, i, values[i]));
    }
    Ok(values)
}

/// An integer typed array (`Int8Array` … `Uint32Array`, `Uint8ClampedArray`): numbers, read as any array
/// of numbers is. BigInt arrays are not among them (their values are not numbers).
fn is_integer_typed_array(v: &JsValue) -> bool {
    v.is_instance_of::<js_sys::Int32Array>()
        || v.is_instance_of::<js_sys::Uint32Array>()
        || v.is_instance_of::<js_sys::Int16Array>()
        || v.is_instance_of::<js_sys::Uint16Array>()
        || v.is_instance_of::<js_sys::Int8Array>()
        || v.is_instance_of::<js_sys::Uint8Array>()
        || v.is_instance_of::<js_sys::Uint8ClampedArray>()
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
    match quat::normalize(q) {
        Ok(_) => Ok(q),
        Err(e) => Err(fail(
            name,
            e.code(),
            format!(
                "{name} must be a non-zero quaternion, got {} (norm below {})",
                nums(&quat::to_wxyz(q)),
                num(quat::ZERO_NORM_EPSILON)
            ),
            &e.params(),
        )),
    }
}

/// A non-zero quaternion `[w, x, y, z]`, normalised (also when its norm overflows `f64`).
pub fn unit_quaternion(name: &str, v: &JsValue) -> Result<DQuat, JsValue> {
    let q = nonzero_quaternion(name, v)?;
    quat::normalize(q).map_err(|e| core_error(name, e))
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
    let values = any_numbers(name, v).map_err(|_| {
        fail(name, "not-a-point", format!("{name} must be a number or an array of numbers, got {}", type_name(v)), &[])
    })?;
    if values.is_empty() {
        return Err(fail(name, "empty", format!("{name} must not be empty"), &[]));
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
                return Err(fail(
                    name,
                    "shape-mismatch",
                    format!(
                        "{name} must have the shape of {first} ({}), got {}",
                        describe(s, n),
                        describe(this.0, this.1)
                    ),
                    &[("expected", ErrorParam::Count(n)), ("actual", ErrorParam::Count(this.1))],
                ));
            }
            _ => {}
        }
        out.push(p.components().to_vec());
    }
    Ok((out, shape.map(|s| s.0).unwrap_or(true)))
}

/// Applies `f` component by component and returns a number (scalar points) or a `Float64Array`; a
/// component that overflows is the [`overflow`] error about `names`.
pub fn map_components(
    names: &str,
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
        out.push(finite_number(names, f(&args)?)?);
    }
    Ok(if scalar { JsValue::from_f64(out[0]) } else { js_sys::Float64Array::from(out.as_slice()).into() })
}

/// The JS `Error` for a result beyond `f64`: the inputs `names` (the arguments it is computed from, e.g.
/// `"a, b"`) are finite, but the result, or a quantity on the way to it (`t³` of a huge `t`), is larger than
/// `f64::MAX` (about 1.8e308), so no number can show it. Code `overflow`; `argument` is `names`.
pub fn overflow(names: &str) -> JsValue {
    fail(
        names,
        "overflow",
        format!("{names}: the computation passes the range of numbers (about ±1.8e308); give smaller values"),
        &[],
    )
}

/// `v` when it is finite, else the [`overflow`] error about `names`.
pub fn finite_number(names: &str, v: f64) -> Result<f64, JsValue> {
    if v.is_finite() { Ok(v) } else { Err(overflow(names)) }
}

/// `values` when all are finite, else the [`overflow`] error about `names`.
pub fn finite(names: &str, values: Vec<f64>) -> Result<Vec<f64>, JsValue> {
    if values.iter().all(|x| x.is_finite()) { Ok(values) } else { Err(overflow(names)) }
}

/// A parameter that must lie in `[lo, hi]`.
pub fn in_range(name: &str, v: f64, lo: f64, hi: f64) -> Result<f64, JsValue> {
    let v = number(name, v)?;
    if (lo..=hi).contains(&v) {
        return Ok(v);
    }
    Err(fail(
        name,
        "out-of-range",
        format!("{name} must lie in [{}, {}], got {}", num(lo), num(hi), num(v)),
        &[("value", ErrorParam::Number(v)), ("min", ErrorParam::Number(lo)), ("max", ErrorParam::Number(hi))],
    ))
}

/// A `Float32Array`.
pub fn f32_array(name: &str, v: &JsValue) -> Result<js_sys::Float32Array, JsValue> {
    v.dyn_ref::<js_sys::Float32Array>().cloned().ok_or_else(|| {
        fail(name, "not-a-float32array", format!("{name} must be a Float32Array, got {}", type_name(v)), &[])
    })
}

/// A rotation matrix: 9 numbers row-major, a rotation by anim-core's one test ([`matrix::ensure_rotation`]).
pub fn rotation_matrix(name: &str, v: &JsValue) -> Result<DMat3, JsValue> {
    let m = matrix(name, v)?;
    matrix::ensure_rotation(&m).map_err(|e| core_error(name, e))?;
    Ok(m)
}

/// `name` must have `expected` items (`what`: "numbers", "floats"), got `actual`.
pub fn wrong_length(name: &str, expected: usize, actual: usize, what: &str) -> JsValue {
    fail(
        name,
        "wrong-length",
        format!("{name} must have {expected} {what}, got {actual}"),
        &[("expected", ErrorParam::Count(expected)), ("actual", ErrorParam::Count(actual))],
    )
}

/// `name[i]` must be a finite number, got `v`.
pub fn not_finite_at(name: &str, i: usize, v: f64) -> JsValue {
    fail(
        &format!("{name}[{i}]"),
        "not-finite",
        format!("{name}[{i}] must be a finite number, got {}", num(v)),
        &[("index", ErrorParam::Count(i)), ("value", ErrorParam::Number(v))],
    )
}

/// `Ok` when every float of a quaternion batch `d` is finite and within ±[`batch::MAX_COMPONENT`] (so no
/// kernel can overflow), else the error about `name[i]`: `not-finite`, or `out-of-range`.
pub fn batch_components(name: &str, d: &[f32]) -> Result<(), JsValue> {
    let Some(i) = anim_core::batch::first_out_of_range(d) else { return Ok(()) };
    let x = f64::from(d[i]);
    if !x.is_finite() {
        return Err(not_finite_at(name, i, x));
    }
    let max = f64::from(anim_core::batch::MAX_COMPONENT);
    Err(fail(
        &format!("{name}[{i}]"),
        "out-of-range",
        format!(
            "{name}[{i}] must lie in [{}, {}] (products of larger components overflow 32-bit floats), got {}",
            num(-max),
            num(max),
            num(x)
        ),
        &[
            ("index", ErrorParam::Count(i)),
            ("value", ErrorParam::Number(x)),
            ("min", ErrorParam::Number(-max)),
            ("max", ErrorParam::Number(max)),
        ],
    ))
}

/// `Ok` when every `t` of a batch is a blend fraction in `[0, 1]` (the batch kernels' series is exact there
/// and nowhere else), else the `out-of-range` (or `not-finite`) error about `name[i]`.
pub fn fractions<T: Copy + Into<f64>>(name: &str, ts: &[T]) -> Result<(), JsValue> {
    let Some(i) = ts.iter().position(|&t| !(0.0..=1.0).contains(&t.into())) else { return Ok(()) };
    let t: f64 = ts[i].into();
    if !t.is_finite() {
        return Err(not_finite_at(name, i, t));
    }
    Err(fail(
        &format!("{name}[{i}]"),
        "out-of-range",
        format!("{name}[{i}] must lie in [0, 1], got {}", num(t)),
        &[
            ("index", ErrorParam::Count(i)),
            ("value", ErrorParam::Number(t)),
            ("min", ErrorParam::Number(0.0)),
            ("max", ErrorParam::Number(1.0)),
        ],
    ))
}

/// A string that must be one of `allowed` (a non-string is refused too, never read as one).
pub fn choice(name: &str, v: &JsValue, allowed: &[&'static str]) -> Result<&'static str, JsValue> {
    let got = v.as_string();
    if let Some(hit) = got.as_deref().and_then(|g| allowed.iter().find(|a| **a == g)) {
        return Ok(hit);
    }
    let list = allowed.iter().map(|a| format!("{a:?}")).collect::<Vec<_>>().join(", ");
    let shown = got.map_or_else(|| type_name(v), |g| format!("{g:?}"));
    let e = fail(name, "not-a-choice", format!("{name} must be one of {list}, got {shown}"), &[]);
    set_param(&e, "values", &list);
    Err(e)
}

/// Sets the text parameter `name` of an error made by [`fail`] (for a value no [`ErrorParam`] can hold: a
/// list made at run time).
fn set_param(e: &JsValue, name: &str, value: &str) {
    if let Ok(p) = js_sys::Reflect::get(e, &JsValue::from_str("params")) {
        // Setting a property on the plain object `fail` made cannot fail.
        let _ = js_sys::Reflect::set(&p, &JsValue::from_str(name), &JsValue::from_str(value));
    }
}

/// `Ok` when `len` values make whole items of `per` (e.g. 4 per quaternion); otherwise the error
/// `"<name> must hold <per> numbers per <item>, got <len>"` with code `not-whole-items`.
pub fn whole_items(name: &str, len: usize, per: usize, item: &str) -> Result<(), JsValue> {
    if len % per == 0 {
        return Ok(());
    }
    Err(fail(
        name,
        "not-whole-items",
        format!("{name} must hold {per} numbers per {item}, got {len}"),
        &[("per", ErrorParam::Count(per)), ("actual", ErrorParam::Count(len))],
    ))
}

/// `options[key]` as a number, or `None` when absent (undefined).
pub fn option(options: &JsValue, key: &str) -> Result<Option<f64>, JsValue> {
    if options.is_undefined() || options.is_null() {
        return Ok(None);
    }
    if !options.is_object() {
        return Err(fail("options", "not-an-object", "options must be an object", &[]));
    }
    let v = js_sys::Reflect::get(options, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED);
    if v.is_undefined() {
        return Ok(None);
    }
    let name = format!("options.{key}");
    let x = v.as_f64().ok_or_else(|| fail(&name, "not-a-number", format!("{name} must be a number"), &[]))?;
    number(&name, x).map(Some)
}

/// A whole number in `[lo, hi]` (a count of steps, a grid size, an index), as `usize`.
pub fn whole(name: &str, v: f64, lo: f64, hi: f64) -> Result<usize, JsValue> {
    let v = in_range(name, v, lo, hi)?;
    if v.fract() != 0.0 {
        return Err(fail(
            name,
            "not-an-integer",
            format!("{name} must be a whole number, got {}", num(v)),
            &[("value", ErrorParam::Number(v))],
        ));
    }
    Ok(v as usize)
}

/// An options object argument, read field by field: the one reader of every `options` (`undefined` or
/// `null` reads as empty; anything else that is not an object is refused with `not-an-object`). Each
/// field's error names it as `<name>.<key>`.
pub struct Options<'a> {
    name: &'static str,
    value: Option<&'a JsValue>,
}

impl<'a> Options<'a> {
    /// The options argument `name` (usually `"options"`).
    ///
    /// # Errors
    /// `not-an-object` for a value that is neither an object nor `undefined`/`null`.
    pub fn new(name: &'static str, value: &'a JsValue) -> Result<Self, JsValue> {
        if value.is_undefined() || value.is_null() {
            return Ok(Self { name, value: None });
        }
        if !value.is_object() {
            return Err(fail(name, "not-an-object", format!("{name} must be an object"), &[]));
        }
        Ok(Self { name, value: Some(value) })
    }

    /// The argument name of field `key`: `options.key`.
    #[must_use]
    pub fn field(&self, key: &str) -> String {
        format!("{}.{key}", self.name)
    }

    /// Field `key` as it is (`undefined` when absent).
    #[must_use]
    pub fn get(&self, key: &str) -> JsValue {
        self.value.map_or(JsValue::UNDEFINED, |o| {
            js_sys::Reflect::get(o, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
        })
    }

    /// Whether field `key` is present and `null` (for "none", as `ground: null`).
    #[must_use]
    pub fn is_null(&self, key: &str) -> bool {
        self.get(key).is_null()
    }

    /// Field `key` as a finite number, if present.
    ///
    /// # Errors
    /// `not-a-number` or `not-finite`, naming the field.
    pub fn number(&self, key: &str) -> Result<Option<f64>, JsValue> {
        let v = self.get(key);
        if v.is_undefined() {
            return Ok(None);
        }
        let name = self.field(key);
        let x = v.as_f64().ok_or_else(|| fail(&name, "not-a-number", format!("{name} must be a number"), &[]))?;
        number(&name, x).map(Some)
    }

    /// Field `key` as an `f32` (see [`Options::number`]).
    ///
    /// # Errors
    /// As [`Options::number`].
    pub fn f32(&self, key: &str) -> Result<Option<f32>, JsValue> {
        Ok(self.number(key)?.map(|v| v as f32))
    }

    /// Field `key` as exactly `N` numbers (an array or a typed array), as `f32`, if present.
    ///
    /// # Errors
    /// As [`numbers`], naming the field.
    pub fn f32s<const N: usize>(&self, key: &str) -> Result<Option<[f32; N]>, JsValue> {
        let v = self.get(key);
        if v.is_undefined() {
            return Ok(None);
        }
        let n = numbers(&self.field(key), &v, N)?;
        Ok(Some(core::array::from_fn(|k| n[k] as f32)))
    }

    /// Field `key` as any number of numbers, if present.
    ///
    /// # Errors
    /// As [`any_numbers`], naming the field.
    pub fn list(&self, key: &str) -> Result<Option<Vec<f64>>, JsValue> {
        let v = self.get(key);
        if v.is_undefined() { Ok(None) } else { any_numbers(&self.field(key), &v).map(Some) }
    }

    /// Field `key` as a vector `[x, y, z]`, if present.
    ///
    /// # Errors
    /// As [`vector`], naming the field.
    pub fn vector(&self, key: &str) -> Result<Option<DVec3>, JsValue> {
        let v = self.get(key);
        if v.is_undefined() { Ok(None) } else { vector(&self.field(key), &v).map(Some) }
    }
}

/// Sets `*field` to `v` when given (for options read over a base).
pub fn set<T>(field: &mut T, v: Option<T>) {
    if let Some(v) = v {
        *field = v;
    }
}

/// `snake_case` → `camelCase`, for anim-core's parameter names in an options object.
#[must_use]
pub fn camel(name: &str) -> String {
    let mut out = String::with_capacity(name.len());
    let mut up = false;
    for c in name.chars() {
        if c == '_' {
            up = true;
        } else if up {
            out.extend(c.to_uppercase());
            up = false;
        } else {
            out.push(c);
        }
    }
    out
}

/// anim-core's error about the argument it names (an [`AnimError::OutOfRange`] or
/// [`AnimError::LengthMismatch`] carries the name), any other about `fallback`: [`core_error_in`] for a
/// function whose arguments are all direct (no options object).
pub fn core_error_named(fallback: &str, e: AnimError) -> JsValue {
    match &e {
        AnimError::OutOfRange { name, .. } | AnimError::LengthMismatch { name, .. } => core_error(name, e),
        _ => core_error(fallback, e),
    }
}

/// The one mapping of anim-core's errors to argument names: an [`AnimError::OutOfRange`] or
/// [`AnimError::LengthMismatch`] about a name in `direct` is about the argument of that name; about any
/// other name, it is about that field of `options` (camelCased); any other error is about `fallback`.
pub fn core_error_in(options: &str, direct: &[&str], fallback: &str, e: AnimError) -> JsValue {
    let name = match &e {
        AnimError::OutOfRange { name, .. } | AnimError::LengthMismatch { name, .. } => Some(*name),
        _ => None,
    };
    let arg = match name {
        Some(n) if direct.contains(&n) => n.to_string(),
        Some(n) => format!("{options}.{}", camel(n)),
        None => fallback.to_string(),
    };
    core_error(&arg, e)
}
