//! `MassSpring`: a cloth or a jelly cube of point masses and springs (anim-core's `elastic`).

use crate::args::{self, NumberArray};
use anim_core::AnimError;
use anim_core::elastic::{self, Integrator, Material, SpringSystem, Stepped};
use anim_core::stepping;
use wasm_bindgen::prelude::*;

const INTEGRATORS: [&str; 3] = ["explicit-euler", "semi-implicit-euler", "verlet"];
/// The most steps one `step` call takes.
const MAX_STEPS: f64 = 100_000.0;

fn integrator(name: &str) -> Integrator {
    match name {
        "explicit-euler" => Integrator::ExplicitEuler,
        "semi-implicit-euler" => Integrator::SemiImplicitEuler,
        _ => Integrator::Verlet,
    }
}

/// The arguments (not material options) anim-core's elastic errors may name.
const DIRECT: [&str; 10] = ["positions", "mass", "springs", "n", "size", "i", "at", "dt", "steps", "elapsed"];

fn err(e: AnimError) -> JsValue {
    args::core_error_in("options", &DIRECT, "options", e)
}

/// `options` over `base`: `{ stiffness: number | [structural, shear, bend], damping, drag, gravity, ground }`
/// (`ground: null` for none; one stiffness number `k` is anim-core's `Material::with_stiffness(k)`).
fn material(options: &JsValue, base: Material) -> Result<Material, JsValue> {
    let o = args::Options::new("options", options)?;
    let mut m = base;
    let stiffness = o.get("stiffness");
    if stiffness.as_f64().is_some() {
        m.stiffness = Material::with_stiffness(o.number("stiffness")?.unwrap_or_default()).stiffness;
    } else if !stiffness.is_undefined() {
        let k = args::numbers(&o.field("stiffness"), &stiffness, 3)?;
        m.stiffness = [k[0], k[1], k[2]];
    }
    if o.is_null("ground") {
        m.ground = None;
    } else if let Some(g) = o.number("ground")? {
        m.ground = Some(g);
    }
    args::set(&mut m.damping, o.number("damping")?);
    args::set(&mut m.drag, o.number("drag")?);
    args::set(&mut m.gravity, o.number("gravity")?);
    Ok(m)
}

/// The arguments `cloth` and `jelly` share, read in their order: the grid side (2 to `most`), the integrator,
/// the material options, the size, the mass and the height (`top` or `bottom`).
#[allow(clippy::type_complexity)] // one tuple of the six, read once each
fn preset_args(
    n: f64,
    most: f64,
    integrator_name: &JsValue,
    options: &JsValue,
    size: f64,
    mass: f64,
    height: (&str, f64),
) -> Result<(usize, Integrator, Material, f64, f64, f64), JsValue> {
    let n = args::whole("n", n, 2.0, most)?;
    let chosen = integrator(args::choice("integrator", integrator_name, &INTEGRATORS)?);
    let m = material(options, Material::default())?;
    Ok((n, chosen, m, args::number("size", size)?, args::number("mass", mass)?, args::number(height.0, height.1)?))
}

/// An elastic object (slide 2) as point masses and springs — structural, shear and bending, damped — under
/// gravity above a ground, integrated by `"explicit-euler"` (energy ×(1 + ω²Δt²) a step: it blows up),
/// `"semi-implicit-euler"` or `"verlet"` (symplectic: stable while ωΔt < 2). A step that would blow up is
/// not taken (`step` says how many were). Positions in metres, y up.
#[wasm_bindgen]
pub struct MassSpring {
    inner: SpringSystem,
    /// The grid side of a cloth (its surface), or 0 for a jelly.
    grid: usize,
    scratch: Vec<f32>,
}

#[wasm_bindgen]
impl MassSpring {
    /// A cloth of `n × n` points (2–128), side `size` m, total `mass` kg, starting flat at height `top` with
    /// the two corners of its first edge pinned; `options` as in `setMaterial`.
    pub fn cloth(
        n: f64,
        size: f64,
        mass: f64,
        top: f64,
        #[wasm_bindgen(unchecked_param_type = "'explicit-euler' | 'semi-implicit-euler' | 'verlet'")]
        integrator_name: JsValue,
        #[wasm_bindgen(
            unchecked_param_type = "{ stiffness?: number | ArrayLike<number>; damping?: number; drag?: number; gravity?: number; ground?: number | null }"
        )]
        options: JsValue,
    ) -> Result<MassSpring, JsValue> {
        let (n, chosen, m, size, mass, top) =
            preset_args(n, 128.0, &integrator_name, &options, size, mass, ("top", top))?;
        let inner = SpringSystem::cloth(n, size, mass, top, m, chosen).map_err(err)?;
        Ok(MassSpring { inner, grid: n, scratch: Vec::new() })
    }

    /// A jelly cube of `n³` points (2–16), edge `size` m, total `mass` kg, its bottom at height `bottom`.
    pub fn jelly(
        n: f64,
        size: f64,
        mass: f64,
        bottom: f64,
        #[wasm_bindgen(unchecked_param_type = "'explicit-euler' | 'semi-implicit-euler' | 'verlet'")]
        integrator_name: JsValue,
        #[wasm_bindgen(
            unchecked_param_type = "{ stiffness?: number | ArrayLike<number>; damping?: number; drag?: number; gravity?: number; ground?: number | null }"
        )]
        options: JsValue,
    ) -> Result<MassSpring, JsValue> {
        let (n, chosen, m, size, mass, bottom) =
            preset_args(n, 16.0, &integrator_name, &options, size, mass, ("bottom", bottom))?;
        let inner = SpringSystem::jelly(n, size, mass, bottom, m, chosen).map_err(err)?;
        Ok(MassSpring { inner, grid: 0, scratch: Vec::new() })
    }

    /// How many points.
    #[wasm_bindgen(getter, js_name = pointCount)]
    pub fn point_count(&self) -> usize {
        self.inner.len()
    }

    /// Changes the material from the next step: `{ stiffness: k | [structural, shear, bend] (N/m; one number
    /// gives k, k/2, k/10), damping (N·s/m along each spring), drag (N·s/m per point), gravity (m/s²),
    /// ground (m, or null) }`; what is left out stays.
    #[wasm_bindgen(js_name = setMaterial)]
    pub fn set_material(
        &mut self,
        #[wasm_bindgen(
            unchecked_param_type = "{ stiffness?: number | ArrayLike<number>; damping?: number; drag?: number; gravity?: number; ground?: number | null }"
        )]
        options: JsValue,
    ) -> Result<(), JsValue> {
        let m = material(&options, self.inner.material())?;
        self.inner.set_material(m).map_err(err)
    }

    /// `steps` steps of `dt` seconds (in `(0, 0.1]`). Returns how many it took: fewer when the next would
    /// have blown up (the state is then the one before it).
    pub fn step(&mut self, dt: f64, steps: f64) -> Result<u32, JsValue> {
        let dt = args::number("dt", dt)?;
        let steps = args::whole("steps", steps, 1.0, MAX_STEPS)?;
        for k in 0..steps {
            if self.inner.step(dt).map_err(err)? == Stepped::Diverged {
                return Ok(k as u32);
            }
        }
        Ok(steps as u32)
    }

    /// The index of the point nearest `p` (`[x, y, z]`): the point a pointer picks to drag.
    pub fn nearest(&self, p: NumberArray) -> Result<u32, JsValue> {
        Ok(self.inner.nearest(args::vector("p", &p)?) as u32)
    }

    /// Runs the steps of `dt` seconds that `seconds` of wall time owe (anim-core's one accumulator: the rest
    /// is carried to the next call; at most `maxSteps`, 1 to 1000, default 400; time beyond is dropped):
    /// `{ steps, diverged }`, `diverged` when a step would have blown up (the state is then the one before
    /// it and nothing is owed).
    #[wasm_bindgen(unchecked_return_type = "{ steps: number; diverged: boolean }")]
    pub fn advance(&mut self, seconds: f64, dt: f64, max_steps: Option<f64>) -> Result<js_sys::Object, JsValue> {
        let seconds = args::in_range("seconds", seconds, 0.0, f64::MAX)?;
        let dt = args::number("dt", dt)?;
        let most = args::whole("maxSteps", max_steps.unwrap_or(400.0), 1.0, stepping::MAX_STEPS_PER_ADVANCE as f64)?;
        let params = stepping::StepParams::new(dt, most).map_err(err)?;
        let r = self.inner.advance(seconds, &params).map_err(err)?;
        let o = js_sys::Object::new();
        // Setting a property on a fresh plain object cannot fail.
        let _ = js_sys::Reflect::set(&o, &JsValue::from_str("steps"), &JsValue::from_f64(r.steps as f64));
        let _ = js_sys::Reflect::set(&o, &JsValue::from_str("diverged"), &JsValue::from_bool(r.diverged));
        Ok(o)
    }

    /// Holds point `i` at `at` (`[x, y, z]`: a dragged point), or lets it go (`null`).
    pub fn pin(&mut self, i: f64, at: Option<NumberArray>) -> Result<(), JsValue> {
        let i = args::whole("i", i, 0.0, (self.inner.len() - 1) as f64)?;
        let at = at.map(|a| args::vector("at", &a)).transpose()?;
        self.inner.pin(i, at).map_err(err)
    }

    /// Lets point `i` go moving at `velocity` (`[x, y, z]` m/s: a thrown point) for steps of `dt` seconds
    /// (Verlet's previous position is set from them).
    pub fn release(&mut self, i: f64, velocity: NumberArray, dt: f64) -> Result<(), JsValue> {
        let i = args::whole("i", i, 0.0, (self.inner.len() - 1) as f64)?;
        let velocity = args::vector("velocity", &velocity)?;
        let dt = args::number("dt", dt)?;
        self.inner.release(i, velocity, dt).map_err(err)
    }

    /// Whether point `i` is held.
    #[wasm_bindgen(js_name = isPinned)]
    pub fn is_pinned(&self, i: f64) -> bool {
        i >= 0.0 && i.fract() == 0.0 && self.inner.is_pinned(i as usize)
    }

    /// The positions, 3 `f32` per point (what the GPU draws).
    pub fn positions(&mut self) -> Vec<f32> {
        self.inner.positions_f32(&mut self.scratch);
        self.scratch.clone()
    }

    /// The springs' ends, 2 point indices per spring.
    pub fn springs(&self) -> Vec<u32> {
        self.inner.springs().iter().flat_map(|s| [s.a, s.b]).collect()
    }

    /// Each spring's family: 0 structural, 1 shear, 2 bending.
    #[wasm_bindgen(js_name = springKinds)]
    pub fn spring_kinds(&self) -> Vec<u8> {
        self.inner.springs().iter().map(|s| s.kind as u8).collect()
    }

    /// The mass of each point (kg).
    #[wasm_bindgen(js_name = pointMass)]
    pub fn point_mass(&self) -> f64 {
        self.inner.point_mass()
    }

    /// An upper bound of the fastest vibration's angular frequency (rad/s), `√(2 max_i Σ_j k_ij / m)`: the
    /// symplectic integrators are stable while it times `dt` stays below 2.
    #[wasm_bindgen(js_name = frequencyBound)]
    pub fn frequency_bound(&self) -> f64 {
        self.inner.frequency_bound()
    }

    /// How much one undamped explicit Euler step of `dt` (s, in `[MIN_DT, MAX_DT]` of anim-core's stepping)
    /// enlarges the fastest vibration this system can have (`frequencyBound()`): `|1 ± iωΔt| = √(1 + ω²Δt²)`,
    /// above 1 for every step (anim-core's `SpringSystem::explicit_euler_growth`).
    #[wasm_bindgen(js_name = explicitEulerGrowth)]
    pub fn explicit_euler_growth(&self, dt: f64) -> Result<f64, JsValue> {
        let dt = args::in_range("dt", dt, stepping::MIN_DT, stepping::MAX_DT)?;
        Ok(SpringSystem::explicit_euler_growth(self.inner.frequency_bound(), dt))
    }

    /// `[kinetic, spring, gravity]` energy (J; gravity's zero at y = 0).
    pub fn energy(&self) -> Vec<f64> {
        let (k, s, g) = self.inner.energy();
        vec![k, s, g]
    }

    /// A cloth's surface for the renderer's `setSurface`: two triangles a cell, per-vertex normals, in
    /// `color` (linear RGB, each channel in [0, 1]); empty for a jelly.
    pub fn surface(&mut self, color: NumberArray) -> Result<Vec<f32>, JsValue> {
        let c = args::numbers("color", &color, 3)?;
        // A channel beyond f32's range would write ±Infinity into the vertex data.
        args::fractions("color", &c)?;
        let mut out = std::mem::take(&mut self.scratch);
        self.inner.grid_surface_f32(self.grid, [c[0] as f32, c[1] as f32, c[2] as f32], &mut out);
        let result = out.clone();
        self.scratch = out;
        Ok(result)
    }
}

// The points a system may have, for the docs of `cloth` and `jelly`.
const _: () = assert!(elastic::MAX_POINTS >= 128 * 128);
