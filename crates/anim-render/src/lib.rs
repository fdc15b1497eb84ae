//! # anim-render
//!
//! The wgpu renderer of the Animation Basics Playground. A [`Renderer`] is built on a device and queue it is
//! given, and draws into a [`wgpu::TextureView`] it is handed ([`Renderer::render`]): it never owns a surface,
//! so the same scene renders offscreen in `cargo test` and on a page's canvas (WebGPU or WebGL2).
//!
//! The frame's data crosses in one call per kind as flat `f32` slices with a documented layout
//! ([`Renderer::set_bodies`], [`Renderer::set_lines`], [`Renderer::set_surface`], [`Renderer::set_particles`],
//! [`Renderer::set_lighting`], [`Renderer::set_camera`]); buffers only grow, so nothing is allocated per frame
//! once running.
//!
//! Coordinates are the lecture's: right-handed, y up; a body's nose points along its +z, its top along +y
//! and its left wing along +x, so that positive yaw (about y) steers left, positive pitch (about x) dips the
//! nose and positive roll (about z) dips the right wing, as in the caption of Figure XII.1 (slide 10).

pub mod body;
mod buffer;
mod camera;
mod draws;
mod mesh;
mod options;
mod particles;
mod pipelines;
mod renderer;
mod targets;

pub use anim_core::layout::{Lighting, POSE_FLOATS, ParticleInstance, Pose, SurfaceVertex};
pub use body::{
    BODY_FLOATS, Body, Kind, LIGHTING_FLOATS, LINE_VERTEX_FLOATS, PARTICLE_FLOATS, SURFACE_VERTEX_FLOATS,
    SceneDataError,
};
pub use camera::OrbitCamera;
pub use mesh::{
    MeshVertex, airplane_mesh, axes_mesh, bone_mesh, brick_mesh, camera_mesh, grid_lines, palette, ring_mesh,
    sphere_mesh, up_arrow_mesh,
};
pub use options::RendererOptions;
pub use particles::ParticleStyle;
pub use renderer::{DEFAULT_LIGHTING, Renderer};
