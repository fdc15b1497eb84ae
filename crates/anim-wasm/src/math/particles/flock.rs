//! `Flock`: boids in a box (anim-core's `particles::Flock`).

use super::{advance, err, repeat, seed};
use crate::args;
use anim_core::ErrorParam;
use anim_core::layout::POSE_FLOATS;
use anim_core::particles::{self, FlockParams};
use glam::Vec3;
use wasm_bindgen::prelude::*;

/// A crowd as boids (slide 2): separation, alignment, cohesion, obstacle avoidance, in a box; each agent
/// oriented along its velocity by a quaternion (`+z` forward, wings level).
#[wasm_bindgen]
pub struct Flock {
    inner: particles::Flock,
    poses: Box<[f32]>,
}

/// `options` over `base`: `{ perception, separationRadius, separation, alignment, cohesion, avoidance,
/// speed: [min, max], maxForce, half: [x, y, z], obstacles: [x, y, z, r, …] (at most 4) }`.
fn flock_params(options: &JsValue, base: FlockParams) -> Result<FlockParams, JsValue> {
    let o = args::Options::new("options", options)?;
    let mut p = base;
    args::set(&mut p.perception, o.f32("perception")?);
    args::set(&mut p.separation_radius, o.f32("separationRadius")?);
    args::set(&mut p.separation, o.f32("separation")?);
    args::set(&mut p.alignment, o.f32("alignment")?);
    args::set(&mut p.cohesion, o.f32("cohesion")?);
    args::set(&mut p.avoidance, o.f32("avoidance")?);
    args::set(&mut p.speed, o.f32s("speed")?);
    args::set(&mut p.max_force, o.f32("maxForce")?);
    args::set(&mut p.half, o.vector("half")?.map(|v| v.as_vec3()));
    if let Some(o) = o.list("obstacles")? {
        args::whole_items("options.obstacles", o.len(), 4, "obstacle")?;
        if o.len() > 4 * particles::crowd::MAX_OBSTACLES {
            return Err(args::fail(
                "options.obstacles",
                "too-many",
                format!("options.obstacles holds at most {}", particles::crowd::MAX_OBSTACLES),
                &[("max", ErrorParam::Count(particles::crowd::MAX_OBSTACLES))],
            ));
        }
        p.obstacles = [(Vec3::ZERO, 0.0); particles::crowd::MAX_OBSTACLES];
        for (k, c) in o.chunks_exact(4).enumerate() {
            p.obstacles[k] = (Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32), c[3] as f32);
        }
    }
    Ok(p)
}

#[wasm_bindgen]
impl Flock {
    /// `count` agents (1 to 20,000) placed and headed at random from `seed`, stepped `dt` s at a time
    /// (default 1/60); `options` as in `setParams`, plus `perception` and the box `half` (they fix the
    /// neighbour grid).
    #[wasm_bindgen(constructor)]
    pub fn new(
        count: f64,
        seed_value: f64,
        #[wasm_bindgen(
            unchecked_param_type = "{ perception?: number; separationRadius?: number; separation?: number; alignment?: number; cohesion?: number; avoidance?: number; speed?: ArrayLike<number>; maxForce?: number; half?: ArrayLike<number>; obstacles?: ArrayLike<number> }"
        )]
        options: JsValue,
        dt: Option<f64>,
    ) -> Result<Flock, JsValue> {
        let count = args::whole("count", count, 1.0, particles::crowd::MAX_AGENTS as f64)?;
        let seed = seed(seed_value)?;
        let p = flock_params(&options, FlockParams::default())?;
        let dt = args::in_range("dt", dt.unwrap_or(particles::crowd::DEFAULT_DT), 1e-4, 0.1)? as f32;
        let inner = particles::Flock::new(count, p, dt, seed).map_err(err)?;
        Ok(Flock { inner, poses: vec![0.0; POSE_FLOATS * count].into_boxed_slice() })
    }

    /// Changes the steering from the next step (`{ separationRadius, separation, alignment, cohesion,
    /// avoidance, speed, maxForce, obstacles }`; perception and the box stay).
    #[wasm_bindgen(js_name = setParams)]
    pub fn set_params(
        &mut self,
        #[wasm_bindgen(
            unchecked_param_type = "{ separationRadius?: number; separation?: number; alignment?: number; cohesion?: number; avoidance?: number; speed?: ArrayLike<number>; maxForce?: number; obstacles?: ArrayLike<number> }"
        )]
        options: JsValue,
    ) -> Result<(), JsValue> {
        let p = flock_params(&options, self.inner.params())?;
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

    /// How many agents.
    #[wasm_bindgen(getter)]
    pub fn count(&self) -> u32 {
        self.inner.len() as u32
    }

    /// Simulated seconds.
    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.inner.time()
    }

    /// `|Σ v̂| / n`: 1 when all fly the same way, about `1/√n` at random.
    pub fn polarization(&self) -> f64 {
        f64::from(self.inner.polarization())
    }

    /// Each agent's pose, 7 floats (x, y, z, then the orientation w, x, y, z), a view over wasm memory,
    /// valid until the memory next grows.
    pub fn poses(&mut self) -> js_sys::Float32Array {
        let n = self.inner.write_poses(&mut self.poses).unwrap_or(0);
        // SAFETY: as `ParticleSystem::instances`.
        unsafe { js_sys::Float32Array::view(&self.poses[..n]) }
    }

    /// Agent `i`'s velocity `[x, y, z]` (m/s).
    pub fn velocity(&self, i: f64) -> Result<Vec<f64>, JsValue> {
        let i = args::whole("i", i, 0.0, (self.inner.len() - 1) as f64)?;
        let (_, v) = self.inner.agent(i).unwrap_or_default();
        Ok(v.as_dvec3().to_array().to_vec())
    }
}
