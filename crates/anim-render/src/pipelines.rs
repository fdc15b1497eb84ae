//! The scene's shader, its one uniform buffer and the three pipelines that use them: lit meshes, the
//! same translucent (blended, no depth writes), and unlit lines.

use crate::body::{BODY_FLOATS, LINE_VERTEX_FLOATS};
use crate::mesh::MeshVertex;
use crate::options::{DEPTH_FORMAT, RendererOptions};
use bytemuck::{Pod, Zeroable};

/// The uniform buffer's contents, as `scene.wgsl` declares `Globals`.
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
pub(crate) struct Globals {
    pub(crate) view_proj: [[f32; 4]; 4],
    pub(crate) light_dir: [f32; 4],
    pub(crate) key: [f32; 4],
    pub(crate) ambient: [f32; 4],
    pub(crate) params: [f32; 4],
    pub(crate) right: [f32; 4],
    pub(crate) up: [f32; 4],
}

pub(crate) struct Pipelines {
    pub(crate) globals: wgpu::Buffer,
    pub(crate) bind_group: wgpu::BindGroup,
    pub(crate) mesh: wgpu::RenderPipeline,
    pub(crate) translucent: wgpu::RenderPipeline,
    pub(crate) line: wgpu::RenderPipeline,
    /// Kept for the particle pipelines, made on the first frame that has particles.
    pub(crate) shader: wgpu::ShaderModule,
    pub(crate) layout: wgpu::PipelineLayout,
}

impl Pipelines {
    /// Everything for views of `options.color_format` with `options.sample_count` samples, using only what
    /// WebGL2 offers (one uniform buffer, vertex-attribute instancing: a [`crate::Body`] is four `vec4`s).
    pub(crate) fn new(device: &wgpu::Device, options: RendererOptions) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("anim-render scene shader"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shaders/scene.wgsl").into()),
        });
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("anim-render globals"),
            size: size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("anim-render globals layout"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(size_of::<Globals>() as u64),
                },
                count: None,
            }],
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("anim-render globals bind group"),
            layout: &bgl,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: globals.as_entire_binding() }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("anim-render pipeline layout"),
            bind_group_layouts: &[Some(&bgl)],
            immediate_size: 0,
        });
        let vertex_layout = wgpu::VertexBufferLayout {
            array_stride: size_of::<MeshVertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x3],
        };
        let instance_layout = wgpu::VertexBufferLayout {
            array_stride: (BODY_FLOATS * 4) as u64,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &wgpu::vertex_attr_array![3 => Float32x4, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4],
        };
        let line_layout = wgpu::VertexBufferLayout {
            array_stride: (LINE_VERTEX_FLOATS * 4) as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3],
        };
        let pipeline =
            |label: &str, entry: &str, buffers: &[Option<wgpu::VertexBufferLayout>], topology, translucent: bool| {
                device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                    label: Some(label),
                    layout: Some(&layout),
                    vertex: wgpu::VertexState {
                        module: &shader,
                        entry_point: Some(entry),
                        compilation_options: Default::default(),
                        buffers,
                    },
                    primitive: wgpu::PrimitiveState { topology, cull_mode: None, ..Default::default() },
                    depth_stencil: Some(wgpu::DepthStencilState {
                        format: DEPTH_FORMAT,
                        // Translucent surfaces test against the opaque ones but do not hide each other.
                        depth_write_enabled: Some(!translucent),
                        depth_compare: Some(wgpu::CompareFunction::Less),
                        stencil: Default::default(),
                        bias: Default::default(),
                    }),
                    multisample: wgpu::MultisampleState { count: options.sample_count, ..Default::default() },
                    fragment: Some(wgpu::FragmentState {
                        module: &shader,
                        entry_point: Some("fs_main"),
                        compilation_options: Default::default(),
                        targets: &[Some(wgpu::ColorTargetState {
                            format: options.color_format,
                            blend: translucent.then_some(wgpu::BlendState::ALPHA_BLENDING),
                            write_mask: wgpu::ColorWrites::ALL,
                        })],
                    }),
                    multiview_mask: None,
                    cache: None,
                })
            };
        let mesh_buffers = [Some(vertex_layout.clone()), Some(instance_layout)];
        let tri = wgpu::PrimitiveTopology::TriangleList;
        let mesh = pipeline("anim-render mesh pipeline", "vs_mesh", &mesh_buffers, tri, false);
        let translucent = pipeline("anim-render translucent pipeline", "vs_mesh", &mesh_buffers, tri, true);
        let lines_topology = wgpu::PrimitiveTopology::LineList;
        let line = pipeline("anim-render line pipeline", "vs_line", &[Some(line_layout)], lines_topology, false);

        Self { globals, bind_group, mesh, translucent, line, shader, layout }
    }
}
