//! # anim-core
//!
//! The mathematics of the lecture *Grafika Komputerowa — Podstawy animacji* (A. Denisiuk, PJATK), on [`glam`].
//!
//! - [`hermite`]: Hermite basis, Hermite and Bézier curves, the slide's ease-in (slides 4–5).
//! - [`follow`]: a camera easing towards a moving target, with and without speed regulation (slides 6–7).
//! - [`euler`]: yaw/pitch/roll in the lecture's convention `R = R_yaw·R_pitch·R_roll`, all 24 axis orders,
//!   the aviation convention, angle wrapping, gimbal lock (slides 10–12).
//! - [`quat`]: the quaternion algebra on non-unit quaternions, axis–angle, `q·v·q⁻¹` (slides 13–16).
//! - [`matrix`]: quaternion ↔ rotation matrix, `is_rotation`, the nearest rotation of any matrix (slides 9, 17).
//! - [`interp`]: lerp, nlerp, slerp (as on slide 18 and by the shortest arc), squad, angular speed (slide 18).
//! - [`track`]: keyframe tracks of positions and orientations.
//! - [`bvh`]: BioVision BVH motion capture, read, written and sampled (slide 1).
//! - [`skeleton`]: joint trees and forward kinematics (slides 2–3); [`ik`]: inverse kinematics, four
//!   solvers; [`limits`]: joint limits (hinge, cone, swing–twist), the skeleton's data.
//! - [`rigid`]: rigid bodies, their orientation integrated three ways (explicit Euler on the matrix,
//!   `q̇ = ½ωq` with and without renormalisation, the exponential map), the torque-free period.
//! - [`dynamics`]: forward and inverse dynamics of a planar chain of links (a pendulum, an arm; slide 3),
//!   and a motion eased as on slide 4 turned into torques and fed forward again.
//! - [`elastic`]: mass–spring cloth and jelly with three integrators (explicit and semi-implicit Euler,
//!   Verlet), pinned and dragged points, the ground.
//! - [`particles`]: particle systems (an emitter with forces: smoke, a fountain), a position-based
//!   fluid, a flock of boids; `f32` struct-of-arrays, seeded, `simd128` in wasm.
//! - [`sky`]: the outline's "other" row: a light animated by keyframes (a day's sun, its colour and
//!   intensity on slides 4–5's curves) and clouds as Perlin noise's fBm carried by the wind.
//! - [`stepping`]: the one stepping contract of the simulations: step parameters, the accumulator of
//!   `advance(elapsed)`, the divergence rule and its bound.
//! - [`layout`]: the records the simulations hand to the GPU (particle, surface vertex, pose), once.
//! - [`batch`]: `f32` slice versions of the hot paths, for what the GPU draws.
//!
//! Conventions: `f64` everywhere a student reads a number; quaternions are [`glam::DQuat`] (glam stores
//! `x, y, z, w`; the slides and the JS API write `w` first: use [`quat::from_wxyz`] / [`quat::to_wxyz`]);
//! angles in radians; matrices are column-major [`glam::DMat3`], printed and exchanged row-major.

#![warn(missing_docs)]
#![warn(clippy::must_use_candidate)]

pub mod batch;
mod bounds;
pub mod bvh;
pub mod convention;
pub mod dynamics;
pub mod elastic;
pub mod error;
pub mod euler;
pub mod follow;
pub mod hermite;
pub mod ik;
pub mod interp;
pub mod layout;
pub mod limits;
pub mod matrix;
pub mod particles;
pub mod quat;
pub mod retarget;
pub mod rigid;
pub mod skeleton;
pub mod skin;
pub mod sky;
pub mod sphere;
pub mod stepping;
pub mod track;

pub use error::{AnimError, ErrorParam};
pub use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};
