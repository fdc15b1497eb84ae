//! The renderer's fixed configuration: the output's format and samples, and the depth format. A leaf:
//! the pipelines, the targets and the particle pipelines read it without importing the renderer.

/// The depth buffer's format (every backend has it, WebGL2 included).
pub(crate) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;

/// How the renderer's output is laid out; fixed for its lifetime (make a new renderer to change it).
#[derive(Clone, Copy, Debug)]
pub struct RendererOptions {
    /// Format of the views handed to [`crate::Renderer::render`].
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
