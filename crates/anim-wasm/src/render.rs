//! The canvas renderer (exported to JavaScript): anim-render on a wgpu surface made from an HTML canvas.
//!
//! Built with exactly one of the features `render-webgpu` (browser WebGPU) or `render-webgl` (wgpu's GL
//! backend on WebGL2).

use crate::args;
use anim_render::{OrbitCamera, Renderer, RendererOptions};
use std::sync::Arc;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use wasm_bindgen::prelude::*;

#[cfg(all(feature = "render-webgpu", feature = "render-webgl"))]
compile_error!("build anim-wasm with one of render-webgpu and render-webgl, not both");

#[cfg(feature = "render-webgpu")]
const BACKENDS: wgpu::Backends = wgpu::Backends::BROWSER_WEBGPU;
#[cfg(feature = "render-webgpu")]
const BACKEND_NAME: &str = "webgpu";
#[cfg(feature = "render-webgl")]
const BACKENDS: wgpu::Backends = wgpu::Backends::GL;
#[cfg(feature = "render-webgl")]
const BACKEND_NAME: &str = "webgl2";

/// A 3D view on one canvas: owns the surface and device, hands each frame's view to anim-render.
#[wasm_bindgen]
pub struct CanvasRenderer {
    surface: wgpu::Surface<'static>,
    device: wgpu::Device,
    queue: wgpu::Queue,
    config: wgpu::SurfaceConfiguration,
    renderer: Renderer,
    lost: Arc<AtomicBool>,
    gpu_error: Arc<Mutex<Option<String>>>,
}

#[wasm_bindgen]
impl CanvasRenderer {
    /// Makes a renderer on `canvas` with this build's backend. Rejects with an `Error` saying why when the
    /// browser has no such GPU access (no WebGPU adapter, WebGL2 refused, …); the canvas is then unusable
    /// for the other backend (a canvas keeps its first context), so fall back on a fresh canvas.
    pub async fn create(canvas: web_sys::HtmlCanvasElement) -> Result<CanvasRenderer, JsValue> {
        let (width, height) = (canvas.width().max(1), canvas.height().max(1));
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = BACKENDS;
        let instance = wgpu::Instance::new(desc);
        let surface = instance
            .create_surface(wgpu::SurfaceTarget::Canvas(canvas))
            .map_err(|e| fail_gpu("canvas", format!("{BACKEND_NAME}: cannot draw on the canvas: {e}")))?;
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::LowPower,
                force_fallback_adapter: false,
                compatible_surface: Some(&surface),
                apply_limit_buckets: false,
            })
            .await
            .map_err(|e| fail_gpu("no-adapter", format!("{BACKEND_NAME}: no graphics adapter: {e}")))?;
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("anim-wasm device"),
                required_limits: wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
                ..Default::default()
            })
            .await
            .map_err(|e| fail_gpu("no-device", format!("{BACKEND_NAME}: the adapter refused a device: {e}")))?;
        let lost = Arc::new(AtomicBool::new(false));
        let lost_flag = lost.clone();
        device.set_device_lost_callback(move |_, _| lost_flag.store(true, Ordering::Relaxed));
        let gpu_error = Arc::new(Mutex::new(None));
        let error_slot = gpu_error.clone();
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            if let Ok(mut slot) = error_slot.lock() {
                slot.get_or_insert_with(|| e.to_string());
            }
        }));
        let mut config = surface.get_default_config(&adapter, width, height).ok_or_else(|| {
            fail_gpu("canvas", format!("{BACKEND_NAME}: the canvas cannot be configured for this adapter"))
        })?;
        config.alpha_mode = wgpu::CompositeAlphaMode::Opaque;
        config.present_mode = wgpu::PresentMode::Fifo;
        surface.configure(&device, &config);
        let sample_count = RendererOptions::supported_sample_count(&adapter, config.format);
        let renderer = Renderer::new(
            &device,
            &queue,
            RendererOptions { color_format: config.format, sample_count },
            width,
            height,
        );
        Ok(CanvasRenderer { surface, device, queue, config, renderer, lost, gpu_error })
    }

    /// `"webgpu"` or `"webgl2"`: the backend of this build.
    #[wasm_bindgen(getter)]
    pub fn backend(&self) -> String {
        BACKEND_NAME.into()
    }

    /// The largest drawing-buffer side the device takes (`maxTextureDimension2D`): a canvas is sized to at
    /// most this many device pixels a side (a larger one could not be configured).
    #[wasm_bindgen(getter, js_name = maxTextureSize)]
    pub fn max_texture_size(&self) -> u32 {
        self.device.limits().max_texture_dimension_2d
    }

    /// Whether the device has been lost (the page then starts a new renderer on a fresh canvas).
    #[wasm_bindgen(getter)]
    pub fn lost(&self) -> bool {
        self.lost.load(Ordering::Relaxed)
    }

    /// For the fault-injection tests: destroys the device, as a driver reset or a GPU process crash
    /// would lose it, and marks it lost at once. The next `render` throws `device-lost`. (wgpu's own
    /// device-lost callback comes when the browser's GPU process answers, which on a busy machine was
    /// seconds later in clean-clone runs; the test is about what the page does with a loss, so it does not
    /// wait for that. The page's once-a-second check covers a real loss that arrives late.)
    #[wasm_bindgen(js_name = __loseDeviceForTests)]
    pub fn lose_device_for_tests(&self) {
        self.device.destroy();
        self.lost.store(true, Ordering::Relaxed);
    }

    /// For the long-session tests, which draw frames faster than a display would: polls the device once
    /// (without blocking) and says whether every submitted frame has finished on the GPU, so that wgpu has
    /// freed their staging memory. On WebGL2 a frame's fence can only be seen signalled after the page has
    /// returned to the event loop, so a driver yields until this is `true` after each burst of frames, as a
    /// page's animation loop, one frame per display refresh, never gets ahead of the GPU. On WebGPU the
    /// browser frees that memory itself and this is always `true`.
    #[wasm_bindgen(js_name = __gpuIdleForTests)]
    pub fn gpu_idle_for_tests(&self) -> bool {
        self.device.poll(wgpu::PollType::Poll).is_ok_and(|s| s.is_queue_empty())
    }

    /// MSAA samples in use (1 or 4).
    #[wasm_bindgen(getter, js_name = sampleCount)]
    pub fn sample_count(&self) -> u32 {
        self.renderer.options().sample_count
    }

    /// Sets the drawing-buffer size in device pixels. A zero size (a hidden canvas) is remembered and
    /// nothing is drawn until a non-zero size comes.
    pub fn resize(&mut self, width: u32, height: u32) {
        if width == 0 || height == 0 {
            self.config.width = 0;
            return;
        }
        self.config.width = width;
        self.config.height = height;
        self.surface.configure(&self.device, &self.config);
        self.renderer.resize(width, height);
    }

    /// Replaces the bodies: records of `bodyLayout().floats` floats each, laid out as `bodyLayout()` says
    /// (anim-render's `Body`), kinds from `BodyKind`. Throws (and keeps the previous bodies) on a wrong
    /// length, a non-finite number or an unknown kind.
    #[wasm_bindgen(js_name = setBodies)]
    pub fn set_bodies(&mut self, data: &[f32]) -> Result<(), JsValue> {
        self.renderer.set_bodies(data).map_err(|e| bad_scene_data("bodies", &e))
    }

    /// Replaces the world-space lines: a line list, `bodyLayout().lineVertexFloats` floats per vertex
    /// (x, y, z, r, g, b), two vertices per segment. Throws (and keeps the previous lines) on a wrong length or a non-finite number.
    #[wasm_bindgen(js_name = setLines)]
    pub fn set_lines(&mut self, data: &[f32]) -> Result<(), JsValue> {
        self.renderer.set_lines(data).map_err(|e| bad_scene_data("lines", &e))
    }

    /// Replaces the surface (a cloth, a soft body): world-space triangles, `bodyLayout().surfaceVertexFloats`
    /// floats per vertex (x, y, z, normal x, y, z, r, g, b linear), three vertices per triangle; an empty
    /// array draws none. Throws (and keeps the previous surface) on a wrong length or a non-finite number.
    #[wasm_bindgen(js_name = setSurface)]
    pub fn set_surface(&mut self, data: &[f32]) -> Result<(), JsValue> {
        self.renderer.set_surface(data).map_err(|e| bad_scene_data("surface", &e))
    }

    /// Replaces the particles: `bodyLayout().particleFloats` floats each (x, y, z, diameter, r, g, b, a
    /// linear; what `ParticleSystem.instances()` and `Fluid.instances()` give), drawn as camera-facing
    /// discs, `"soft"` (blended, smoke and sparks) or `"solid"` (lit drops); an empty array draws none.
    /// Throws (and keeps the previous particles) on a wrong length, a non-finite number or another style.
    #[wasm_bindgen(js_name = setParticles)]
    pub fn set_particles(
        &mut self,
        data: &[f32],
        #[wasm_bindgen(unchecked_param_type = "'soft' | 'solid'")] style: JsValue,
    ) -> Result<(), JsValue> {
        let style = match args::choice("style", &style, &["soft", "solid"])? {
            "solid" => anim_render::ParticleStyle::Solid,
            _ => anim_render::ParticleStyle::Soft,
        };
        self.renderer.set_particles(data, style).map_err(|e| bad_scene_data("particles", &e))
    }

    /// Replaces the lighting: `bodyLayout().lightingFloats` (12) floats, the direction towards the key
    /// light (any non-zero length), its colour times its intensity, the ambient light and the background
    /// (linear RGB; what `Sky.lighting(hour)` gives). Until called, the renderer's white light from above
    /// right and its near-black background. Throws (and keeps the previous lighting) on another length, a
    /// non-finite number or a zero direction.
    #[wasm_bindgen(js_name = setLighting)]
    pub fn set_lighting(&mut self, data: &[f32]) -> Result<(), JsValue> {
        self.renderer.set_lighting(data).map_err(|e| bad_scene_data("lighting", &e))
    }

    /// Shows or hides the ground grid and world axes.
    #[wasm_bindgen(js_name = setShowGrid)]
    pub fn set_show_grid(&mut self, show: bool) {
        self.renderer.set_show_grid(show);
    }

    /// Sets the orbit camera: target point, azimuth and elevation (radians), distance; each of the last
    /// three left out (`undefined`) takes the default camera's value. Elevation and distance are kept
    /// within the camera's limits (anim-render's `OrbitCamera`).
    #[wasm_bindgen(js_name = setCamera)]
    pub fn set_camera(
        &mut self,
        tx: f32,
        ty: f32,
        tz: f32,
        azimuth: Option<f32>,
        elevation: Option<f32>,
        distance: Option<f32>,
    ) -> Result<(), JsValue> {
        let d = OrbitCamera::default();
        let (azimuth, elevation, distance) =
            (azimuth.unwrap_or(d.azimuth), elevation.unwrap_or(d.elevation), distance.unwrap_or(d.distance));
        for (n, v) in
            [("tx", tx), ("ty", ty), ("tz", tz), ("azimuth", azimuth), ("elevation", elevation), ("distance", distance)]
        {
            args::number(n, v as f64)?;
        }
        let c = OrbitCamera { target: glam::Vec3::new(tx, ty, tz), azimuth, elevation, distance, ..d };
        self.renderer.set_camera(c.clamped());
        Ok(())
    }

    /// Moves the point the orbit camera looks at, keeping its azimuth, elevation and distance (a camera
    /// that follows a moving body; the student's own orbit stays).
    #[wasm_bindgen(js_name = setCameraTarget)]
    pub fn set_camera_target(&mut self, tx: f32, ty: f32, tz: f32) -> Result<(), JsValue> {
        for (n, v) in [("tx", tx), ("ty", ty), ("tz", tz)] {
            args::number(n, v as f64)?;
        }
        let mut c = self.renderer.camera();
        c.target = glam::Vec3::new(tx, ty, tz);
        self.renderer.set_camera(c.clamped());
        Ok(())
    }

    /// Turns the orbit camera by `(dx, dy)` radians (drag right: positive dx).
    pub fn orbit(&mut self, dx: f32, dy: f32) -> Result<(), JsValue> {
        args::number("dx", dx as f64)?;
        args::number("dy", dy as f64)?;
        let mut c = self.renderer.camera();
        c.orbit(dx, dy);
        self.renderer.set_camera(c);
        Ok(())
    }

    /// Multiplies the camera distance by `factor` (> 1 zooms out), within the camera's range.
    pub fn zoom(&mut self, factor: f32) -> Result<(), JsValue> {
        if !(factor.is_finite() && factor > 0.0) {
            return Err(args::fail(
                "factor",
                "not-positive",
                format!("factor must be a positive finite number, got {}", args::num(f64::from(factor))),
                &[("value", anim_core::ErrorParam::Number(f64::from(factor)))],
            ));
        }
        let mut c = self.renderer.camera();
        c.zoom(factor);
        self.renderer.set_camera(c);
        Ok(())
    }

    /// Moves the camera away (never nearer) until a scene `halfWidth` wide on either side of its target fits
    /// the canvas at its current size: a demo's whole row of bodies in the picture at any aspect ratio.
    #[wasm_bindgen(js_name = fitCamera)]
    pub fn fit_camera(&mut self, #[wasm_bindgen(js_name = halfWidth)] half_width: f32) -> Result<(), JsValue> {
        let radius = args::number("halfWidth", f64::from(half_width))? as f32;
        let (w, h) = self.renderer.size();
        let mut c = self.renderer.camera();
        c.distance = c.distance.max(c.distance_to_fit(radius, w as f32 / h as f32));
        self.renderer.set_camera(c);
        Ok(())
    }

    /// The camera's view-projection matrix at the canvas's current size: 16 numbers, column-major, to
    /// wgpu's clip space (x, y in [−1, 1] with y up, z in [0, 1]). What a page needs to put a point of the
    /// scene under the pointer, or a drag of the pointer into the scene.
    #[wasm_bindgen(js_name = viewProjection)]
    pub fn view_projection(&self) -> Vec<f32> {
        let (w, h) = self.renderer.size();
        self.renderer.camera().view_proj(w as f32 / h.max(1) as f32).to_cols_array().to_vec()
    }

    /// Puts the camera back to its default three-quarter view.
    #[wasm_bindgen(js_name = resetCamera)]
    pub fn reset_camera(&mut self) {
        self.renderer.set_camera(OrbitCamera::default());
    }

    /// Draws one frame. Returns `true` when a frame was presented, `false` when it was skipped (hidden
    /// canvas, surface busy or being reconfigured); throws when the device is lost or a GPU error occurred.
    pub fn render(&mut self) -> Result<bool, JsValue> {
        if self.lost.load(Ordering::Relaxed) {
            return Err(fail_gpu("device-lost", format!("{BACKEND_NAME}: the GPU device was lost")));
        }
        if let Some(e) = self.gpu_error.lock().ok().and_then(|mut s| s.take()) {
            return Err(fail_gpu("gpu-error", format!("{BACKEND_NAME}: GPU error: {e}")));
        }
        if self.config.width == 0 {
            return Ok(false);
        }
        let frame = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(f) | wgpu::CurrentSurfaceTexture::Suboptimal(f) => f,
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                return Ok(false);
            }
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.surface.configure(&self.device, &self.config);
                return Ok(false);
            }
            wgpu::CurrentSurfaceTexture::Validation => {
                return Err(fail_gpu(
                    "no-texture",
                    format!("{BACKEND_NAME}: the canvas texture could not be acquired"),
                ));
            }
        };
        let view = frame.texture.create_view(&Default::default());
        self.renderer.render(&view);
        self.queue.present(frame);
        Ok(true)
    }
}

/// A GPU failure as a JS `Error` with a code (`"no-adapter"`, `"device-lost"`, …) for the page's message.
fn fail_gpu(code: &str, message: String) -> JsValue {
    args::fail("gpu", code, message, &[])
}

/// The `bad-scene-data` error about argument `argument` (`"<argument>: <e>"`, its number printed by JS).
fn bad_scene_data(argument: &str, e: &anim_render::SceneDataError) -> JsValue {
    args::fail(argument, "bad-scene-data", format!("{argument}: {}", e.describe(&args::num)), &e.params())
}

/// The kinds of body in a body record (anim-render's `Kind`, same numbers).
#[wasm_bindgen]
#[derive(Clone, Copy, Debug)]
pub enum BodyKind {
    /// The airplane: nose +z, top +y, left wing +x.
    Airplane = 0,
    /// The spaceship-like camera: lens +z, fin on top +y.
    Camera = 1,
    /// A gimbal ring of radius 1 about its local z axis.
    Ring = 2,
    /// A sphere of radius 1.
    Sphere = 3,
    /// An arrow of length 1 along local +y.
    Arrow = 4,
    /// An octahedral bone from the origin to `(0, 1, 0)` (scale it by the bone's length).
    Bone = 5,
    /// A 0.5 × 1 × 1.5 brick centred on the origin (the rigid-body demo's box).
    Brick = 6,
}

// BodyKind must stay anim-render's Kind: a change to either fails to compile here.
const _: () = {
    use anim_render::Kind;
    assert!(BodyKind::Airplane as u32 == Kind::Airplane as u32);
    assert!(BodyKind::Camera as u32 == Kind::Camera as u32);
    assert!(BodyKind::Ring as u32 == Kind::Ring as u32);
    assert!(BodyKind::Sphere as u32 == Kind::Sphere as u32);
    assert!(BodyKind::Arrow as u32 == Kind::Arrow as u32);
    assert!(BodyKind::Bone as u32 == Kind::Bone as u32);
    assert!(BodyKind::Brick as u32 == Kind::Brick as u32);
    assert!(Kind::ALL.len() == 7);
};

/// Where each field of a body record is: offsets in floats, taken from anim-render's `Body` itself.
#[wasm_bindgen]
#[derive(Clone, Copy, Debug)]
pub struct BodyLayout {
    /// Floats per body record.
    pub floats: u32,
    /// Floats per line vertex (`setLines`).
    #[wasm_bindgen(js_name = lineVertexFloats)]
    pub line_vertex_floats: u32,
    /// Floats per surface vertex (`setSurface`).
    #[wasm_bindgen(js_name = surfaceVertexFloats)]
    pub surface_vertex_floats: u32,
    /// Floats per particle (`setParticles`; what `ParticleSystem.instances()` and `Fluid.instances()` give).
    #[wasm_bindgen(js_name = particleFloats)]
    pub particle_floats: u32,
    /// Floats per agent pose of `Flock.poses()` (x, y, z, then w, x, y, z).
    #[wasm_bindgen(js_name = poseFloats)]
    pub pose_floats: u32,
    /// Floats of the lighting record of `setLighting` (what `Sky.lighting(hour)` gives).
    #[wasm_bindgen(js_name = lightingFloats)]
    pub lighting_floats: u32,
    /// Position x, y, z.
    pub position: u32,
    /// Scale.
    pub scale: u32,
    /// Quaternion w, x, y, z.
    pub rotation: u32,
    /// Tint r, g, b (linear).
    pub tint: u32,
    /// Tint amount, 0–1.
    #[wasm_bindgen(js_name = tintAmount)]
    pub tint_amount: u32,
    /// Kind (a `BodyKind`).
    pub kind: u32,
    /// Opacity (below 0.999: translucent).
    pub opacity: u32,
    /// Body-axes length.
    pub axes: u32,
    /// Up-arrow length.
    pub up: u32,
}

/// The body record's layout (see [`BodyLayout`]).
#[wasm_bindgen(js_name = bodyLayout)]
pub fn body_layout() -> BodyLayout {
    use anim_render::Body;
    let at = |bytes: usize| (bytes / size_of::<f32>()) as u32;
    BodyLayout {
        floats: anim_render::BODY_FLOATS as u32,
        line_vertex_floats: anim_render::LINE_VERTEX_FLOATS as u32,
        surface_vertex_floats: anim_render::SURFACE_VERTEX_FLOATS as u32,
        particle_floats: anim_render::PARTICLE_FLOATS as u32,
        pose_floats: anim_render::POSE_FLOATS as u32,
        lighting_floats: anim_render::LIGHTING_FLOATS as u32,
        position: at(core::mem::offset_of!(Body, position)),
        scale: at(core::mem::offset_of!(Body, scale)),
        rotation: at(core::mem::offset_of!(Body, rotation)),
        tint: at(core::mem::offset_of!(Body, tint)),
        tint_amount: at(core::mem::offset_of!(Body, tint_amount)),
        kind: at(core::mem::offset_of!(Body, kind)),
        opacity: at(core::mem::offset_of!(Body, opacity)),
        axes: at(core::mem::offset_of!(Body, axes)),
        up: at(core::mem::offset_of!(Body, up)),
    }
}

/// The colours of the x, y and z axes (linear RGB, 9 numbers), as the renderer draws them; the page's
/// own drawings of axes use the same.
#[wasm_bindgen(js_name = axisColors)]
pub fn axis_colors() -> Vec<f32> {
    let p = anim_render::palette::AXES;
    p.iter().flatten().copied().collect()
}
