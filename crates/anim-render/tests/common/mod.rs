//! Offscreen rendering on the software adapter and comparison with reference images.
#![allow(dead_code)]

use anim_render::{Body, Kind, Renderer, RendererOptions};
use std::path::PathBuf;

/// The format of the offscreen target; the page's canvas may differ (the shader encodes sRGB itself then).
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

pub struct Gpu {
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    /// `<backend>-<adapter>`, e.g. `vulkan-llvmpipe`: in every output file name and failure message.
    pub tag: String,
    /// Whether this is the adapter the reference images and [`TOL`] were set on ([`REFERENCE_ADAPTER`]).
    pub is_reference_adapter: bool,
}

/// The adapter every reference image in `tests/reference/` was drawn on and [`TOL`] was set on:
/// Mesa's lavapipe (the Vulkan driver on llvmpipe, device type Cpu), as Debian's `mesa-vulkan-drivers`
/// installs it. Runs there are byte-identical.
pub const REFERENCE_ADAPTER: &str = "lavapipe: Vulkan on llvmpipe (Mesa 22, Debian 12), device type Cpu";

/// How far a picture may stray from its reference, for every reference test: set on
/// [`REFERENCE_ADAPTER`], where it is exact run to run. Another Mesa version, or llvmpipe through GL,
/// moves antialiased edge pixels and thin lines by a little; 0.5 % of pixels off by more than 24 allows
/// that, and still fails for a body turned by one degree (about 2 % of a 320×240 picture) or a missing
/// element.
pub const TOL: Tolerance = Tolerance { channel: 24, max_fraction: 0.005 };

/// A device on Vulkan or GL, preferring lavapipe ([`REFERENCE_ADAPTER`]) so that images are the same on
/// every machine. Another software adapter is used only with a line on stderr that says so, and every
/// file and message names the adapter that drew.
///
/// # Panics
/// With the packages to install when there is no adapter: a missing driver must fail the test, not skip it.
pub fn gpu() -> Gpu {
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
    desc.backends = wgpu::Backends::VULKAN | wgpu::Backends::GL;
    let instance = wgpu::Instance::new(desc);
    let adapters = pollster::block_on(instance.enumerate_adapters(wgpu::Backends::VULKAN | wgpu::Backends::GL));
    let is_lavapipe = |i: &wgpu::AdapterInfo| {
        i.device_type == wgpu::DeviceType::Cpu && i.backend == wgpu::Backend::Vulkan && i.name.contains("llvmpipe")
    };
    let adapter = adapters
        .iter()
        .find(|a| is_lavapipe(&a.get_info()))
        .or_else(|| adapters.iter().find(|a| a.get_info().device_type == wgpu::DeviceType::Cpu))
        .cloned()
        .unwrap_or_else(|| {
            panic!(
                "no software graphics adapter (found: {:?}). Install Mesa's lavapipe and llvmpipe: \
                 `apt-get install -y mesa-vulkan-drivers libvulkan1 libegl1 libegl-mesa0 libgl1-mesa-dri` \
                 (npm test does this on Debian as root).",
                adapters.iter().map(|a| a.get_info().name).collect::<Vec<_>>()
            )
        });
    let info = adapter.get_info();
    let is_reference_adapter = is_lavapipe(&info);
    let first_word = info.name.split_whitespace().next().unwrap_or("unknown").to_lowercase();
    let tag = format!("{:?}-{first_word}", info.backend).to_lowercase();
    if !is_reference_adapter {
        eprintln!(
            "note: drawing on {} ({:?}), not on the adapter the references and tolerances were set on ({REFERENCE_ADAPTER})",
            info.name, info.backend
        );
    }
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        label: Some("anim-render test device"),
        required_limits: wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
        ..Default::default()
    }))
    .expect("the software adapter refused a device with WebGL2 limits");
    Gpu { adapter, device, queue, tag, is_reference_adapter }
}

/// Renders one frame of `renderer` into a fresh `width × height` texture and returns its RGBA8 pixels.
pub fn render_rgba(gpu: &Gpu, renderer: &mut Renderer, width: u32, height: u32) -> Vec<u8> {
    renderer.resize(width, height);
    let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("anim-render test target"),
        size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    renderer.render(&texture.create_view(&Default::default()));
    let row = (width * 4).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
    let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("anim-render test readback"),
        size: (row * height) as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(row), rows_per_image: Some(height) },
        },
        wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
    );
    gpu.queue.submit([encoder.finish()]);
    buffer.map_async(wgpu::MapMode::Read, .., |r| r.expect("map readback buffer"));
    gpu.device.poll(wgpu::PollType::wait_indefinitely()).expect("poll device");
    let view = buffer.get_mapped_range(..).expect("mapped range");
    let mut out = Vec::with_capacity((width * height * 4) as usize);
    for y in 0..height as usize {
        let start = y * row as usize;
        out.extend_from_slice(&view[start..start + width as usize * 4]);
    }
    out
}

pub fn new_renderer(gpu: &Gpu, width: u32, height: u32) -> Renderer {
    let sample_count = RendererOptions::supported_sample_count(&gpu.adapter, FORMAT);
    Renderer::new(&gpu.device, &gpu.queue, RendererOptions { color_format: FORMAT, sample_count }, width, height)
}

fn reference_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference")
}

fn output_dir() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/render-test-output");
    std::fs::create_dir_all(&dir).expect("create target/render-test-output");
    dir
}

pub fn write_png(path: &std::path::Path, rgba: &[u8], width: u32, height: u32) {
    let file = std::fs::File::create(path).unwrap_or_else(|e| panic!("create {}: {e}", path.display()));
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), width, height);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header().and_then(|mut w| w.write_image_data(rgba)).expect("write png");
}

fn read_png(path: &std::path::Path, stem: &str) -> (Vec<u8>, u32, u32) {
    let file = std::fs::File::open(path).unwrap_or_else(|e| {
        panic!(
            "missing reference image {} ({e}). Look at target/render-test-output/{stem}-actual.png and, if the \
             picture is right, copy it there (UPDATE_REFERENCES=1 writes it for you, on {REFERENCE_ADAPTER}).",
            path.display()
        )
    });
    let mut dec = png::Decoder::new(std::io::BufReader::new(file));
    dec.set_transformations(png::Transformations::EXPAND);
    let mut reader = dec.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("png data");
    assert_eq!(info.color_type, png::ColorType::Rgba, "{} must be RGBA", path.display());
    buf.truncate(info.buffer_size());
    (buf, info.width, info.height)
}

/// How far an image may stray from its reference.
#[derive(Clone, Copy, Debug)]
pub struct Tolerance {
    /// A pixel counts as different when one channel differs by more than this (0–255).
    pub channel: u8,
    /// At most this fraction of pixels may be different.
    pub max_fraction: f64,
}

/// Compares `rgba`, drawn on `gpu`, with `tests/reference/<name>.png`. Always writes
/// `<name>-<adapter tag>-actual.png` to `target/render-test-output/`; on failure also
/// `<name>-<adapter tag>-difference.png`. With `UPDATE_REFERENCES=1` it overwrites the reference instead
/// (for a deliberate change, to be looked at before committing, and only on [`REFERENCE_ADAPTER`]).
///
/// # Panics
/// When the reference is missing (it is never created silently) or the images differ beyond `tol`;
/// the message names the adapter that drew and the one the tolerance was set on.
pub fn assert_matches_reference(gpu: &Gpu, name: &str, rgba: &[u8], width: u32, height: u32, tol: Tolerance) {
    let out = output_dir();
    let stem = format!("{name}-{}", gpu.tag);
    write_png(&out.join(format!("{stem}-actual.png")), rgba, width, height);
    let reference = reference_dir().join(format!("{name}.png"));
    if std::env::var_os("UPDATE_REFERENCES").is_some() {
        assert!(
            gpu.is_reference_adapter,
            "UPDATE_REFERENCES=1 on {}: references are drawn on {REFERENCE_ADAPTER} only",
            gpu.tag
        );
        write_png(&reference, rgba, width, height);
        return;
    }
    let (expected, w, h) = read_png(&reference, &stem);
    assert_eq!((w, h), (width, height), "{name}: reference is {w}×{h}, rendered {width}×{height} on {}", gpu.tag);
    let mut diff = vec![0u8; rgba.len()];
    let mut different = 0usize;
    let mut max_delta = 0u8;
    for (i, (a, e)) in rgba.chunks_exact(4).zip(expected.chunks_exact(4)).enumerate() {
        let delta = a.iter().zip(e).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
        max_delta = max_delta.max(delta);
        if delta > tol.channel {
            different += 1;
        }
        let v = delta.saturating_mul(4);
        diff[4 * i..4 * i + 4].copy_from_slice(&[v, v, v, 255]);
    }
    let fraction = different as f64 / (width * height) as f64;
    if fraction > tol.max_fraction {
        write_png(&out.join(format!("{stem}-difference.png")), &diff, width, height);
        panic!(
            "{name}: drawn on {}: {different} pixels ({:.3}%) differ by more than {} (largest difference {max_delta}); \
             allowed {:.3}%, a tolerance set on {REFERENCE_ADAPTER}{}. \
             See target/render-test-output/{stem}-actual.png and -difference.png",
            gpu.tag,
            100.0 * fraction,
            tol.channel,
            100.0 * tol.max_fraction,
            if gpu.is_reference_adapter { "" } else { " (not the adapter that drew this)" },
        );
    }
}

/// Fraction of pixels that differ from the top-left pixel (the background) by more than 8 in a channel.
pub fn non_background_fraction(rgba: &[u8]) -> f64 {
    let bg = &rgba[0..4];
    let n = rgba.chunks_exact(4).filter(|p| p.iter().zip(bg).any(|(a, b)| a.abs_diff(*b) > 8)).count();
    n as f64 / (rgba.len() / 4) as f64
}

/// A body of `kind` turned by `rotation` (an `f64` quaternion, as anim-core computes them).
pub fn body(kind: Kind, rotation: anim_core::DQuat) -> Body {
    let q = anim_core::quat::to_wxyz(rotation);
    Body::new(kind).rotated([q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32])
}

/// The flat floats [`anim_render::Renderer::set_bodies`] takes.
pub fn bodies(list: &[Body]) -> Vec<f32> {
    bytemuck::cast_slice(list).to_vec()
}

/// A line list from polylines: each `(points, colour)` becomes consecutive segments.
pub fn polylines(list: &[(Vec<[f32; 3]>, [f32; 3])]) -> Vec<f32> {
    let mut v = Vec::new();
    for (pts, c) in list {
        for w in pts.windows(2) {
            for p in [w[0], w[1]] {
                v.extend_from_slice(&p);
                v.extend_from_slice(c);
            }
        }
    }
    v
}
