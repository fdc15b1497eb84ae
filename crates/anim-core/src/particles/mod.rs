//! Particle systems (slide 2: "systemy cząsteczek" — smoke, fluid, crowd), in `f32` struct-of-arrays
//! storage for what the GPU draws, each run reproducible from its seed ([`Rng`]).
//!
//! - [`ParticleSystem`] ([`emitter`]): an emitter and forces — gravity, buoyancy, drag towards a gusting,
//!   swirling wind, attractors — and a ground with restitution; the presets [`smoke`] and [`fountain`].
//!   Its update is the hot loop: `simd128` in wasm, the same numbers as the portable loop bit for bit.
//! - [`Fluid`] ([`fluid`]): a position-based fluid in a 2D box (double density relaxation), a dam break.
//! - [`Flock`] ([`crowd`]): boids — separation, alignment, cohesion, obstacle avoidance — each oriented
//!   along its velocity by a quaternion.
//!
//! All three advance in fixed steps, and each `advance(elapsed)` is [`crate::stepping::advance`] over wall
//! time, at most [`MAX_STEPS_PER_ADVANCE`] steps a call.

/// The step of the emitter and the fluid unless given (s): 120 Hz, two steps a 60 Hz frame.
pub const DEFAULT_DT: f64 = 1.0 / 120.0;

/// The most fixed steps one `advance` of a particle system takes: a frame of a 30 Hz page at 120 Hz
/// steps; a slow frame falls behind rather than freezing the page (a stalled tab does not catch up).
pub const MAX_STEPS_PER_ADVANCE: usize = 4;

/// The stepping contract ([`crate::stepping::FixedStep`]) of a particle system with fields `dt: f32` and
/// `accumulator: Accumulator` and a `step(&mut self)`, and its `advance(elapsed)`.
macro_rules! fixed_step {
    ($t:ty, $method:literal) => {
        impl crate::stepping::FixedStep for $t {
            fn method(&self) -> &'static str {
                $method
            }
            fn step_params(&self) -> crate::stepping::StepParams {
                crate::stepping::StepParams {
                    dt: f64::from(self.dt),
                    substeps: 1,
                    max_steps_per_advance: super::MAX_STEPS_PER_ADVANCE,
                }
            }
            fn accumulator(&mut self) -> &mut crate::stepping::Accumulator {
                &mut self.accumulator
            }
            fn step_once(&mut self) -> crate::stepping::Stepped {
                // A particle that leaves the bounds is removed (and counted) by the step: the system as a
                // whole never diverges.
                self.step();
                crate::stepping::Stepped::Ok
            }
        }

        impl $t {
            /// Runs the fixed steps that `elapsed` seconds of wall time owe ([`crate::stepping::advance`]:
            /// a frame of 16.7 ms at `dt` = 1/120 s takes two steps, the remainder waits for the next
            /// frame), at most [`super::MAX_STEPS_PER_ADVANCE`]; returns how many it took. Time beyond that
            /// is dropped, not owed.
            ///
            /// # Errors
            /// `elapsed` negative or not finite.
            pub fn advance(&mut self, elapsed: f64) -> Result<usize, crate::AnimError> {
                Ok(crate::stepping::advance(self, elapsed)?.steps)
            }
        }
    };
}

pub mod crowd;
pub mod emitter;
pub mod fluid;
mod grid;
mod kernel;
mod rng;

pub use crowd::{Flock, FlockParams, orientation_along};
pub use emitter::{Attractor, Emitter, Forces, Ground, ParticleSystem};
pub use fluid::{Fluid, FluidParams};
pub use kernel::MAX_ATTRACTORS;
pub use rng::Rng;

use crate::AnimError;
use glam::Vec3;

/// [`crate::bounds::out_of_range`] of an `f32` value (the three systems' checks).
fn out_of_range(name: &'static str, value: f32, range: &'static str) -> AnimError {
    crate::bounds::out_of_range(name, f64::from(value), range)
}

/// `Ok` when `lo ≤ v ≤ hi` (and `v` is not NaN), else [`out_of_range`].
fn within(name: &'static str, v: f32, lo: f32, hi: f32, range: &'static str) -> Result<(), AnimError> {
    if v >= lo && v <= hi { Ok(()) } else { Err(out_of_range(name, v, range)) }
}

crate::bounds::count_bound!(
    /// The most particles an emitter's system may hold.
    MAX_PARTICLES,
    PARTICLES_RANGE = 1000000
);
/// The largest coordinate (m) a particle may reach; beyond it (or not finite) it is removed and counted.
pub const MAX_COORDINATE: f32 = 1e6;
/// [`MAX_COORDINATE`] as the range an error quotes (a test checks the two agree).
pub const COORDINATE_RANGE: &str = "[-1e6, 1e6]";

/// `Ok` when every component of `v` is within ±[`MAX_COORDINATE`] (the particle systems' one vector check).
fn finite_vec(name: &'static str, v: Vec3) -> Result<(), AnimError> {
    crate::bounds::finite_vector(name, v.to_array().map(f64::from), f64::from(MAX_COORDINATE), COORDINATE_RANGE)
}
/// Floats per drawn particle: [`crate::layout::ParticleInstance`]'s.
pub const INSTANCE_FLOATS: usize = crate::layout::PARTICLE_FLOATS;

/// The smoke's opacity at birth for `count` particles: `min(0.3, 0.05 · √(10⁴ / count))`. Dense smoke of
/// many overlapping particles must be thinner per particle to look as dense: the opacity a ray collects
/// grows with the particles it crosses, here taken as falling with the square root of their density
/// (0.05 at 10,000, the preset's look; capped at 0.3 for a few hundred, where single puffs show). A count of
/// 0 gives the cap.
#[must_use]
pub fn smoke_opacity(count: usize) -> f32 {
    if count == 0 {
        return 0.3;
    }
    (0.05 * (10_000.0 / count as f32).sqrt()).min(0.3)
}

/// Smoke: born slowly on a small disc, rising by a buoyancy that fades as it cools, carried by a gusting
/// wind along +x and spread by swirls, growing and fading out over 3–5 s. `rate` particles a second.
#[must_use]
pub fn smoke(rate: f32) -> (Emitter, Forces, Option<Ground>) {
    let emitter = Emitter {
        rate,
        lifetime: [3.0, 5.0],
        origin: Vec3::ZERO,
        radius: 0.12,
        direction: Vec3::Y,
        cone: 0.25,
        speed: [0.2, 0.5],
        size: [0.05, 0.5],
        color: [[0.55, 0.55, 0.6, 0.05], [0.8, 0.8, 0.86, 0.0]],
    };
    let forces = Forces {
        gravity: Vec3::ZERO,
        buoyancy: 1.2,
        drag: 1.2,
        wind: Vec3::new(0.5, 0.0, 0.0),
        gust: 0.6,
        turbulence: 0.55,
        swirl: 0.4,
        attractors: [None; MAX_ATTRACTORS],
    };
    (emitter, forces, Some(Ground { height: 0.0, restitution: 0.0, friction: 0.5 }))
}

/// A fountain of sparks: thrown up at 4–5 m/s within 12°, falling under gravity, bouncing on the ground
/// with restitution 0.5, cooling from white-yellow to dark red over 2.5–3.5 s. `rate` particles a second.
#[must_use]
pub fn fountain(rate: f32) -> (Emitter, Forces, Option<Ground>) {
    let emitter = Emitter {
        rate,
        lifetime: [2.5, 3.5],
        origin: Vec3::new(0.0, 0.05, 0.0),
        radius: 0.03,
        direction: Vec3::Y,
        cone: 0.21,
        speed: [4.0, 5.0],
        size: [0.035, 0.015],
        color: [[1.0, 0.85, 0.45, 1.0], [0.6, 0.08, 0.02, 0.6]],
    };
    let forces = Forces {
        gravity: Vec3::new(0.0, -9.81, 0.0),
        buoyancy: 0.0,
        drag: 0.05,
        wind: Vec3::ZERO,
        gust: 0.0,
        turbulence: 0.0,
        swirl: 1.0,
        attractors: [None; MAX_ATTRACTORS],
    };
    (emitter, forces, Some(Ground { height: 0.0, restitution: 0.5, friction: 0.02 }))
}
