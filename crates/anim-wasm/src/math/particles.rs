//! `ParticleSystem`, `Fluid` and `Flock`: anim-core's particle systems (an emitter with forces, a
//! position-based fluid, boids). Their drawn data (`instances`, `poses`) are `Float32Array` views over wasm
//! memory — 100,000 particles cross to the renderer without a copy on this side — valid until the memory
//! next grows (read them again each frame rather than keeping one).

use crate::args;
use anim_core::particles::{
    self, Attractor, Emitter, FlockParams, FluidParams, Forces, Ground, INSTANCE_FLOATS, MAX_ATTRACTORS, MAX_PARTICLES,
    emitter::MAX_STEPS_PER_ADVANCE,
};
use anim_core::{AnimError, ErrorParam};
use glam::Vec3;
use wasm_bindgen::prelude::*;

/// The most steps one `step` call takes.
const MAX_STEPS: f64 = 10_000.0;
/// Seeds are whole numbers a JS number holds exactly.
const MAX_SEED: f64 = 9_007_199_254_740_991.0;

/// `snake_case` → `camelCase`, for anim-core's parameter names in an `options` object.
fn camel(name: &str) -> String {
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

/// anim-core's error about a field of `options` (or a direct argument: `capacity`, `dt`, `count`, …).
fn err(e: AnimError) -> JsValue {
    let name = match &e {
        AnimError::OutOfRange { name, .. } => name,
        AnimError::ZeroVector => "direction",
        _ => "options",
    };
    let direct = ["capacity", "dt", "elapsed", "count", "spacing", "columns"];
    let name = if direct.contains(&name) { name.to_string() } else { format!("options.{}", camel(name)) };
    args::core_error(&name, e)
}

fn get(options: &JsValue, key: &str) -> JsValue {
    if options.is_object() {
        js_sys::Reflect::get(options, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
    } else {
        JsValue::UNDEFINED
    }
}

/// `options[key]` as `f32`, if given.
fn num(options: &JsValue, key: &str) -> Result<Option<f32>, JsValue> {
    Ok(args::option(options, key)?.map(|v| v as f32))
}

/// `options[key]` as `len` numbers, if given.
fn nums<const N: usize>(options: &JsValue, key: &str) -> Result<Option<[f32; N]>, JsValue> {
    let v = get(options, key);
    if v.is_undefined() {
        return Ok(None);
    }
    let n = args::numbers(&format!("options.{key}"), &v, N)?;
    Ok(Some(core::array::from_fn(|k| n[k] as f32)))
}

fn vec3(options: &JsValue, key: &str) -> Result<Option<Vec3>, JsValue> {
    Ok(nums::<3>(options, key)?.map(Vec3::from_array))
}

/// Sets `*field` from `options[key]` when given.
fn set<T>(field: &mut T, v: Option<T>) {
    if let Some(v) = v {
        *field = v;
    }
}

fn seed(seed: f64) -> Result<u64, JsValue> {
    Ok(args::whole("seed", seed, 0.0, MAX_SEED)? as u64)
}

fn check_options(options: &JsValue) -> Result<(), JsValue> {
    if options.is_undefined() || options.is_null() || options.is_object() {
        Ok(())
    } else {
        Err(args::fail("options", "not-an-object", "options must be an object", &[]))
    }
}

/// An emitter's particles (slide 2): born at a rate with random lifetimes, directions and speeds, pushed by
/// gravity, buoyancy, drag towards a gusting and swirling wind and attractors, bounced by the ground, their
/// size and colour interpolated over life; struct-of-arrays `f32` in wasm, updated with `simd128`. The same
/// `seed` gives the same run. Metres, seconds, y up.
#[wasm_bindgen]
pub struct ParticleSystem {
    inner: particles::ParticleSystem,
    /// `capacity · 8` floats, allocated once: `instances()` is a view of its first `count · 8`.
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
        let mean_life = 0.5 * (e.lifetime[0] + e.lifetime[1]);
        let rate = match rate {
            Some(r) => args::in_range("rate", r, 0.0, 1e8)? as f32,
            None => capacity as f32 / mean_life,
        };
        let dt = args::in_range("dt", dt.unwrap_or(1.0 / 120.0), 1e-5, 0.1)? as f32;
        let inner = particles::ParticleSystem::new(capacity, dt, seed, Emitter { rate, ..e }, f, g).map_err(err)?;
        Ok(ParticleSystem { inner, instances: vec![0.0; capacity * INSTANCE_FLOATS].into_boxed_slice() })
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
        check_options(&options)?;
        let mut e = self.inner.emitter();
        set(&mut e.rate, num(&options, "rate")?);
        set(&mut e.lifetime, nums(&options, "lifetime")?);
        set(&mut e.origin, vec3(&options, "origin")?);
        set(&mut e.radius, num(&options, "radius")?);
        set(&mut e.direction, vec3(&options, "direction")?);
        set(&mut e.cone, num(&options, "cone")?);
        set(&mut e.speed, nums(&options, "speed")?);
        set(&mut e.size, nums(&options, "size")?);
        if let Some(c) = nums::<8>(&options, "color")? {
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
        check_options(&options)?;
        let mut f: Forces = self.inner.forces();
        set(&mut f.gravity, vec3(&options, "gravity")?);
        set(&mut f.buoyancy, num(&options, "buoyancy")?);
        set(&mut f.drag, num(&options, "drag")?);
        set(&mut f.wind, vec3(&options, "wind")?);
        set(&mut f.gust, num(&options, "gust")?);
        set(&mut f.turbulence, num(&options, "turbulence")?);
        set(&mut f.swirl, num(&options, "swirl")?);
        let list = get(&options, "attractors");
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
                let position = args::vector(&format!("{name}.position"), &get(&a, "position"))?.as_vec3();
                let strength =
                    args::number(&format!("{name}.strength"), get(&a, "strength").as_f64().unwrap_or(f64::NAN))?;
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
        check_options(&options)?;
        let mut g = self.inner.ground().unwrap_or(Ground { height: 0.0, restitution: 0.5, friction: 0.1 });
        set(&mut g.height, num(&options, "height")?);
        set(&mut g.restitution, num(&options, "restitution")?);
        set(&mut g.friction, num(&options, "friction")?);
        self.inner.set_ground(Some(g)).map_err(err)
    }

    /// Runs the fixed steps that `seconds` (finite, not negative) of wall time owe (the rest carried to the
    /// next call), at most 16; returns how many it took.
    pub fn advance(&mut self, seconds: f64) -> Result<u32, JsValue> {
        let s = args::in_range("seconds", seconds, 0.0, f64::MAX)?;
        let taken = self.inner.advance(s).map_err(err)?;
        debug_assert!(taken <= MAX_STEPS_PER_ADVANCE);
        Ok(taken as u32)
    }

    /// `steps` fixed steps (1 to 10,000; default 1).
    pub fn step(&mut self, steps: Option<f64>) -> Result<(), JsValue> {
        for _ in 0..args::whole("steps", steps.unwrap_or(1.0), 1.0, MAX_STEPS)? {
            self.inner.step();
        }
        Ok(())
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
    check_options(options)?;
    let mut p = base;
    set(&mut p.radius, num(options, "radius")?);
    set(&mut p.rest_density, num(options, "restDensity")?);
    set(&mut p.stiffness, num(options, "stiffness")?);
    set(&mut p.near_stiffness, num(options, "nearStiffness")?);
    set(&mut p.viscosity, nums(options, "viscosity")?);
    set(&mut p.gravity, num(options, "gravity")?);
    set(&mut p.width, num(options, "width")?);
    set(&mut p.height, num(options, "height")?);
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
        let dt = args::in_range("dt", dt.unwrap_or(1.0 / 120.0), 1e-4, 0.05)? as f32;
        let inner = particles::Fluid::dam_break(columns, rows, spacing, p, dt, seed).map_err(err)?;
        let n = inner.len();
        Ok(Fluid { inner, instances: vec![0.0; n * INSTANCE_FLOATS].into_boxed_slice() })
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

    /// `steps` steps (1 to 10,000; default 1).
    pub fn step(&mut self, steps: Option<f64>) -> Result<(), JsValue> {
        for _ in 0..args::whole("steps", steps.unwrap_or(1.0), 1.0, MAX_STEPS)? {
            self.inner.step();
        }
        Ok(())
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

    /// `[kinetic, potential]` energy per unit mass of each particle, summed (J/kg).
    pub fn energy(&self) -> Vec<f64> {
        let (k, g) = self.inner.energy();
        vec![k, g]
    }

    /// Each particle's density `ρ = Σ (1 − r/h)²` in the last step (dimensionless; the rest density is the
    /// target).
    pub fn densities(&self) -> Vec<f32> {
        self.inner.densities().to_vec()
    }

    /// The particles for the renderer's `setParticles` (8 floats each; coloured by speed), a view over wasm
    /// memory, valid until the memory next grows.
    pub fn instances(&mut self) -> js_sys::Float32Array {
        let n = self.inner.write_instances(&mut self.instances).unwrap_or(0);
        // SAFETY: as `ParticleSystem::instances`.
        unsafe { js_sys::Float32Array::view(&self.instances[..n]) }
    }
}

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
    check_options(options)?;
    let mut p = base;
    set(&mut p.perception, num(options, "perception")?);
    set(&mut p.separation_radius, num(options, "separationRadius")?);
    set(&mut p.separation, num(options, "separation")?);
    set(&mut p.alignment, num(options, "alignment")?);
    set(&mut p.cohesion, num(options, "cohesion")?);
    set(&mut p.avoidance, num(options, "avoidance")?);
    set(&mut p.speed, nums(options, "speed")?);
    set(&mut p.max_force, num(options, "maxForce")?);
    set(&mut p.half, vec3(options, "half")?);
    let list = get(options, "obstacles");
    if !list.is_undefined() {
        let o = args::any_numbers("options.obstacles", &list)?;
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
        let dt = args::in_range("dt", dt.unwrap_or(1.0 / 60.0), 1e-4, 0.1)? as f32;
        let inner = particles::Flock::new(count, p, dt, seed).map_err(err)?;
        Ok(Flock { inner, poses: vec![0.0; 7 * count].into_boxed_slice() })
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

    /// `steps` steps (1 to 10,000; default 1).
    pub fn step(&mut self, steps: Option<f64>) -> Result<(), JsValue> {
        for _ in 0..args::whole("steps", steps.unwrap_or(1.0), 1.0, MAX_STEPS)? {
            self.inner.step();
        }
        Ok(())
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

// `instances` holds a particle as the renderer's particle record.
const _: () = assert!(INSTANCE_FLOATS == 8);
