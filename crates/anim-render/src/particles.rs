//! The particle pipelines: camera-facing sprites from one instance buffer (no vertex buffer: the corner
//! comes from the vertex index), in two styles. Made on the first frame that has particles, so that the
//! demos without any pay nothing for them on their first frame.

use crate::body::PARTICLE_FLOATS;
use crate::options::{DEPTH_FORMAT, RendererOptions};
use crate::pipelines::Pipelines;

/// How particles are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ParticleStyle {
    /// Soft discs blended over the scene, their opacity falling off to the rim, no depth written (smoke,
    /// sparks): drawn after everything opaque.
    #[default]
    Soft,
    /// Lit opaque spheres (their silhouette and normal on the sprite), depth written (the fluid's drops).
    Solid,
}

pub(crate) struct SpritePipelines {
    pub(crate) soft: wgpu::RenderPipeline,
    pub(crate) solid: wgpu::RenderPipeline,
}

impl SpritePipelines {
    pub(crate) fn new(device: &wgpu::Device, p: &Pipelines, options: RendererOptions) -> Self {
        let instance = wgpu::VertexBufferLayout {
            array_stride: (PARTICLE_FLOATS * 4) as u64,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4],
        };
        let make = |label: &str, fragment: &str, soft: bool| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&p.layout),
                vertex: wgpu::VertexState {
                    module: &p.shader,
                    entry_point: Some("vs_sprite"),
                    compilation_options: Default::default(),
                    buffers: &[Some(instance.clone())],
                },
                primitive: wgpu::PrimitiveState { cull_mode: None, ..Default::default() },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(!soft),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState { count: options.sample_count, ..Default::default() },
                fragment: Some(wgpu::FragmentState {
                    module: &p.shader,
                    entry_point: Some(fragment),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: options.color_format,
                        blend: soft.then_some(wgpu::BlendState::ALPHA_BLENDING),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        Self {
            soft: make("anim-render soft particles pipeline", "fs_sprite_soft", true),
            solid: make("anim-render solid particles pipeline", "fs_sprite_solid", false),
        }
    }
}
