//! anim-core's integration tests, as one test binary: one link natively, and one wasm module (so one
//! browser session) under `wasm-pack test`, instead of one of each for every file. Each file is a module;
//! `common` has what they share.

mod common;
common::browser!();

mod against_nalgebra;
mod batch;
mod bvh;
mod convention;
mod demo_math;
mod dynamics;
mod elastic;
mod extremes;
mod follow_track;
mod interp;
mod kinematics;
mod lecture;
mod particles;
mod preconditions;
mod properties;
mod retarget;
mod rigid;
mod sample_clip;
mod skin;
mod sky;
mod sphere;
mod vectors;
