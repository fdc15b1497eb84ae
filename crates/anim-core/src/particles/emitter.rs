//! An emitter of particles and the forces on them (slide 2's particle systems: smoke, sparks): particles
//! born at a rate with a random lifetime, position, direction within a cone and speed; pushed by gravity,
//! buoyancy that fades as they age, drag towards the air's velocity (a gusting wind plus divergence-free
//! swirls), attractors; bounced by the ground; their size and colour interpolated over their life.

use super::kernel::{self, Lanes, MAX_ATTRACTORS, StepForces};
use super::{MAX_COORDINATE, MAX_PARTICLES, Rng, finite_vec, out_of_range, within};
use crate::AnimError;
use glam::Vec3;

/// Where, how often and how particles are born, and how they look over their life.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Emitter {
    /// Particles born per second.
    pub rate: f32,
    /// Lifetime drawn uniformly from `[min, max]` seconds.
    pub lifetime: [f32; 2],
    /// The centre of the disc they are born on (m).
    pub origin: Vec3,
    /// The disc's radius (m), across `direction`.
    pub radius: f32,
    /// The cone's axis (normalised when set).
    pub direction: Vec3,
    /// The cone's half-angle (rad): directions are uniform over its solid angle.
    pub cone: f32,
    /// Initial speed drawn uniformly from `[min, max]` m/s.
    pub speed: [f32; 2],
    /// Diameter (m) at birth and at death, interpolated linearly over the life.
    pub size: [f32; 2],
    /// Linear RGBA at birth and at death, interpolated linearly over the life.
    pub color: [[f32; 4]; 2],
}

/// A point that pulls (strength > 0) or pushes (< 0) with `strength · d / (|d|² + ε²)^{3/2}`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attractor {
    /// Where it is (m).
    pub position: Vec3,
    /// `G M` (m³/s²).
    pub strength: f32,
    /// `ε` (m): the pull's softening, so that a particle passing through it is not flung away.
    pub softening: f32,
}

/// The forces on every particle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Forces {
    /// Gravity (m/s²).
    pub gravity: Vec3,
    /// Upward acceleration at birth (m/s²), fading linearly to 0 at death (hot smoke cooling).
    pub buoyancy: f32,
    /// The rate (1/s) at which a particle's velocity relaxes to the air's velocity.
    pub drag: f32,
    /// The wind: the air's mean velocity (m/s).
    pub wind: Vec3,
    /// The gusts: the wind's speed varies by up to this fraction, smoothly (seeded value noise in time).
    pub gust: f32,
    /// The swirls' speed (m/s) and size (m): an Arnold–Beltrami–Childress flow carried by the wind.
    pub turbulence: f32,
    /// The swirls' size (m).
    pub swirl: f32,
    /// Attractors (at most [`MAX_ATTRACTORS`]).
    pub attractors: [Option<Attractor>; MAX_ATTRACTORS],
}

/// The ground plane `y = height`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ground {
    /// Its height (m).
    pub height: f32,
    /// The normal speed kept at a bounce, `[0, 1]`.
    pub restitution: f32,
    /// The tangential speed lost each step in contact, `[0, 1]`.
    pub friction: f32,
}

/// Seconds between the gusts' random keys.
const GUST_PERIOD: f64 = 1.5;

/// An emitter's particles: struct-of-arrays `f32` storage (positions, velocities, ages, inverse
/// lifetimes), advanced in fixed steps.
#[derive(Clone, Debug, PartialEq)]
pub struct ParticleSystem {
    x: Vec<f32>,
    y: Vec<f32>,
    z: Vec<f32>,
    vx: Vec<f32>,
    vy: Vec<f32>,
    vz: Vec<f32>,
    age: Vec<f32>,
    inv_life: Vec<f32>,
    capacity: usize,
    emitter: Emitter,
    forces: Forces,
    ground: Option<Ground>,
    rng: Rng,
    /// The gusts' own generator (so that the wind does not depend on how many particles were born) and
    /// the two keys the present gust lies between.
    gust_rng: Rng,
    gust_keys: [f32; 2],
    gust_index: u64,
    dt: f32,
    time: f64,
    accumulator: crate::stepping::Accumulator,
    /// Births owed from fractional `rate · dt` (carried to the next step).
    owed: f32,
    born: u64,
    lost: u64,
}

fixed_step!(ParticleSystem, "particles");

impl Emitter {
    /// The mean of the lifetime range (s).
    #[must_use]
    pub fn mean_lifetime(&self) -> f32 {
        0.5 * (self.lifetime[0] + self.lifetime[1])
    }

    /// The birth rate at which `capacity` particles are alive once the first have lived their mean
    /// lifetime: `capacity / mean_lifetime` (a system that fills up and then holds steady).
    #[must_use]
    pub fn filling_rate(&self, capacity: usize) -> f32 {
        capacity as f32 / self.mean_lifetime()
    }

    /// # Errors
    /// A value out of its range, named: `rate` in `[0, 1e8]`, `lifetime` `0 < min ≤ max ≤ 1e4`, `radius`
    /// in `[0, 1e3]`, `direction` non-zero, `cone` in `[0, π]`, `speed` `0 ≤ min ≤ max ≤ 1e4`, `size` in
    /// `[0, 1e3]`, `color` in `[0, 1]`, `origin` within ±1e6.
    pub fn check(&self) -> Result<(), AnimError> {
        within("rate", self.rate, 0.0, 1e8, "[0, 1e8]")?;
        within("lifetime", self.lifetime[0], 1e-3, 1e4, "[0.001, 1e4]")?;
        within("lifetime", self.lifetime[1], self.lifetime[0], 1e4, "[lifetime min, 1e4]")?;
        finite_vec("origin", self.origin)?;
        within("radius", self.radius, 0.0, 1e3, "[0, 1e3]")?;
        finite_vec("direction", self.direction)?;
        if self.direction.length_squared() < 1e-12 {
            return Err(AnimError::ZeroVector);
        }
        within("cone", self.cone, 0.0, core::f32::consts::PI, "[0, π]")?;
        within("speed", self.speed[0], 0.0, 1e4, "[0, 1e4]")?;
        within("speed", self.speed[1], self.speed[0], 1e4, "[speed min, 1e4]")?;
        for s in self.size {
            within("size", s, 0.0, 1e3, "[0, 1e3]")?;
        }
        for c in self.color.iter().flatten() {
            within("color", *c, 0.0, 1.0, "[0, 1]")?;
        }
        Ok(())
    }
}

impl Forces {
    /// # Errors
    /// A value out of its range, named: `gravity`, `wind` within ±1e4, `buoyancy` within ±1e4, `drag` in
    /// `[0, 1e3]`, `gust` in `[0, 10]`, `turbulence` in `[0, 1e3]`, `swirl` in `[1e-3, 1e4]`, an attractor's
    /// `strength` within ±1e6 and `softening` in `[1e-3, 1e3]`.
    pub fn check(&self) -> Result<(), AnimError> {
        for (name, v) in [("gravity", self.gravity), ("wind", self.wind)] {
            for c in v.to_array() {
                within(name, c, -1e4, 1e4, "[-1e4, 1e4]")?;
            }
        }
        within("buoyancy", self.buoyancy, -1e4, 1e4, "[-1e4, 1e4]")?;
        within("drag", self.drag, 0.0, 1e3, "[0, 1e3]")?;
        within("gust", self.gust, 0.0, 10.0, "[0, 10]")?;
        within("turbulence", self.turbulence, 0.0, 1e3, "[0, 1e3]")?;
        within("swirl", self.swirl, 1e-3, 1e4, "[0.001, 1e4]")?;
        for a in self.attractors.iter().flatten() {
            finite_vec("attractor", a.position)?;
            within("strength", a.strength, -1e6, 1e6, "[-1e6, 1e6]")?;
            within("softening", a.softening, 1e-3, 1e3, "[0.001, 1e3]")?;
        }
        Ok(())
    }
}

impl Ground {
    /// # Errors
    /// `height` beyond ±1e6, `restitution` or `friction` outside `[0, 1]`.
    pub fn check(&self) -> Result<(), AnimError> {
        within("height", self.height, -MAX_COORDINATE, MAX_COORDINATE, super::COORDINATE_RANGE)?;
        within("restitution", self.restitution, 0.0, 1.0, "[0, 1]")?;
        within("friction", self.friction, 0.0, 1.0, "[0, 1]")
    }
}

/// The smoothstep blend of two keys, `s ∈ [0, 1]`.
fn smooth(a: f32, b: f32, s: f32) -> f32 {
    let s = s * s * (3.0 - 2.0 * s);
    a + (b - a) * s
}

impl ParticleSystem {
    /// An empty system of at most `capacity` particles, stepped `dt` seconds at a time, its randomness
    /// from `seed`. Storage for `capacity` is taken now: no step allocates.
    ///
    /// # Errors
    /// `capacity` outside `[1, MAX_PARTICLES]`, `dt` outside `[1e-5, 0.1]`, or an invalid emitter, forces
    /// or ground (see their `check`).
    pub fn new(
        capacity: usize,
        dt: f32,
        seed: u64,
        emitter: Emitter,
        forces: Forces,
        ground: Option<Ground>,
    ) -> Result<Self, AnimError> {
        if capacity == 0 || capacity > MAX_PARTICLES {
            return Err(out_of_range("capacity", capacity as f32, super::PARTICLES_RANGE));
        }
        within("dt", dt, 1e-5, 0.1, "[1e-5, 0.1]")?;
        let v = || Vec::with_capacity(capacity);
        let mut s = Self {
            x: v(),
            y: v(),
            z: v(),
            vx: v(),
            vy: v(),
            vz: v(),
            age: v(),
            inv_life: v(),
            capacity,
            emitter,
            forces,
            ground,
            rng: Rng::new(seed),
            gust_rng: Rng::new(seed ^ 0x9E37_79B9_7F4A_7C15),
            gust_keys: [0.0; 2],
            gust_index: 0,
            dt,
            time: 0.0,
            accumulator: crate::stepping::Accumulator::default(),
            owed: 0.0,
            born: 0,
            lost: 0,
        };
        s.set_emitter(emitter)?;
        s.set_forces(forces)?;
        s.set_ground(ground)?;
        s.gust_keys = [s.gust_rng.range(-1.0, 1.0), s.gust_rng.range(-1.0, 1.0)];
        Ok(s)
    }

    /// Changes the emitter from the next step (live particles keep their state).
    ///
    /// # Errors
    /// As [`Emitter::check`]; nothing changes then.
    pub fn set_emitter(&mut self, mut e: Emitter) -> Result<(), AnimError> {
        e.check()?;
        e.direction = e.direction.normalize();
        self.emitter = e;
        Ok(())
    }

    /// Changes the forces from the next step.
    ///
    /// # Errors
    /// As [`Forces::check`]; nothing changes then.
    pub fn set_forces(&mut self, f: Forces) -> Result<(), AnimError> {
        f.check()?;
        self.forces = f;
        Ok(())
    }

    /// Changes the ground (or removes it) from the next step.
    ///
    /// # Errors
    /// As [`Ground::check`]; nothing changes then.
    pub fn set_ground(&mut self, g: Option<Ground>) -> Result<(), AnimError> {
        if let Some(g) = &g {
            g.check()?;
        }
        self.ground = g;
        Ok(())
    }

    /// One fixed step: births, the update of every particle, deaths (by age, or a particle that left
    /// ±[`MAX_COORDINATE`] or is not finite: counted in [`lost`](Self::lost)).
    pub fn step(&mut self) {
        self.step_with(kernel::step);
    }

    /// [`step`](Self::step) through the portable loop alone, never the vectorised one: for the tests that
    /// check, in wasm, that both give the same numbers bit for bit.
    #[doc(hidden)]
    pub fn step_portable(&mut self) {
        self.step_with(kernel::step_portable);
    }

    /// The particles' arrays as the kernel takes them.
    fn lanes(&mut self) -> Lanes<'_> {
        Lanes {
            x: &mut self.x,
            y: &mut self.y,
            z: &mut self.z,
            vx: &mut self.vx,
            vy: &mut self.vy,
            vz: &mut self.vz,
            age: &mut self.age,
            inv_life: &self.inv_life,
        }
    }

    fn step_with(&mut self, update: fn(&StepForces, &mut Lanes<'_>)) {
        self.emit();
        let f = self.step_forces();
        update(&f, &mut self.lanes());
        self.time += f64::from(self.dt);
        self.retire();
    }

    /// This step's forces: the gust's value noise and the swirls' drift evaluated once.
    fn step_forces(&mut self) -> StepForces {
        // The keys at whole multiples of GUST_PERIOD, drawn as the time reaches them.
        let index = (self.time / GUST_PERIOD).floor() as u64;
        while self.gust_index < index {
            self.gust_keys = [self.gust_keys[1], self.gust_rng.range(-1.0, 1.0)];
            self.gust_index += 1;
        }
        let s = ((self.time / GUST_PERIOD).fract()) as f32;
        let gust = 1.0 + self.forces.gust * smooth(self.gust_keys[0], self.gust_keys[1], s);
        let wave = 1.0 / self.forces.swirl;
        let t = self.time as f32;
        let mut f = StepForces {
            dt: self.dt,
            gravity: self.forces.gravity,
            buoyancy: self.forces.buoyancy,
            drag: self.forces.drag,
            air: self.forces.wind * gust,
            turbulence: self.forces.turbulence,
            wave,
            shift: -self.forces.wind * (wave * t),
            attractor: [Vec3::ZERO; MAX_ATTRACTORS],
            strength: [0.0; MAX_ATTRACTORS],
            soft2: [1.0; MAX_ATTRACTORS],
            attractors: 0,
            ground: f32::NEG_INFINITY,
            restitution: 0.0,
            keep: 1.0,
        };
        for a in self.forces.attractors.iter().flatten() {
            let k = f.attractors;
            f.attractor[k] = a.position;
            f.strength[k] = a.strength;
            f.soft2[k] = a.softening * a.softening;
            f.attractors += 1;
        }
        if let Some(g) = self.ground {
            f.ground = g.height;
            f.restitution = g.restitution;
            f.keep = 1.0 - g.friction;
        }
        f
    }

    /// Births owed this step, up to the capacity; each is born at a random moment within the step (its
    /// age and position advanced to the step's start), so a high rate shows no bands.
    fn emit(&mut self) {
        self.owed += self.emitter.rate * self.dt;
        let due = self.owed.floor();
        self.owed -= due;
        let room = self.capacity - self.x.len();
        let e = self.emitter;
        let (u, w) = e.direction.any_orthonormal_pair();
        let cos_cone = e.cone.cos();
        for _ in 0..(due as usize).min(room) {
            // Uniform on the disc (√ for the area), uniform over the cone's solid angle (cos θ uniform).
            let (rho, phi) = (e.radius * self.rng.unit().sqrt(), core::f32::consts::TAU * self.rng.unit());
            let cos_t = 1.0 - self.rng.unit() * (1.0 - cos_cone);
            let sin_t = (1.0 - cos_t * cos_t).max(0.0).sqrt();
            let psi = core::f32::consts::TAU * self.rng.unit();
            let dir = e.direction * cos_t + (u * psi.cos() + w * psi.sin()) * sin_t;
            let v = dir * self.rng.range(e.speed[0], e.speed[1]);
            let life = self.rng.range(e.lifetime[0], e.lifetime[1]);
            let early = self.rng.unit() * self.dt;
            let p = e.origin + (u * phi.cos() + w * phi.sin()) * rho + v * early;
            self.x.push(p.x);
            self.y.push(p.y);
            self.z.push(p.z);
            self.vx.push(v.x);
            self.vy.push(v.y);
            self.vz.push(v.z);
            self.age.push(early);
            self.inv_life.push(1.0 / life);
        }
        self.born += (due as u64).min(room as u64);
    }

    /// Removes the particles past their life, beyond ±[`MAX_COORDINATE`] or not finite (swapping the last
    /// one in: the arrays stay dense).
    fn retire(&mut self) {
        // A first pass without branches (it vectorises): in most steps of a long-lived system nobody goes.
        let due = kernel::count_gone(&self.lanes());
        if due == 0 {
            return;
        }
        let mut i = 0;
        while i < self.x.len() {
            let (go, inside) = kernel::gone(
                self.x[i],
                self.y[i],
                self.z[i],
                self.vx[i],
                self.vy[i],
                self.vz[i],
                self.age[i],
                self.inv_life[i],
            );
            if go {
                if !inside {
                    self.lost += 1;
                }
                for a in [
                    &mut self.x,
                    &mut self.y,
                    &mut self.z,
                    &mut self.vx,
                    &mut self.vy,
                    &mut self.vz,
                    &mut self.age,
                    &mut self.inv_life,
                ] {
                    a.swap_remove(i);
                }
            } else {
                i += 1;
            }
        }
    }

    /// How many particles are alive.
    #[must_use]
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether none is alive.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// The most that can be alive at once.
    #[must_use]
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Simulated seconds (whole steps).
    #[must_use]
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The fixed step (s).
    #[must_use]
    pub fn dt(&self) -> f32 {
        self.dt
    }

    /// Particles born since the start.
    #[must_use]
    pub fn born(&self) -> u64 {
        self.born
    }

    /// Particles removed for leaving ±[`MAX_COORDINATE`] or turning non-finite (0 in a sound run).
    #[must_use]
    pub fn lost(&self) -> u64 {
        self.lost
    }

    /// The emitter.
    #[must_use]
    pub fn emitter(&self) -> Emitter {
        self.emitter
    }

    /// The forces.
    #[must_use]
    pub fn forces(&self) -> Forces {
        self.forces
    }

    /// The ground, if any.
    #[must_use]
    pub fn ground(&self) -> Option<Ground> {
        self.ground
    }

    /// Particle `i`'s position, velocity and age (s), if alive.
    #[must_use]
    pub fn particle(&self, i: usize) -> Option<(Vec3, Vec3, f32)> {
        (i < self.len()).then(|| {
            (Vec3::new(self.x[i], self.y[i], self.z[i]), Vec3::new(self.vx[i], self.vy[i], self.vz[i]), self.age[i])
        })
    }

    /// Particle `i`'s lifetime (s), if alive.
    #[must_use]
    pub fn lifetime(&self, i: usize) -> Option<f32> {
        (i < self.len()).then(|| 1.0 / self.inv_life[i])
    }

    /// Kinetic energy per unit mass summed over the particles, `Σ ½|v|²` (J/kg).
    #[must_use]
    pub fn kinetic_energy(&self) -> f64 {
        (0..self.len())
            .map(|i| {
                let v = Vec3::new(self.vx[i], self.vy[i], self.vz[i]).as_dvec3();
                0.5 * v.length_squared()
            })
            .sum()
    }

    /// Writes each live particle as [`super::INSTANCE_FLOATS`] floats — position, diameter, linear RGBA, the
    /// emitter's size and colour interpolated by age over life — into `out`; returns how many floats.
    ///
    /// # Errors
    /// [`AnimError::LengthMismatch`] when `out` is shorter than `len() · INSTANCE_FLOATS`.
    pub fn write_instances(&self, out: &mut [f32]) -> Result<usize, AnimError> {
        let [s0, s1] = self.emitter.size;
        let [c0, c1] = self.emitter.color;
        crate::layout::write_records(out, self.len(), |i| {
            let t = (self.age[i] * self.inv_life[i]).clamp(0.0, 1.0);
            crate::layout::ParticleInstance {
                position: [self.x[i], self.y[i], self.z[i]],
                diameter: s0 + (s1 - s0) * t,
                color: core::array::from_fn(|k| c0[k] + (c1[k] - c0[k]) * t),
            }
        })
    }

    /// A copy of the struct-of-arrays state (x, y, z, vx, vy, vz, age), for tests that compare runs.
    #[must_use]
    pub fn state(&self) -> [&[f32]; 7] {
        [&self.x, &self.y, &self.z, &self.vx, &self.vy, &self.vz, &self.age]
    }
}
