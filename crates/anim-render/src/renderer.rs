//! The renderer: `new / resize / set_* / render(&TextureView)`.

use crate::camera::OrbitCamera;
use crate::mesh::{self, MeshVertex};
use bytemuck::{Pod, Zeroable};
use glam::Vec3;
use wgpu::util::DeviceExt;

/// Floats per body in [`Renderer::set_bodies`]:
///
/// | floats | meaning |
/// |---|---|
/// | 0–2 | position x, y, z |
/// | 3 | scale |
/// | 4–7 | orientation quaternion w, x, y, z (normalised on the GPU; zero draws unrotated) |
/// | 8–10 | tint colour, linear RGB |
/// | 11 | tint amount: 0 keeps the mesh's own colours, 1 paints it flat in the tint |
/// | 12 | kind: one of the `KIND_*` constants |
/// | 13 | opacity: 1 opaque; below 1 drawn translucent after everything opaque (ghosts, the unit sphere) |
/// | 14 | body-axes length in units of the scale (0: no axes) |
/// | 15 | "up" arrow length in units of the scale (0: no arrow) |
pub const BODY_FLOATS: usize = 16;

/// The airplane: nose +z, top +y, left wing +x.
pub const KIND_AIRPLANE: u32 = 0;
/// The spaceship-like camera: lens +z, fin on top +y.
pub const KIND_CAMERA: u32 = 1;
/// A gimbal ring of radius 1 about its local z axis.
pub const KIND_RING: u32 = 2;
/// A sphere of radius 1 (points, the unit sphere).
pub const KIND_SPHERE: u32 = 3;
/// An arrow of length 1 along local +y (a vector, the "up" direction).
pub const KIND_ARROW: u32 = 4;
const KINDS: usize = 5;
/// Mesh index of the body axes and of the up arrow (after the kinds).
const MESH_AXES: usize = KINDS;

/// Floats per line vertex in [`Renderer::set_lines`]: position x, y, z; colour, linear RGB.
pub const LINE_VERTEX_FLOATS: usize = 6;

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
        if color.sample_count_supported(4) && depth.sample_count_supported(4) { 4 } else { 1 }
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
    fn new(device: &wgpu::Device, label: &'static str, usage: wgpu::BufferUsages, capacity: u64) -> Self {
        let usage = usage | wgpu::BufferUsages::COPY_DST;
        let capacity = capacity.max(16);
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: capacity,
            usage,
            mapped_at_creation: false,
        });
        Self { label, usage, buffer, capacity }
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

/// Why [`Renderer::set_bodies`] or [`Renderer::set_lines`] refused its input; the renderer is left as it was.
#[derive(Clone, Debug, PartialEq)]
pub enum BodyDataError {
    /// The slice's length is not a multiple of the record size.
    Length { floats: usize, record: usize },
    /// A value is NaN or infinite: record `record`, float `index` within it.
    NonFinite { record: usize, index: usize },
    /// A body's kind is not one of the `KIND_*` constants.
    Kind { record: usize, kind: f32 },
}

impl core::fmt::Display for BodyDataError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Length { floats, record } => write!(f, "{floats} floats is not a multiple of {record}"),
            Self::NonFinite { record, index } => write!(f, "item {record}, float {index} is not a finite number"),
            Self::Kind { record, kind } => write!(f, "body {record} has kind {kind}, not one of 0–{}", KINDS - 1),
        }
    }
}

fn check_records(data: &[f32], record: usize) -> Result<(), BodyDataError> {
    if data.len() % record != 0 {
        return Err(BodyDataError::Length { floats: data.len(), record });
    }
    if let Some(i) = data.iter().position(|v| !v.is_finite()) {
        return Err(BodyDataError::NonFinite { record: i / record, index: i % record });
    }
    Ok(())
}

/// One instanced draw: a mesh and a run of instances in the instance buffer.
#[derive(Clone, Copy, Debug)]
struct Draw {
    mesh: usize,
    first: u32,
    count: u32,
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
    translucent_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    /// Indexed by kind, then the body axes and the up arrow.
    meshes: Vec<(wgpu::Buffer, u32)>,
    grid: (wgpu::Buffer, u32),
    show_grid: bool,
    instances: GrowableBuffer,
    /// Reused between frames: the instance data grouped by mesh and pass, and its draws.
    staging: Vec<f32>,
    opaque: Vec<Draw>,
    translucent: Vec<Draw>,
    lines: GrowableBuffer,
    line_vertices: u32,
    targets: Targets,
}

impl Renderer {
    /// Builds pipelines and static geometry for views of `options.color_format`, initially `width × height`.
    ///
    /// Uses only what WebGL2 offers (downlevel limits, one uniform buffer, vertex-attribute instancing).
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue, options: RendererOptions, width: u32, height: u32) -> Self {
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
        let mesh_pipeline = pipeline("anim-render mesh pipeline", "vs_mesh", &mesh_buffers, tri, false);
        let translucent_pipeline = pipeline("anim-render translucent pipeline", "vs_mesh", &mesh_buffers, tri, true);
        let lines_topology = wgpu::PrimitiveTopology::LineList;
        let line_pipeline =
            pipeline("anim-render line pipeline", "vs_line", &[Some(line_layout)], lines_topology, false);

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
        let grid: Vec<f32> = grid.iter().flat_map(|v| v.position.into_iter().chain(v.color)).collect();
        let grid_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("anim-render grid lines"),
            contents: bytemuck::cast_slice(&grid),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let meshes = vec![
            upload("anim-render airplane mesh", &mesh::airplane_mesh()),
            upload("anim-render camera mesh", &mesh::camera_mesh()),
            upload("anim-render ring mesh", &mesh::ring_mesh(0.025)),
            upload("anim-render sphere mesh", &mesh::sphere_mesh(24, 48)),
            upload("anim-render arrow mesh", &mesh::up_arrow_mesh()),
            upload("anim-render body axes mesh", &mesh::axes_mesh(1.0)),
        ];
        let instances = GrowableBuffer::new(device, "anim-render instances", wgpu::BufferUsages::VERTEX, 64 * 64);
        let lines = GrowableBuffer::new(device, "anim-render lines", wgpu::BufferUsages::VERTEX, 1024);
        let targets = make_targets(device, options, width, height);
        Self {
            device: device.clone(),
            queue: queue.clone(),
            options,
            camera: OrbitCamera::default(),
            globals,
            bind_group,
            mesh_pipeline,
            translucent_pipeline,
            line_pipeline,
            meshes,
            grid: (grid_buffer, (grid.len() / LINE_VERTEX_FLOATS) as u32),
            show_grid: true,
            instances,
            staging: Vec::new(),
            opaque: Vec::new(),
            translucent: Vec::new(),
            lines,
            line_vertices: 0,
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

    /// Replaces all bodies: [`BODY_FLOATS`] floats each (see there). Any number of bodies, 0 included.
    ///
    /// # Errors
    /// A length that is not a multiple of [`BODY_FLOATS`], a non-finite value or an unknown kind; nothing
    /// changes then.
    pub fn set_bodies(&mut self, data: &[f32]) -> Result<(), BodyDataError> {
        check_records(data, BODY_FLOATS)?;
        for (i, b) in data.chunks_exact(BODY_FLOATS).enumerate() {
            if b[12] < 0.0 || b[12] >= KINDS as f32 || b[12].fract() != 0.0 {
                return Err(BodyDataError::Kind { record: i, kind: b[12] });
            }
        }
        self.staging.clear();
        self.opaque.clear();
        self.translucent.clear();
        // Group by (pass, mesh): one instanced draw each. Axes and up arrows are extra instances of their
        // meshes, scaled, in the mesh's own colours.
        for translucent in [false, true] {
            for mesh in 0..KINDS + 2 {
                let first = (self.staging.len() / BODY_FLOATS) as u32;
                for b in data.chunks_exact(BODY_FLOATS) {
                    if (b[13] < 0.999) != translucent {
                        continue;
                    }
                    let extra = match mesh {
                        m if m < KINDS => (b[12] as usize == m).then_some(1.0),
                        m if m == MESH_AXES => (b[14] > 0.0).then_some(b[14]),
                        _ => (b[15] > 0.0).then_some(b[15]),
                    };
                    let Some(factor) = extra else { continue };
                    let start = self.staging.len();
                    self.staging.extend_from_slice(b);
                    if mesh >= KINDS {
                        self.staging[start + 3] *= factor;
                        self.staging[start + 11] = 0.0;
                    }
                }
                let count = (self.staging.len() / BODY_FLOATS) as u32 - first;
                if count > 0 {
                    // The up arrow is drawn with the arrow mesh.
                    let draw = Draw { mesh: if mesh == KINDS + 1 { KIND_ARROW as usize } else { mesh }, first, count };
                    if translucent { self.translucent.push(draw) } else { self.opaque.push(draw) }
                }
            }
        }
        self.instances.write(&self.device, &self.queue, bytemuck::cast_slice(&self.staging));
        Ok(())
    }

    /// Replaces the world-space lines (trails, paths, arcs, chords): a line list, [`LINE_VERTEX_FLOATS`]
    /// floats per vertex, two vertices per segment.
    ///
    /// # Errors
    /// A length that is not a multiple of two vertices, or a non-finite value; nothing changes then.
    pub fn set_lines(&mut self, data: &[f32]) -> Result<(), BodyDataError> {
        check_records(data, 2 * LINE_VERTEX_FLOATS)?;
        self.lines.write(&self.device, &self.queue, bytemuck::cast_slice(data));
        self.line_vertices = (data.len() / LINE_VERTEX_FLOATS) as u32;
        Ok(())
    }

    /// Shows or hides the ground grid and the world axes.
    pub fn set_show_grid(&mut self, show: bool) {
        self.show_grid = show;
    }

    /// Draws one frame into `view`, which must have the renderer's format and its current size.
    pub fn render(&mut self, view: &wgpu::TextureView) {
        let (w, h) = (self.targets.width, self.targets.height);
        let srgb_target = self.options.color_format.is_srgb();
        let g = Globals {
            view_proj: self.camera.view_proj(w as f32 / h as f32).to_cols_array_2d(),
            light_dir: Vec3::new(0.45, 0.8, 0.55).normalize().extend(0.0).to_array(),
            params: [if srgb_target { 0.0 } else { 1.0 }, 0.0, 0.0, 0.0],
        };
        self.queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&g));
        let clear = CLEAR_LINEAR.map(|c| if srgb_target { c } else { srgb_encode(c) });
        let mut encoder =
            self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("anim-render frame") });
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
                        load: wgpu::LoadOp::Clear(wgpu::Color { r: clear[0], g: clear[1], b: clear[2], a: 1.0 }),
                        // The multisampled buffer is only needed until it is resolved.
                        store: if resolve.is_some() { wgpu::StoreOp::Discard } else { wgpu::StoreOp::Store },
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.targets.depth,
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.set_pipeline(&self.line_pipeline);
            if self.show_grid {
                pass.set_vertex_buffer(0, self.grid.0.slice(..));
                pass.draw(0..self.grid.1, 0..1);
            }
            if self.line_vertices > 0 {
                pass.set_vertex_buffer(0, self.lines.buffer.slice(..));
                pass.draw(0..self.line_vertices, 0..1);
            }
            for (pipeline, draws) in
                [(&self.mesh_pipeline, &self.opaque), (&self.translucent_pipeline, &self.translucent)]
            {
                if draws.is_empty() {
                    continue;
                }
                pass.set_pipeline(pipeline);
                pass.set_vertex_buffer(1, self.instances.buffer.slice(..));
                for d in draws.iter() {
                    let (buffer, count) = &self.meshes[d.mesh];
                    pass.set_vertex_buffer(0, buffer.slice(..));
                    pass.draw(0..*count, d.first..d.first + d.count);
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
            [Vec3::ZERO, d * len].map(|p| MeshVertex { position: p.to_array(), normal: [0.0; 3], color })
        })
        .collect()
}

fn clamp_size(device: &wgpu::Device, width: u32, height: u32) -> (u32, u32) {
    let max = device.limits().max_texture_dimension_2d;
    (width.clamp(1, max), height.clamp(1, max))
}

fn make_targets(device: &wgpu::Device, options: RendererOptions, width: u32, height: u32) -> Targets {
    let (width, height) = clamp_size(device, width, height);
    let size = wgpu::Extent3d { width, height, depth_or_array_layers: 1 };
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
    let msaa = (options.sample_count > 1).then(|| texture("anim-render msaa colour", options.color_format));
    Targets { width, height, depth, msaa }
}

fn srgb_encode(c: f64) -> f64 {
    if c <= 0.0031308 { 12.92 * c } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 }
}
