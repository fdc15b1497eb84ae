//! The renderer: `new / resize / set_* / render(&TextureView)`. The record it draws is in [`crate::body`], its grouping into draws in `draws`,
//! its pipelines in `pipelines`, its buffers in `buffer`, its render targets in `targets`.

use crate::body::{self, Body, Kind, LINE_VERTEX_FLOATS, PARTICLE_FLOATS, SURFACE_VERTEX_FLOATS, SceneDataError};
use crate::buffer::GrowableBuffer;
use crate::camera::OrbitCamera;
use crate::draws::{DrawList, Mesh};
use crate::mesh::{self, MeshVertex};
use crate::options::RendererOptions;
use crate::particles::{ParticleStyle, SpritePipelines};
use crate::pipelines::{Globals, Pipelines};
use crate::targets::{self, Targets};
use anim_core::layout::Lighting;
use glam::Vec3;
use wgpu::util::DeviceExt;

/// Mesh index of the body axes (after the kinds' meshes, which are in [`Kind::ALL`]'s order).
const MESH_AXES: usize = Kind::ALL.len();

/// The lighting of every demo but the sky: a white key light from above right and in front, white
/// ambient, a near-black background (linear RGB).
pub const DEFAULT_LIGHTING: Lighting =
    Lighting { direction: [0.45, 0.8, 0.55], key: [1.0; 3], ambient: [1.0; 3], background: [0.010, 0.013, 0.020] };

/// Draws the scene (ground grid, bodies with their axes) into views of one format.
pub struct Renderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    options: RendererOptions,
    camera: OrbitCamera,
    pipelines: Pipelines,
    /// Indexed by kind, then the body axes.
    meshes: Vec<(wgpu::Buffer, u32)>,
    grid: (wgpu::Buffer, u32),
    show_grid: bool,
    instances: GrowableBuffer,
    /// Reused between frames: the instances grouped by pass and mesh, and their draws.
    draws: DrawList,
    lines: GrowableBuffer,
    line_vertices: u32,
    /// The surface (a cloth, a soft body): world-space triangles rewritten each frame, drawn lit with one
    /// identity instance.
    surface: GrowableBuffer,
    surface_vertices: u32,
    identity_instance: wgpu::Buffer,
    /// Particles (camera-facing sprites), their style, and their pipelines once a frame has had any.
    particles: GrowableBuffer,
    particle_count: u32,
    particle_style: ParticleStyle,
    sprites: Option<SpritePipelines>,
    lighting: Lighting,
    targets: Targets,
}

impl Renderer {
    /// Builds pipelines and static geometry for views of `options.color_format`, initially `width × height`.
    ///
    /// Uses only what WebGL2 offers (downlevel limits, one uniform buffer, vertex-attribute instancing).
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue, options: RendererOptions, width: u32, height: u32) -> Self {
        let pipelines = Pipelines::new(device, options);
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
            upload("anim-render bone mesh", &mesh::bone_mesh()),
            upload("anim-render brick mesh", &mesh::brick_mesh()),
            upload("anim-render body axes mesh", &mesh::axes_mesh(1.0)),
        ];
        let instances = GrowableBuffer::new(device, "anim-render instances", wgpu::BufferUsages::VERTEX, 64 * 64);
        let lines = GrowableBuffer::new(device, "anim-render lines", wgpu::BufferUsages::VERTEX, 1024);
        let surface = GrowableBuffer::new(device, "anim-render surface", wgpu::BufferUsages::VERTEX, 1024);
        let identity_instance = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("anim-render surface instance"),
            contents: bytemuck::bytes_of(&Body::new(Kind::Sphere)),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let targets = targets::make_targets(device, options, width, height);
        Self {
            device: device.clone(),
            queue: queue.clone(),
            options,
            camera: OrbitCamera::default(),
            pipelines,
            meshes,
            grid: (grid_buffer, (grid.len() / LINE_VERTEX_FLOATS) as u32),
            show_grid: true,
            instances,
            draws: DrawList::default(),
            lines,
            line_vertices: 0,
            surface,
            surface_vertices: 0,
            identity_instance,
            particles: GrowableBuffer::new(device, "anim-render particles", wgpu::BufferUsages::VERTEX, 1024),
            particle_count: 0,
            particle_style: ParticleStyle::Soft,
            sprites: None,
            lighting: DEFAULT_LIGHTING,
            targets,
        }
    }

    /// The options the renderer was made with.
    pub fn options(&self) -> RendererOptions {
        self.options
    }

    /// Size of the views [`render`](Self::render) expects. Zero sizes are stored as 1 (a hidden canvas).
    pub fn resize(&mut self, width: u32, height: u32) {
        let (w, h) = targets::clamp_size(&self.device, width, height);
        if (w, h) != (self.targets.width, self.targets.height) {
            self.targets = targets::make_targets(&self.device, self.options, w, h);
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

    /// Replaces all bodies: [`Body`] records, [`crate::BODY_FLOATS`] floats each, as a flat slice (what
    /// crosses the JS boundary). Any number of bodies, 0 included.
    ///
    /// # Errors
    /// A length that is not a multiple of [`crate::BODY_FLOATS`], a non-finite value or an unknown kind
    /// ([`SceneDataError`]); nothing changes then.
    pub fn set_bodies(&mut self, data: &[f32]) -> Result<(), SceneDataError> {
        let bodies = body::bodies_from_floats(data)?;
        self.set_body_records(bodies);
        Ok(())
    }

    /// Replaces all bodies with `bodies` (already typed, so nothing to check).
    pub fn set_body_records(&mut self, bodies: &[Body]) {
        self.draws.rebuild(bodies);
        self.instances.write(&self.device, &self.queue, bytemuck::cast_slice(&self.draws.instances));
    }

    /// Replaces the world-space lines (trails, paths, arcs, chords): a line list, [`LINE_VERTEX_FLOATS`]
    /// floats per vertex, two vertices per segment.
    ///
    /// # Errors
    /// A length that is not a multiple of two vertices, or a non-finite value; nothing changes then.
    pub fn set_lines(&mut self, data: &[f32]) -> Result<(), SceneDataError> {
        body::check_lines(data)?;
        self.lines.write(&self.device, &self.queue, bytemuck::cast_slice(data));
        self.line_vertices = (data.len() / LINE_VERTEX_FLOATS) as u32;
        Ok(())
    }

    /// Replaces the surface: world-space triangles (a cloth, a soft body), [`SURFACE_VERTEX_FLOATS`] floats
    /// per vertex (position, normal, linear RGB), three vertices per triangle; lit like the bodies, from both
    /// sides. An empty slice draws none.
    ///
    /// # Errors
    /// A length that is not whole triangles, or a non-finite value; nothing changes then.
    pub fn set_surface(&mut self, data: &[f32]) -> Result<(), SceneDataError> {
        body::check_surface(data)?;
        self.surface.write(&self.device, &self.queue, bytemuck::cast_slice(data));
        self.surface_vertices = (data.len() / SURFACE_VERTEX_FLOATS) as u32;
        Ok(())
    }

    /// Replaces the particles: [`PARTICLE_FLOATS`] floats each (centre `x, y, z`, diameter, linear RGBA),
    /// drawn as camera-facing discs in `style`. An empty slice draws none. The buffer only grows: 100,000
    /// particles a frame allocate nothing once running.
    ///
    /// # Errors
    /// A length that is not whole particles, or a non-finite value; nothing changes then.
    pub fn set_particles(&mut self, data: &[f32], style: ParticleStyle) -> Result<(), SceneDataError> {
        body::check_particles(data)?;
        self.particles.write(&self.device, &self.queue, bytemuck::cast_slice(data));
        self.particle_count = (data.len() / PARTICLE_FLOATS) as u32;
        self.particle_style = style;
        if self.particle_count > 0 && self.sprites.is_none() {
            self.sprites = Some(SpritePipelines::new(&self.device, &self.pipelines, self.options));
        }
        Ok(())
    }

    /// Replaces the lighting: a [`Lighting`] record of [`crate::LIGHTING_FLOATS`] floats (direction
    /// towards the light, any non-zero length; the key light's colour times intensity; the ambient light;
    /// the background; linear RGB). Until called, [`DEFAULT_LIGHTING`].
    ///
    /// # Errors
    /// Another number of floats, a non-finite value or a zero direction; nothing changes then.
    pub fn set_lighting(&mut self, data: &[f32]) -> Result<(), SceneDataError> {
        self.lighting = body::lighting_from_floats(data)?;
        Ok(())
    }

    /// The lighting the next frame is drawn with.
    pub fn lighting(&self) -> Lighting {
        self.lighting
    }

    /// Shows or hides the ground grid and the world axes.
    pub fn set_show_grid(&mut self, show: bool) {
        self.show_grid = show;
    }

    /// Draws one frame into `view`, which must have the renderer's format and its current size.
    pub fn render(&mut self, view: &wgpu::TextureView) {
        let (w, h) = (self.targets.width, self.targets.height);
        let srgb_target = self.options.color_format.is_srgb();
        let (right, up) = self.camera.billboard_axes();
        let g = Globals {
            view_proj: self.camera.view_proj(w as f32 / h as f32).to_cols_array_2d(),
            light_dir: Vec3::from(self.lighting.direction).normalize().extend(0.0).to_array(),
            key: Vec3::from(self.lighting.key).extend(0.0).to_array(),
            ambient: Vec3::from(self.lighting.ambient).extend(0.0).to_array(),
            params: [if srgb_target { 0.0 } else { 1.0 }, 0.0, 0.0, 0.0],
            right: right.extend(0.0).to_array(),
            up: up.extend(0.0).to_array(),
        };
        self.queue.write_buffer(&self.pipelines.globals, 0, bytemuck::bytes_of(&g));
        let clear = self.lighting.background.map(|c| {
            let c = f64::from(c).clamp(0.0, 1.0);
            if srgb_target { c } else { srgb_encode(c) }
        });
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
            pass.set_bind_group(0, &self.pipelines.bind_group, &[]);
            pass.set_pipeline(&self.pipelines.line);
            if self.show_grid {
                pass.set_vertex_buffer(0, self.grid.0.slice(..));
                pass.draw(0..self.grid.1, 0..1);
            }
            if self.line_vertices > 0 {
                pass.set_vertex_buffer(0, self.lines.buffer.slice(..));
                pass.draw(0..self.line_vertices, 0..1);
            }
            if self.surface_vertices > 0 {
                pass.set_pipeline(&self.pipelines.mesh);
                pass.set_vertex_buffer(0, self.surface.buffer.slice(..));
                pass.set_vertex_buffer(1, self.identity_instance.slice(..));
                pass.draw(0..self.surface_vertices, 0..1);
            }
            let sprites = self.sprites.as_ref().filter(|_| self.particle_count > 0);
            if let Some(s) = sprites.filter(|_| self.particle_style == ParticleStyle::Solid) {
                pass.set_pipeline(&s.solid);
                pass.set_vertex_buffer(0, self.particles.buffer.slice(..));
                pass.draw(0..6, 0..self.particle_count);
            }
            for (pipeline, draws) in
                [(&self.pipelines.mesh, &self.draws.opaque), (&self.pipelines.translucent, &self.draws.translucent)]
            {
                if draws.is_empty() {
                    continue;
                }
                pass.set_pipeline(pipeline);
                pass.set_vertex_buffer(1, self.instances.buffer.slice(..));
                for d in draws.iter() {
                    let index = match d.mesh {
                        Mesh::Kind(k) => k as usize,
                        Mesh::Axes => MESH_AXES,
                    };
                    let (buffer, count) = &self.meshes[index];
                    pass.set_vertex_buffer(0, buffer.slice(..));
                    pass.draw(0..*count, d.first..d.first + d.count);
                }
            }
            // Soft particles last: blended over everything, tested against the depth but not writing it.
            if let Some(s) = sprites.filter(|_| self.particle_style == ParticleStyle::Soft) {
                pass.set_pipeline(&s.soft);
                pass.set_vertex_buffer(0, self.particles.buffer.slice(..));
                pass.draw(0..6, 0..self.particle_count);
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

fn srgb_encode(c: f64) -> f64 {
    if c <= 0.0031308 { 12.92 * c } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 }
}
