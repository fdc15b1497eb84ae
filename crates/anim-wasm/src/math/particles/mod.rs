//! `ParticleSystem`, `Fluid` and `Flock`: anim-core's particle systems (an emitter with forces, a
//! position-based fluid, boids), one file each. Their drawn data (`instances`, `poses`) are `Float32Array`
//! views over wasm memory — 100,000 particles cross to the renderer without a copy on this side — valid
//! until the memory next grows (read them again each frame rather than keeping one). Their records'
//! layouts are anim-core's (`layout`), exported by the render module's `bodyLayout()`.

mod emitter;
mod flock;
mod fluid;

use crate::args;
use anim_core::AnimError;
use wasm_bindgen::prelude::*;

/// The most steps one `step` call takes.
const MAX_STEPS: f64 = 10_000.0;

/// The arguments (not options) anim-core's particle errors may name.
const DIRECT: [&str; 6] = ["capacity", "dt", "elapsed", "count", "spacing", "columns"];

/// anim-core's error about a field of `options` or a direct argument.
fn err(e: AnimError) -> JsValue {
    match e {
        AnimError::ZeroVector => args::core_error("options.direction", e),
        e => args::core_error_in("options", &DIRECT, "options", e),
    }
}

fn seed(seed: f64) -> Result<u64, JsValue> {
    Ok(args::whole("seed", seed, 0.0, crate::math::MAX_SEED)? as u64)
}

/// `steps` calls of `step` (1 to 10,000; default 1).
fn repeat(steps: Option<f64>, mut step: impl FnMut()) -> Result<(), JsValue> {
    for _ in 0..args::whole("steps", steps.unwrap_or(1.0), 1.0, MAX_STEPS)? {
        step();
    }
    Ok(())
}

/// `advance(seconds)` of any of the three: anim-core's one accumulator, at most
/// `particles::MAX_STEPS_PER_ADVANCE` steps; returns how many it took.
fn advance(seconds: f64, run: impl FnOnce(f64) -> Result<usize, AnimError>) -> Result<u32, JsValue> {
    let s = args::in_range("seconds", seconds, 0.0, f64::MAX)?;
    Ok(run(s).map_err(err)? as u32)
}
