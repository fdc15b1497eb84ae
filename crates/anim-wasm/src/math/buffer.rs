//! `QuatBuffer`: quaternions that live in wasm memory, so that a batch of a million slerps copies
//! nothing in or out (`slerpBatch` copies both inputs in and the result out; it stays the simple path).

use crate::args::{self, NumberOrF32Array};
use anim_core::{ErrorParam, batch};
use std::cell::{Ref, RefCell};
use wasm_bindgen::prelude::*;

/// The most quaternions one buffer holds: 2²⁴ (256 MiB of `f32`), well inside wasm32's 4 GiB.
const MAX_LEN: f64 = 16_777_216.0;

/// `n` quaternions `w, x, y, z` (`4n` 32-bit floats) in wasm memory. Read and write them through `view`;
/// `slerpInto`, `nlerpInto` and `mulInto` compute into this buffer from two others without copying them.
///
/// `view` is a `Float32Array` over wasm memory. When that memory grows (creating another buffer may grow
/// it), every array over the old memory is detached and reads as empty; `view` makes a new one over the
/// current memory each time it is read, so read it again after creating buffers rather than keeping one.
/// Free a buffer with `free()` when done (or let it be garbage-collected).
#[wasm_bindgen]
pub struct QuatBuffer {
    data: RefCell<Box<[f32]>>,
}

/// One input's floats: the other buffer's, or a copy of this buffer's when an input is the result buffer.
enum Input<'a> {
    Other(Ref<'a, Box<[f32]>>),
    Copy(Vec<f32>),
}

impl std::ops::Deref for Input<'_> {
    type Target = [f32];
    fn deref(&self) -> &[f32] {
        match self {
            Input::Other(r) => r,
            Input::Copy(v) => v,
        }
    }
}

impl QuatBuffer {
    /// `input`'s floats, checked: as long as this buffer's and all finite (one vectorised pass).
    fn input<'a>(&self, name: &str, input: &'a QuatBuffer) -> Result<Input<'a>, JsValue> {
        let data = if std::ptr::eq(self, input) {
            // In place (`q.slerpInto(q, target, t)`): the kernel writes while it reads, so read a copy.
            Input::Copy(self.data.borrow().to_vec())
        } else {
            Input::Other(input.data.borrow())
        };
        let (want, got) = (self.data.borrow().len(), data.len());
        if want != got {
            return Err(args::fail(
                name,
                "wrong-length",
                format!("{name} must hold {} quaternions like this buffer, got {}", want / 4, got / 4),
                &[("expected", ErrorParam::Count(want / 4)), ("actual", ErrorParam::Count(got / 4))],
            ));
        }
        if let Some(i) = batch::first_non_finite(&data) {
            return Err(args::not_finite_at(&format!("{name}.view"), i, f64::from(data[i])));
        }
        Ok(data)
    }
}

#[wasm_bindgen]
impl QuatBuffer {
    /// `n` identity quaternions `(1, 0, 0, 0)`; `n` a whole number from 1 to 16,777,216.
    #[wasm_bindgen(constructor)]
    pub fn new(n: f64) -> Result<QuatBuffer, JsValue> {
        if !(n.fract() == 0.0 && (1.0..=MAX_LEN).contains(&n)) {
            return Err(args::fail(
                "n",
                "bad-count",
                format!("n must be a whole number from 1 to {MAX_LEN}, got {n}"),
                &[("value", ErrorParam::Number(n)), ("max", ErrorParam::Number(MAX_LEN))],
            ));
        }
        let mut data = vec![0.0f32; 4 * n as usize].into_boxed_slice();
        data.iter_mut().step_by(4).for_each(|w| *w = 1.0);
        Ok(QuatBuffer { data: RefCell::new(data) })
    }

    /// The number of quaternions.
    #[wasm_bindgen(getter)]
    pub fn length(&self) -> u32 {
        (self.data.borrow().len() / 4) as u32
    }

    /// The `4n` floats as a `Float32Array` over wasm memory, valid until the memory next grows.
    #[wasm_bindgen(getter)]
    pub fn view(&self) -> js_sys::Float32Array {
        let data = self.data.borrow();
        // SAFETY: the view aliases `data`, which is never reallocated (a fixed-size box) and lives as
        // long as this buffer; the one way it can become invalid, memory growth, detaches it in JS
        // rather than leaving it dangling, and the doc tells callers to read `view` again.
        unsafe { js_sys::Float32Array::view(&data) }
    }

    /// Slerps **by the shortest arc** into this buffer: `this[i] = slerpShortest(a[i], b[i], t)`, with `t`
    /// one number for all or a `Float32Array` of `n` (copied: `n` floats, not `4n`). `a` or `b` may be this
    /// buffer (then it is read before it is written). Throws, changing nothing, on a length that differs
    /// from this buffer's or a non-finite number.
    #[wasm_bindgen(js_name = slerpInto)]
    pub fn slerp_into(&self, a: &QuatBuffer, b: &QuatBuffer, t: NumberOrF32Array) -> Result<(), JsValue> {
        let (a, b) = (self.input("a", a)?, self.input("b", b)?);
        let n = a.len() / 4;
        if let Some(t) = t.as_f64() {
            let t = args::number("t", t)? as f32;
            return batch::slerp(&a, &b, t, &mut self.data.borrow_mut()).map_err(|e| args::core_error("a", e));
        }
        let ts = args::f32_array("t", &t)?.to_vec();
        if ts.len() != n {
            return Err(args::wrong_length("t", n, ts.len(), "floats (one per quaternion)"));
        }
        if let Some(i) = batch::first_non_finite(&ts) {
            return Err(args::not_finite_at("t", i, f64::from(ts[i])));
        }
        batch::slerp_each(&a, &b, &ts, &mut self.data.borrow_mut()).map_err(|e| args::core_error("t", e))
    }

    /// Normalised lerps by the shortest arc into this buffer (as `nlerpBatch`); `a` or `b` may be this buffer.
    #[wasm_bindgen(js_name = nlerpInto)]
    pub fn nlerp_into(&self, a: &QuatBuffer, b: &QuatBuffer, t: f64) -> Result<(), JsValue> {
        let (a, b) = (self.input("a", a)?, self.input("b", b)?);
        let t = args::number("t", t)? as f32;
        batch::nlerp(&a, &b, t, &mut self.data.borrow_mut()).map_err(|e| args::core_error("a", e))
    }

    /// Hamilton products `this[i] = a[i]·b[i]`; `a` or `b` may be this buffer.
    #[wasm_bindgen(js_name = mulInto)]
    pub fn mul_into(&self, a: &QuatBuffer, b: &QuatBuffer) -> Result<(), JsValue> {
        let (a, b) = (self.input("a", a)?, self.input("b", b)?);
        batch::mul(&a, &b, &mut self.data.borrow_mut()).map_err(|e| args::core_error("a", e))
    }
}
