//! `ParticleSystem`: an emitter with forces (anim-core's `particles::ParticleSystem`).

use super::{advance, err, repeat, seed};
use crate::args;
use anim_core::ErrorParam;
use anim_core::layout::PARTICLE_FLOATS;
use anim_core::particles::{self, Attractor, Emitter, Forces, Ground, MAX_ATTRACTORS, MAX_PARTICLES};
use wasm_bindgen::prelude::*;

/// An emitter's particles (slide 2): born at a rate with random lifetimes, directions and speeds, pushed by
/// gravity, buoyancy, drag towards a gusting and swirling wind and attractors, bounced by the ground, their
/// size and colour interpolated over life; struct-of-arrays `f32` in wasm, updated with `simd128`. The same
/// `seed` gives the same run. Metres, seconds, y up.
#[wasm_bindgen]
pub struct ParticleSystem {
    inner: particles::ParticleSystem,
    /// `capacity · PARTICLE_FLOATS` floats, allocated once: `instances()` is a view of its first `count` records.
    instances: Box<[f32]>,
}

#[wasm_bindgen]
impl ParticleSystem {
    /// A `"smoke"` or `"fountain"` preset holding at most `capacity` particles (1 to 1,000,000), stepped
    /// `dt` seconds at a time (default 1/120; 1e-5 to 0.1), its randomness from `seed` (a whole number);
    /// `rate` particles a second (default: `capacity` over the mean lifetime, so that it fills up).
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "'smoke' | 'fountain'")] preset: JsValue,
        capacity: f64,
        seed_value: f64,
        rate: Option<f64>,
        dt: Option<f64>,
    ) -> Result<ParticleSystem, JsValue> {
        let preset = args::choice("preset", &preset, &["smoke", "fountain"])?;
        let capacity = args::whole("capacity", capacity, 1.0, MAX_PARTICLES as f64)?;
        let seed = seed(seed_value)?;
        let (e, f, g) = if preset == "smoke" { particles::smoke(0.0) } else { particles::fountain(0.0) };
        let rate = match rate {
            Some(r) => args::in_range("rate", r, 0.0, 1e8)? as f32,
            None => e.filling_rate(capacity),
        };
        let dt = args::in_range("dt", dt.unwrap_or(particles::DEFAULT_DT), 1e-5, 0.1)? as f32;
        let inner = particles::ParticleSystem::new(capacity, dt, seed, Emitter { rate, ..e }, f, g).map_err(err)?;
        Ok(ParticleSystem { inner, instances: vec![0.0; capacity * PARTICLE_FLOATS].into_boxed_slice() })
    }

    /// Changes the emitter from the next step: `{ rate, lifetime: [min, max], origin: [x, y, z], radius,
    /// direction: [x, y, z], cone (half-angle, rad), speed: [min, max], size: [birth, death],
    /// color: [r, g, b, a, r, g, b, a] (birth, death; linear, 0–1) }`; what is left out stays.
    #[wasm_bindgen(js_name = setEmitter)]
    pub fn set_emitter(
        &mut self,
        #[wasm_bindgen(
            unchecked_param_type = "{ rate?: number; lifetime?: ArrayLike<number>; origin?: ArrayLike<number>; radius?: number; direction?: ArrayLike<number>; cone?: number; speed?: ArrayLike<number>; size?: ArrayLike<number>; color?: ArrayLike<number> }"
        )]
        options: JsValue,
    ) -> Result<(), JsValue> {
        let o = args::Options::new("options", &options)?;
        let mut e = self.inner.emitter();
        args::set(&mut e.rate, o.f32("rate")?);
        args::set(&mut e.lifetime, o.f32s("lifetime")?);
        args::set(&mut e.origin, o.vector("origin")?.map(|v| v.as_vec3()));
        args::set(&mut e.radius, o.f32("radius")?);
        args::set(&mut e.direction, o.vector("direction")?.map(|v| v.as_vec3()));
        args::set(&mut e.cone, o.f32("cone")?);
        args::set(&mut e.speed, o.f32s("speed")?);
        args::set(&mut e.size, o.f32s("size")?);
        if let Some(c) = o.f32s::<8>("color")? {
            e.color = [[c[0], c[1], c[2], c[3]], [c[4], c[5], c[6], c[7]]];
        }
        self.inner.set_emitter(e).map_err(err)
    }

    /// Changes the forces from the next step: `{ gravity: [x, y, z], buoyancy, drag (1/s), wind: [x, y, z],
    /// gust (0–10, the wind's relative variation), turbulence (m/s), swirl (m, the swirls' size),
    /// attractors: [{ position: [x, y, z], strength (m³/s², negative repels), softening (m) }] (at most 2) }`;
    /// what is left out stays.
    #[wasm_bindgen(js_name = setForces)]
    pub fn set_forces(
        &mut self,
        #[wasm_bindgen(
            unchecked_param_type = "{ gravity?: ArrayLike<number>; buoyancy?: number; drag?: number; wind?: ArrayLike<number>; gust?: number; turbulence?: number; swirl?: number; attractors?: { position: ArrayLike<number>; strength: number; softening?: number }[] }"
        )]
        options: JsValue,
    ) -> Result<(), JsValue> {
        let o = args::Options::new("options", &options)?;
        let mut f: Forces = self.inner.forces();
        args::set(&mut f.gravity, o.vector("gravity")?.map(|v| v.as_vec3()));
        args::set(&mut f.buoyancy, o.f32("buoyancy")?);
        args::set(&mut f.drag, o.f32("drag")?);
        args::set(&mut f.wind, o.vector("wind")?.map(|v| v.as_vec3()));
        args::set(&mut f.gust, o.f32("gust")?);
        args::set(&mut f.turbulence, o.f32("turbulence")?);
        args::set(&mut f.swirl, o.f32("swirl")?);
        let list = o.get("attractors");
        if !list.is_undefined() {
            let Some(array) = list.dyn_ref::<js_sys::Array>() else {
                return Err(args::fail(
                    "options.attractors",
                    "not-an-array",
                    "options.attractors must be an array",
                    &[],
                ));
            };
            if array.length() as usize > MAX_ATTRACTORS {
                return Err(args::fail(
                    "options.attractors",
                    "too-many",
                    format!("options.attractors holds at most {MAX_ATTRACTORS}"),
                    &[("max", ErrorParam::Count(MAX_ATTRACTORS))],
                ));
            }
            f.attractors = [None; MAX_ATTRACTORS];
            for (k, a) in array.iter().enumerate() {
                let name = format!("options.attractors[{k}]");
                if !a.is_object() {
                    return Err(args::fail(&name, "not-an-object", format!("{name} must be an object"), &[]));
                }
                let position = args::vector(
                    &format!("{name}.position"),
                    &js_sys::Reflect::get(&a, &JsValue::from_str("position")).unwrap_or(JsValue::UNDEFINED),
                )?
                .as_vec3();
                let strength = args::number(
                    &format!("{name}.strength"),
                    js_sys::Reflect::get(&a, &JsValue::from_str("strength"))
                        .ok()
                        .and_then(|v| v.as_f64())
                        .unwrap_or(f64::NAN),
                )?;
                let softening = args::option(&a, "softening")?.unwrap_or(0.1);
                f.attractors[k] = Some(Attractor { position, strength: strength as f32, softening: softening as f32 });
            }
        }
        self.inner.set_forces(f).map_err(err)
    }

    /// Sets the ground `{ height, restitution (0–1), friction (0–1) }` (what is left out stays), or removes
    /// it (`null`).
    #[wasm_bindgen(js_name = setGround)]
    pub fn set_ground(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "{ height?: number; restitution?: number; friction?: number } | null")]
        options: JsValue,
    ) -> Result<(), JsValue> {
        if options.is_null() {
            return self.inner.set_ground(None).map_err(err);
        }
        let o = args::Options::new("options", &options)?;
        let mut g = self.inner.ground().unwrap_or(Ground { height: 0.0, restitution: 0.5, friction: 0.1 });
        args::set(&mut g.height, o.f32("height")?);
        args::set(&mut g.restitution, o.f32("restitution")?);
        args::set(&mut g.friction, o.f32("friction")?);
        self.inner.set_ground(Some(g)).map_err(err)
    }

    /// Runs the fixed steps that `seconds` (finite, not negative) of wall time owe (the rest carried to the
    /// next call), at most 4 (a slow frame falls behind rather than freezing the page); returns how many
    /// it took.
    pub fn advance(&mut self, seconds: f64) -> Result<u32, JsValue> {
        advance(seconds, |s| self.inner.advance(s))
    }

    /// The smoke preset's opacity at birth for `count` particles, `min(0.3, 0.05 · √(10⁴ / count))`: dense
    /// smoke of many particles is thinner per particle to look as dense.
    #[wasm_bindgen(js_name = smokeOpacity)]
    pub fn smoke_opacity(count: f64) -> Result<f64, JsValue> {
        let n = args::whole("count", count, 0.0, MAX_PARTICLES as f64)?;
        Ok(f64::from(particles::smoke_opacity(n)))
    }

    /// `steps` fixed steps (1 to 10,000; default 1).
    pub fn step(&mut self, steps: Option<f64>) -> Result<(), JsValue> {
        repeat(steps, || self.inner.step())
    }

    /// How many particles are alive.
    #[wasm_bindgen(getter)]
    pub fn count(&self) -> u32 {
        self.inner.len() as u32
    }

    /// The most that can be alive at once.
    #[wasm_bindgen(getter)]
    pub fn capacity(&self) -> u32 {
        self.inner.capacity() as u32
    }

    /// Simulated seconds.
    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.inner.time()
    }

    /// The fixed step (s).
    #[wasm_bindgen(getter)]
    pub fn dt(&self) -> f64 {
        f64::from(self.inner.dt())
    }

    /// Particles born since the start.
    #[wasm_bindgen(getter)]
    pub fn born(&self) -> f64 {
        self.inner.born() as f64
    }

    /// Particles removed for leaving ±1e6 m or turning non-finite (0 in a sound run).
    #[wasm_bindgen(getter)]
    pub fn lost(&self) -> f64 {
        self.inner.lost() as f64
    }

    /// `Σ ½|v|²` over the particles (J per kg of each).
    #[wasm_bindgen(js_name = kineticEnergy)]
    pub fn kinetic_energy(&self) -> f64 {
        self.inner.kinetic_energy()
    }

    /// Every live particle's state, 8 floats each (a copy): position x, y, z, velocity x, y, z, age and
    /// lifetime (s), in the order of `instances()`.
    pub fn state(&self) -> Vec<f32> {
        let mut out = Vec::with_capacity(8 * self.inner.len());
        for i in 0..self.inner.len() {
            if let (Some((p, v, age)), Some(life)) = (self.inner.particle(i), self.inner.lifetime(i)) {
                out.extend_from_slice(&[p.x, p.y, p.z, v.x, v.y, v.z, age, life]);
            }
        }
        out
    }

    /// The live particles for the renderer's `setParticles`: 8 floats each (x, y, z, diameter, r, g, b, a),
    /// a view over wasm memory (no copy), valid until the memory next grows.
    pub fn instances(&mut self) -> js_sys::Float32Array {
        let n = self.inner.write_instances(&mut self.instances).unwrap_or(0);
        // SAFETY: the view aliases `instances`, a box allocated once and never reallocated, living as long
        // as this object; memory growth detaches the view in JS rather than leaving it dangling (see the
        // module's doc).
        unsafe { js_sys::Float32Array::view(&self.instances[..n]) }
    }
}
