// The one list of Chromium flags, for the browser tests (playwright-core) and for the wasm tests
// (chromedriver through wasm-pack, see scripts/test.mjs). No imports: scripts/test.mjs reads it before
// npm packages are installed. Why each flag: ../shared/TOOLCHAIN.md, "Headless Chromium".

/** A quiet, offline, throwaway browser. */
export const BASE_FLAGS = [
  '--no-sandbox',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

/** WebGPU on SwiftShader's Vulkan and WebGL2 on ANGLE/SwiftShader: both draw headless, with no GPU. */
export const GPU_FLAGS = ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader'];

/** No WebGPU adapter, no WebGL: what a browser without GPU access looks like. */
export const NO_GPU_FLAGS = ['--disable-gpu', '--disable-3d-apis', '--disable-features=WebGPU'];

/** Every flag for a headless browser that draws with the GPU flags (chromedriver needs `--headless` itself). */
export const HEADLESS_GPU_ARGS = ['--headless', ...BASE_FLAGS, ...GPU_FLAGS];
