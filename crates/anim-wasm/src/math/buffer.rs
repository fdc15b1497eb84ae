//! `QuatBuffer`: quaternions that live in wasm memory, so that a batch of a million slerps copies
//! nothing in or out (`slerpBatch` copies both inputs in and the result out; it stays the simple path).

use crate::args::{self, NumberOrF32Array};
use anim_core::{ErrorParam, batch};
use std::cell::{Cell, RefCell};
use std::collections::HashMap;
use std::rc::Rc;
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
///
/// The methods find their argument buffers by `id` among the live ones, so that anything else (a freed
/// buffer, an array, `null`) is an `Error` naming the argument (code `not-a-quat-buffer`).
#[wasm_bindgen]
pub struct QuatBuffer {
    id: u32,
    data: Floats,
}

/// A buffer's floats, shared between the buffer and the registry of live buffers.
type Floats = Rc<RefCell<Box<[f32]>>>;

/// A batch kernel: two inputs, one output.
type Kernel<'a> = &'a dyn Fn(&[f32], &[f32], &mut [f32]) -> Result<(), anim_core::AnimError>;

thread_local! {
    /// Every live buffer's floats by its id, so that a method can find its arguments from the JS objects it
    /// is given (and refuse, naming the argument, anything that is not a live buffer) instead of leaving
    /// that to wasm-bindgen's glue, whose error names no argument.
    static LIVE: RefCell<HashMap<u32, Floats>> = RefCell::new(HashMap::new());
    static NEXT_ID: Cell<u32> = const { Cell::new(1) };
}

impl Drop for QuatBuffer {
    fn drop(&mut self) {
        LIVE.with(|l| l.borrow_mut().remove(&self.id));
    }
}

/// One input's floats: the other buffer's, or a copy of this buffer's when an input is the result buffer.
enum Input {
    Other(Floats),
    Copy(Vec<f32>),
}

impl Input {
    /// Runs `f` on the floats.
    fn with<R>(&self, f: impl FnOnce(&[f32]) -> R) -> R {
        match self {
            Input::Other(r) => f(&r.borrow()),
            Input::Copy(v) => f(v),
        }
    }
}

/// What a refused argument was, for the message: `null`, `undefined`, a type, or an object's constructor.
fn describe(v: &JsValue) -> String {
    if v.is_null() {
        return "null".into();
    }
    if v.is_object() {
        let ctor = js_sys::Reflect::get(v, &JsValue::from_str("constructor")).ok();
        let name =
            ctor.and_then(|c| js_sys::Reflect::get(&c, &JsValue::from_str("name")).ok()).and_then(|n| n.as_string());
        return name.map_or_else(|| "an object".into(), |n| format!("a {n}"));
    }
    v.js_typeof().as_string().unwrap_or_else(|| "unknown".into())
}

impl QuatBuffer {
    /// `input`'s floats, checked: a live `QuatBuffer` (found by its `id`), as long as this buffer, all
    /// finite and within ±`batch::MAX_COMPONENT` (one vectorised pass).
    fn input(&self, name: &str, input: &JsValue) -> Result<Input, JsValue> {
        let not_a_buffer = || {
            args::fail(
                name,
                "not-a-quat-buffer",
                format!("{name} must be a QuatBuffer (not freed), got {}", describe(input)),
                &[],
            )
        };
        let id = js_sys::Reflect::get(input, &JsValue::from_str("id"))
            .ok()
            .and_then(|v| v.as_f64())
            .ok_or_else(not_a_buffer)?;
        let found = LIVE
            .with(|l| l.borrow().get(&(id as u32)).cloned())
            .filter(|_| id.fract() == 0.0)
            .ok_or_else(not_a_buffer)?;
        let data = if Rc::ptr_eq(&found, &self.data) {
            // In place (`q.slerpInto(q, target, t)`): the kernel writes while it reads, so read a copy.
            Input::Copy(self.data.borrow().to_vec())
        } else {
            Input::Other(found)
        };
        let (want, got) = (self.data.borrow().len(), data.with(<[f32]>::len));
        if want != got {
            return Err(args::fail(
                name,
                "wrong-length",
                format!("{name} must hold {} quaternions like this buffer, got {}", want / 4, got / 4),
                &[("expected", ErrorParam::Count(want / 4)), ("actual", ErrorParam::Count(got / 4))],
            ));
        }
        data.with(|d| args::batch_components(&format!("{name}.view"), d))?;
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
                format!("n must be a whole number from 1 to {}, got {}", args::num(MAX_LEN), args::num(n)),
                &[("value", ErrorParam::Number(n)), ("max", ErrorParam::Number(MAX_LEN))],
            ));
        }
        let mut data = vec![0.0f32; 4 * n as usize].into_boxed_slice();
        data.iter_mut().step_by(4).for_each(|w| *w = 1.0);
        let data = Rc::new(RefCell::new(data));
        // Ids are never reused (a stale id must not name a new buffer), so there are 2³² − 1 of them.
        let id = NEXT_ID.with(Cell::get);
        let next = id.checked_add(1).ok_or_else(|| {
            args::fail("n", "too-many-buffers", "n: this module has made 4,294,967,295 buffers; reload it", &[])
        })?;
        NEXT_ID.with(|c| c.set(next));
        LIVE.with(|l| l.borrow_mut().insert(id, Rc::clone(&data)));
        Ok(QuatBuffer { id, data })
    }

    /// This buffer's number among the buffers made in this module (from 1, never reused): how the methods
    /// recognise their arguments.
    #[wasm_bindgen(getter)]
    pub fn id(&self) -> u32 {
        self.id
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
    /// one number for all or a `Float32Array` of `n` (copied: `n` floats, not `4n`), each in `[0, 1]`. `a` or
    /// `b` may be this buffer (then it is read before it is written). Throws, changing nothing, on an argument
    /// that is not a live buffer, a length that differs from this buffer's, a non-finite number or a
    /// component beyond ±1.15e18 (`batch::MAX_COMPONENT`).
    #[wasm_bindgen(js_name = slerpInto)]
    pub fn slerp_into(
        &self,
        #[wasm_bindgen(unchecked_param_type = "QuatBuffer")] a: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "QuatBuffer")] b: &JsValue,
        t: NumberOrF32Array,
    ) -> Result<(), JsValue> {
        let (a, b) = (self.input("a", a)?, self.input("b", b)?);
        let n = self.data.borrow().len() / 4;
        let run = |f: Kernel| {
            a.with(|a| b.with(|b| f(a, b, &mut self.data.borrow_mut()))).map_err(|e| args::core_error("a", e))
        };
        if let Some(t) = t.as_f64() {
            let t = args::in_range("t", t, 0.0, 1.0)? as f32;
            return run(&|a, b, out| batch::slerp(a, b, t, out));
        }
        let ts = args::f32_array("t", &t)?.to_vec();
        if ts.len() != n {
            return Err(args::wrong_length("t", n, ts.len(), "floats (one per quaternion)"));
        }
        args::fractions("t", &ts)?;
        run(&|a, b, out| batch::slerp_each(a, b, &ts, out))
    }

    /// Normalised lerps by the shortest arc into this buffer (as `nlerpBatch`); `a` or `b` may be this buffer.
    #[wasm_bindgen(js_name = nlerpInto)]
    pub fn nlerp_into(
        &self,
        #[wasm_bindgen(unchecked_param_type = "QuatBuffer")] a: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "QuatBuffer")] b: &JsValue,
        t: f64,
    ) -> Result<(), JsValue> {
        let (a, b) = (self.input("a", a)?, self.input("b", b)?);
        let t = args::in_range("t", t, 0.0, 1.0)? as f32;
        a.with(|a| b.with(|b| batch::nlerp(a, b, t, &mut self.data.borrow_mut()))).map_err(|e| args::core_error("a", e))
    }

    /// Hamilton products `this[i] = a[i]·b[i]`; `a` or `b` may be this buffer.
    #[wasm_bindgen(js_name = mulInto)]
    pub fn mul_into(
        &self,
        #[wasm_bindgen(unchecked_param_type = "QuatBuffer")] a: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "QuatBuffer")] b: &JsValue,
    ) -> Result<(), JsValue> {
        let (a, b) = (self.input("a", a)?, self.input("b", b)?);
        a.with(|a| b.with(|b| batch::mul(a, b, &mut self.data.borrow_mut()))).map_err(|e| args::core_error("a", e))
    }
}
