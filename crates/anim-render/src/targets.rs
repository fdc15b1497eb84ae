//! The renderer's own render targets: depth, and the multisampled colour buffer that resolves into the
//! view it is handed.

use crate::options::{DEPTH_FORMAT, RendererOptions};

pub(crate) struct Targets {
    pub(crate) width: u32,
    pub(crate) height: u32,
    pub(crate) depth: wgpu::TextureView,
    pub(crate) msaa: Option<wgpu::TextureView>,
}

/// `width × height` within 1 and the device's largest texture (a hidden canvas has size 0).
pub(crate) fn clamp_size(device: &wgpu::Device, width: u32, height: u32) -> (u32, u32) {
    let max = device.limits().max_texture_dimension_2d;
    (width.clamp(1, max), height.clamp(1, max))
}

/// Depth and (with MSAA) colour targets of `width × height`.
pub(crate) fn make_targets(device: &wgpu::Device, options: RendererOptions, width: u32, height: u32) -> Targets {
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
