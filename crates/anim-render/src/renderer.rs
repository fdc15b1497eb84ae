//! The renderer: `new / resize / set_* / render(&TextureView)`.

use crate::camera::OrbitCamera;
use crate::mesh::{self, MeshVertex};
use bytemuck::{Pod, Zeroable};
use glam::Vec3;
use wgpu::util::DeviceExt;

/// Floats per body in [`Renderer::set_bodies`]: position x, y, z; scale; orientation quaternion w, x, y, z.
pub const BODY_FLOATS: usize = 8;

/// Linear RGB of the background.
const CLEAR_LINEAR: [f64; 3] = [0.010, 0.013, 0.020];

/// How the renderer's output is laid out; fixed for its lifetime (make a new renderer to change it).
#[derive(Clone, Copy, Debug)]
pub struct RendererOptions {
    /// Format of the views handed to [`Renderer::render`].
    pub color_format: wgpu::TextureFormat,
    /// MSAA samples: 1, or 4 where the adapter supports it for `color_format`
    /// (see [`RendererOptions::supported_sample_count`]).
    pub sample_count: u32,
}

impl RendererOptions {
    /// 4 when `adapter` can multisample `format` (and the depth format) 4×, else 1.
    pub fn supported_sample_count(adapter: &wgpu::Adapter, format: wgpu::TextureFormat) -> u32 {
        let color = adapter.get_texture_format_features(format).flags;
        let depth = adapter.get_texture_format_features(DEPTH_FORMAT).flags;
        if color.sample_count_supported(4) && depth.sample_count_supported(4) {
            4
        } else {
            1
        }
    }
}

const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Globals {
    view_proj: [[f32; 4]; 4],
    light_dir: [f32; 4],
    params: [f32; 4],
}

/// A GPU buffer that grows (doubling) and never shrinks, so steady-state frames allocate nothing.
struct GrowableBuffer {
    label: &'static str,
    usage: wgpu::BufferUsages,
    buffer: wgpu::Buffer,
    capacity: u64,
}

impl GrowableBuffer {
    fn new(
        device: &wgpu::Device,
        label: &'static str,
        usage: wgpu::BufferUsages,
        capacity: u64,
    ) -> Self {
        let usage = usage | wgpu::BufferUsages::COPY_DST;
        let capacity = capacity.max(16);
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: capacity,
            usage,
            mapped_at_creation: false,
        });
        Self {
            label,
            usage,
            buffer,
            capacity,
        }
    }

    fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, data: &[u8]) {
        let needed = (data.len() as u64).next_multiple_of(wgpu::COPY_BUFFER_ALIGNMENT);
        if needed > self.capacity {
            self.capacity = needed.next_power_of_two();
            self.buffer = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(self.label),
                size: self.capacity,
                usage: self.usage,
                mapped_at_creation: false,
            });
        }
        if !data.is_empty() {
            if data.len() % 4 == 0 {
                queue.write_buffer(&self.buffer, 0, data);
            } else {
                let mut padded = data.to_vec();
                padded.resize(needed as usize, 0);
                queue.write_buffer(&self.buffer, 0, &padded);
            }
        }
    }
}

struct Targets {
    width: u32,
    height: u32,
    depth: wgpu::TextureView,
    msaa: Option<wgpu::TextureView>,
}

/// Why [`Renderer::set_bodies`] refused its input; the renderer is left as it was.
#[derive(Clone, Debug, PartialEq)]
pub enum BodyDataError {
    /// The slice's length is not a multiple of [`BODY_FLOATS`].
    Length(usize),
    /// A value is NaN or infinite: body `body`, float `index` within it.
    NonFinite { body: usize, index: usize },
}

impl core::fmt::Display for BodyDataError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Length(n) => write!(
                f,
                "body data has {n} floats, not a multiple of {BODY_FLOATS}"
            ),
            Self::NonFinite { body, index } => {
                write!(f, "body {body}, float {index} is not a finite number")
            }
        }
    }
}

impl std::error::Error for BodyDataError {}

/// Draws the scene (ground grid, bodies with their axes) into views of one format.
pub struct Renderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    options: RendererOptions,
    camera: OrbitCamera,
    globals: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    mesh_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    airplane: (wgpu::Buffer, u32),
    axes: (wgpu::Buffer, u32),
    grid: (wgpu::Buffer, u32),
    bodies: GrowableBuffer,
    body_count: u32,
    targets: Targets,
}

impl Renderer {
    /// Builds pipelines and static geometry for views of `options.color_format`, initially `width × height`.
    ///
    /// Uses only what WebGL2 offers (downlevel limits, one uniform buffer, vertex-attribute instancing).
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        options: RendererOptions,
        width: u32,
        height: u32,
    ) -> Self {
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
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            }],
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
            attributes: &wgpu::vertex_attr_array![3 => Float32x4, 4 => Float32x4],
        };
        let pipeline =
            |label: &str, entry: &str, buffers: &[Option<wgpu::VertexBufferLayout>], topology| {
                device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                    label: Some(label),
                    layout: Some(&layout),
                    vertex: wgpu::VertexState {
                        module: &shader,
                        entry_point: Some(entry),
                        compilation_options: Default::default(),
                        buffers,
                    },
                    primitive: wgpu::PrimitiveState {
                        topology,
                        cull_mode: None,
                        ..Default::default()
                    },
                    depth_stencil: Some(wgpu::DepthStencilState {
                        format: DEPTH_FORMAT,
                        depth_write_enabled: Some(true),
                        depth_compare: Some(wgpu::CompareFunction::Less),
                        stencil: Default::default(),
                        bias: Default::default(),
                    }),
                    multisample: wgpu::MultisampleState {
                        count: options.sample_count,
                        ..Default::default()
                    },
                    fragment: Some(wgpu::FragmentState {
                        module: &shader,
                        entry_point: Some("fs_main"),
                        compilation_options: Default::default(),
                        targets: &[Some(wgpu::ColorTargetState {
                            format: options.color_format,
                            blend: None,
                            write_mask: wgpu::ColorWrites::ALL,
                        })],
                    }),
                    multiview_mask: None,
                    cache: None,
                })
            };
        let mesh_pipeline = pipeline(
            "anim-render mesh pipeline",
            "vs_mesh",
            &[Some(vertex_layout.clone()), Some(instance_layout)],
            wgpu::PrimitiveTopology::TriangleList,
        );
        let line_pipeline = pipeline(
            "anim-render line pipeline",
            "vs_line",
            &[Some(vertex_layout)],
            wgpu::PrimitiveTopology::LineList,
        );

        let upload = |label: &str, v: &[MeshVertex]| {
            let buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytemuck::cast_slice(v),
                usage: wgpu::BufferUsages::VERTEX,
            });
            (buffer, v.len() as u32)
        };
        let mut grid = mesh::grid_lines(-1.6, 6.0, 0.5);
        grid.extend(world_axes_lines(2.4));
        let airplane = upload("anim-render airplane mesh", &mesh::airplane_mesh());
        let axes = upload("anim-render body axes mesh", &mesh::axes_mesh(1.7));
        let grid = upload("anim-render grid lines", &grid);
        let bodies = GrowableBuffer::new(
            device,
            "anim-render body instances",
            wgpu::BufferUsages::VERTEX,
            64 * 32,
        );
        let targets = make_targets(device, options, width, height);
        Self {
            device: device.clone(),
            queue: queue.clone(),
            options,
            camera: OrbitCamera::default(),
            globals,
            bind_group,
            mesh_pipeline,
            line_pipeline,
            airplane,
            axes,
            grid,
            bodies,
            body_count: 0,
            targets,
        }
    }

    /// The options the renderer was made with.
    pub fn options(&self) -> RendererOptions {
        self.options
    }

    /// Size of the views [`render`](Self::render) expects. Zero sizes are stored as 1 (a hidden canvas).
    pub fn resize(&mut self, width: u32, height: u32) {
        let (w, h) = clamp_size(&self.device, width, height);
        if (w, h) != (self.targets.width, self.targets.height) {
            self.targets = make_targets(&self.device, self.options, w, h);
        }
    }

    /// The current size of the render targets.
    pub fn size(&self) -> (u32, u32) {
        (self.targets.width, self.targets.height)
    }

    /// The camera used by the next [`render`](Self::render).
    pub fn set_camera(&mut self, camera: OrbitCamera) {
        self.camera = camera;
    }

    /// The current camera.
    pub fn camera(&self) -> OrbitCamera {
        self.camera
    }

    /// Replaces all bodies. `data` holds [`BODY_FLOATS`] floats per body: position x, y, z; scale;
    /// orientation quaternion w, x, y, z (normalised on the GPU; a zero quaternion draws unrotated).
    /// Any number of bodies, 0 included.
    ///
    /// # Errors
    /// A length that is not a multiple of [`BODY_FLOATS`], or a non-finite value; nothing changes then.
    pub fn set_bodies(&mut self, data: &[f32]) -> Result<(), BodyDataError> {
        if data.len() % BODY_FLOATS != 0 {
            return Err(BodyDataError::Length(data.len()));
        }
        if let Some(i) = data.iter().position(|v| !v.is_finite()) {
            return Err(BodyDataError::NonFinite {
                body: i / BODY_FLOATS,
                index: i % BODY_FLOATS,
            });
        }
        self.bodies
            .write(&self.device, &self.queue, bytemuck::cast_slice(data));
        self.body_count = (data.len() / BODY_FLOATS) as u32;
        Ok(())
    }

    /// Draws one frame into `view`, which must have the renderer's format and its current size.
    pub fn render(&mut self, view: &wgpu::TextureView) {
        let (w, h) = (self.targets.width, self.targets.height);
        let srgb_target = self.options.color_format.is_srgb();
        let g = Globals {
            view_proj: self
                .camera
                .view_proj(w as f32 / h as f32)
                .to_cols_array_2d(),
            light_dir: Vec3::new(0.45, 0.8, 0.55)
                .normalize()
                .extend(0.0)
                .to_array(),
            params: [if srgb_target { 0.0 } else { 1.0 }, 0.0, 0.0, 0.0],
        };
        self.queue
            .write_buffer(&self.globals, 0, bytemuck::bytes_of(&g));
        let clear = CLEAR_LINEAR.map(|c| if srgb_target { c } else { srgb_encode(c) });
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("anim-render frame"),
            });
        {
            let (color_view, resolve) = match &self.targets.msaa {
                Some(msaa) => (msaa, Some(view)),
                None => (view, None),
            };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("anim-render scene pass"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: color_view,
                    depth_slice: None,
                    resolve_target: resolve,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color {
                            r: clear[0],
                            g: clear[1],
                            b: clear[2],
                            a: 1.0,
                        }),
                        // The multisampled buffer is only needed until it is resolved.
                        store: if resolve.is_some() {
                            wgpu::StoreOp::Discard
                        } else {
                            wgpu::StoreOp::Store
                        },
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.targets.depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.set_pipeline(&self.line_pipeline);
            pass.set_vertex_buffer(0, self.grid.0.slice(..));
            pass.draw(0..self.grid.1, 0..1);
            if self.body_count > 0 {
                pass.set_pipeline(&self.mesh_pipeline);
                pass.set_vertex_buffer(1, self.bodies.buffer.slice(..));
                for (buffer, count) in [&self.airplane, &self.axes] {
                    pass.set_vertex_buffer(0, buffer.slice(..));
                    pass.draw(0..*count, 0..self.body_count);
                }
            }
        }
        self.queue.submit([encoder.finish()]);
    }
}

/// The world axes as lines from the origin, x red, y green, z blue.
fn world_axes_lines(len: f32) -> Vec<MeshVertex> {
    use crate::mesh::palette::*;
    [(Vec3::X, X_AXIS), (Vec3::Y, Y_AXIS), (Vec3::Z, Z_AXIS)]
        .into_iter()
        .flat_map(|(d, color)| {
            [Vec3::ZERO, d * len].map(|p| MeshVertex {
                position: p.to_array(),
                normal: [0.0; 3],
                color,
            })
        })
        .collect()
}

fn clamp_size(device: &wgpu::Device, width: u32, height: u32) -> (u32, u32) {
    let max = device.limits().max_texture_dimension_2d;
    (width.clamp(1, max), height.clamp(1, max))
}

fn make_targets(
    device: &wgpu::Device,
    options: RendererOptions,
    width: u32,
    height: u32,
) -> Targets {
    let (width, height) = clamp_size(device, width, height);
    let size = wgpu::Extent3d {
        width,
        height,
        depth_or_array_layers: 1,
    };
    let texture = |label: &str, format| {
        device
            .create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: 1,
                sample_count: options.sample_count,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                view_formats: &[],
            })
            .create_view(&Default::default())
    };
    let depth = texture("anim-render depth", DEPTH_FORMAT);
    let msaa = (options.sample_count > 1)
        .then(|| texture("anim-render msaa colour", options.color_format));
    Targets {
        width,
        height,
        depth,
        msaa,
    }
}

fn srgb_encode(c: f64) -> f64 {
    if c <= 0.0031308 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}
