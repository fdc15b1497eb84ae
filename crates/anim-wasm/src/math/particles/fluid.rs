//! `Fluid`: a position-based fluid in a 2D box (anim-core's `particles::Fluid`).

use super::{advance, err, repeat, seed};
use crate::args;
use anim_core::layout::PARTICLE_FLOATS;
use anim_core::particles::{self, FluidParams};
use wasm_bindgen::prelude::*;

/// A dam break of a position-based fluid in a 2D box (slide 2): Clavet's double density relaxation, in the
/// `x–y` plane (`z = 0`), the box `x ∈ [−width/2, width/2]`, `y ∈ [0, height]`.
#[wasm_bindgen]
pub struct Fluid {
    inner: particles::Fluid,
    instances: Box<[f32]>,
}

/// `options` over `base`: `{ radius, restDensity, stiffness, nearStiffness, viscosity: [σ, β], gravity,
/// width, height }`.
fn fluid_params(options: &JsValue, base: FluidParams) -> Result<FluidParams, JsValue> {
    let o = args::Options::new("options", options)?;
    let mut p = base;
    args::set(&mut p.radius, o.f32("radius")?);
    args::set(&mut p.rest_density, o.f32("restDensity")?);
    args::set(&mut p.stiffness, o.f32("stiffness")?);
    args::set(&mut p.near_stiffness, o.f32("nearStiffness")?);
    args::set(&mut p.viscosity, o.f32s("viscosity")?);
    args::set(&mut p.gravity, o.f32("gravity")?);
    args::set(&mut p.width, o.f32("width")?);
    args::set(&mut p.height, o.f32("height")?);
    Ok(p)
}

#[wasm_bindgen]
impl Fluid {
    /// `columns × rows` particles `spacing` m apart in a block on the floor against the left wall, at rest,
    /// jittered from `seed`; stepped `dt` s at a time (default 1/120). `options` as in `setParams`, plus
    /// `width` and `height` of the box (default 2 × 1.2 m) and `radius` (interaction radius `h`, 0.08 m).
    #[wasm_bindgen(js_name = damBreak)]
    pub fn dam_break(
        columns: f64,
        rows: f64,
        spacing: f64,
        seed_value: f64,
        #[wasm_bindgen(
            unchecked_param_type = "{ radius?: number; restDensity?: number; stiffness?: number; nearStiffness?: number; viscosity?: ArrayLike<number>; gravity?: number; width?: number; height?: number }"
        )]
        options: JsValue,
        dt: Option<f64>,
    ) -> Result<Fluid, JsValue> {
        let columns = args::whole("columns", columns, 1.0, 1000.0)?;
        let rows = args::whole("rows", rows, 1.0, 1000.0)?;
        let spacing = args::number("spacing", spacing)? as f32;
        let seed = seed(seed_value)?;
        let p = fluid_params(&options, FluidParams::default())?;
        let dt = args::in_range("dt", dt.unwrap_or(particles::DEFAULT_DT), 1e-4, 0.05)? as f32;
        let inner = particles::Fluid::dam_break(columns, rows, spacing, p, dt, seed).map_err(err)?;
        let n = inner.len();
        Ok(Fluid { inner, instances: vec![0.0; n * PARTICLE_FLOATS].into_boxed_slice() })
    }

    /// Changes the material from the next step (`{ restDensity, stiffness, nearStiffness, viscosity,
    /// gravity }`; the radius and the box stay).
    #[wasm_bindgen(js_name = setParams)]
    pub fn set_params(
        &mut self,
        #[wasm_bindgen(
            unchecked_param_type = "{ restDensity?: number; stiffness?: number; nearStiffness?: number; viscosity?: ArrayLike<number>; gravity?: number }"
        )]
        options: JsValue,
    ) -> Result<(), JsValue> {
        let p = fluid_params(&options, self.inner.params())?;
        self.inner.set_params(p).map_err(err)
    }

    /// Runs the fixed steps that `seconds` (finite, not negative) of wall time owe (the rest carried to the
    /// next call), at most 4; returns how many it took.
    pub fn advance(&mut self, seconds: f64) -> Result<u32, JsValue> {
        advance(seconds, |s| self.inner.advance(s))
    }

    /// `steps` steps (1 to 10,000; default 1).
    pub fn step(&mut self, steps: Option<f64>) -> Result<(), JsValue> {
        repeat(steps, || self.inner.step())
    }

    /// How many particles.
    #[wasm_bindgen(getter)]
    pub fn count(&self) -> u32 {
        self.inner.len() as u32
    }

    /// Simulated seconds.
    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.inner.time()
    }

    /// `[kinetic, potential, total]` energy per unit mass of each particle, summed (J/kg).
    pub fn energy(&self) -> Vec<f64> {
        let (k, g) = self.inner.energy();
        vec![k, g, self.inner.total_energy()]
    }

    /// Each particle's density `ρ = Σ (1 − r/h)²` in the last step (dimensionless; the rest density is the
    /// target).
    pub fn densities(&self) -> Vec<f32> {
        self.inner.densities().to_vec()
    }

    /// The mean of `densities()` (0 before the first step): compare with the rest density.
    #[wasm_bindgen(js_name = meanDensity)]
    pub fn mean_density(&self) -> f64 {
        self.inner.mean_density()
    }

    /// The particles for the renderer's `setParticles` (8 floats each; coloured by speed), a view over wasm
    /// memory, valid until the memory next grows.
    pub fn instances(&mut self) -> js_sys::Float32Array {
        let n = self.inner.write_instances(&mut self.instances).unwrap_or(0);
        // SAFETY: as `ParticleSystem::instances`.
        unsafe { js_sys::Float32Array::view(&self.instances[..n]) }
    }
}
