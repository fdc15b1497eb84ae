//! # anim-wasm
//!
//! Thin wasm-bindgen bindings, no mathematics of their own:
//! - [`math`]: the JS math API of anim-core for course authors (built without features: `anim_math`);
//! - `render` (features `render-webgpu` / `render-webgl`): the canvas renderer of anim-render, one wgpu
//!   backend per build so that a WebGPU page never downloads the WebGL2 backend.
//!
//! Every argument is checked here and a wrong one is a thrown JS `Error` that names it ([`args`]).
//! Conventions of the JS API: quaternions `[w, x, y, z]`, vectors 3 numbers, 3×3 matrices 9 numbers
//! row-major (`m[3*row + col]`), angles in radians; arrays or typed arrays in, `Float64Array`s out.

pub mod args;
// In every build: the page loads one module (math and its renderer, sharing one runtime); the math-only
// build is for course authors and for pages without any GPU.
pub mod math;
#[cfg(feature = "render")]
pub mod render;

use wasm_bindgen::prelude::*;

std::thread_local! {
    static LAST_PANIC: std::cell::RefCell<Option<String>> = const { std::cell::RefCell::new(None) };
}

/// Installs a panic hook that keeps the message for [`last_panic`] instead of printing to the console,
/// so that the page can show what went wrong when a call traps. Runs once, on module start.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        let msg = info.to_string();
        LAST_PANIC.with(|p| *p.borrow_mut() = Some(msg));
    }));
}

/// The message of the last Rust panic in this module, if any (after one, the module must be reloaded).
#[wasm_bindgen(js_name = lastPanic)]
pub fn last_panic() -> Option<String> {
    LAST_PANIC.with(|p| p.borrow().clone())
}

/// Panics on purpose, for the tests that check a panic reaches the page as its message instead of
/// "RuntimeError: unreachable" (`tests/e2e`, `web/src/app/math-api.test.ts`). Not part of the API.
#[doc(hidden)]
#[wasm_bindgen(js_name = __panicForTests)]
pub fn panic_for_tests(message: &str) {
    panic!("{message}");
}
