// An init script for the memory tests (page.addInitScript, before the page's own code): counts the GPU
// objects the page holds, so that a leak of one buffer or texture a frame shows at once — exactly, and
// whatever its size, which wasm memory and the JS heap (a GPU buffer is a small JS object) cannot show.
//   WebGPU: buffers, textures and query sets created by a device, less those destroyed or collected (wgpu's
//     WebGPU backend drops a resource by letting the browser collect it; a FinalizationRegistry sees that
//     after a forced garbage collection).
//   WebGL2: buffers, textures, framebuffers, renderbuffers, vertex arrays, queries, samplers and syncs
//     created, less those deleted.
// `globalThis.__gpuObjects()` returns `{ kind: live count }`.
(() => {
  const live = new Map();
  const bump = (kind, d) => live.set(kind, (live.get(kind) ?? 0) + d);
  const gone = new WeakSet();
  const release = (kind, obj) => {
    if (obj && !gone.has(obj)) {
      gone.add(obj);
      bump(kind, -1);
    }
  };
  if (globalThis.GPUDevice) {
    const collected = new FinalizationRegistry((token) => {
      if (!token.released) bump(token.kind, -1);
    });
    const tokens = new WeakMap();
    for (const [create, kind, cls] of [
      ['createBuffer', 'GPUBuffer', globalThis.GPUBuffer],
      ['createTexture', 'GPUTexture', globalThis.GPUTexture],
      ['createQuerySet', 'GPUQuerySet', globalThis.GPUQuerySet],
    ]) {
      const make = GPUDevice.prototype[create];
      GPUDevice.prototype[create] = function (...args) {
        const obj = make.apply(this, args);
        const token = { kind, released: false };
        tokens.set(obj, token);
        collected.register(obj, token);
        bump(kind, 1);
        return obj;
      };
      const destroy = cls?.prototype.destroy;
      if (destroy) {
        cls.prototype.destroy = function () {
          const token = tokens.get(this);
          if (token && !token.released) {
            token.released = true;
            bump(kind, -1);
          }
          return destroy.call(this);
        };
      }
    }
  }
  const gl = globalThis.WebGL2RenderingContext?.prototype;
  if (gl) {
    for (const [make, free, kind] of [
      ['createBuffer', 'deleteBuffer', 'WebGLBuffer'],
      ['createTexture', 'deleteTexture', 'WebGLTexture'],
      ['createFramebuffer', 'deleteFramebuffer', 'WebGLFramebuffer'],
      ['createRenderbuffer', 'deleteRenderbuffer', 'WebGLRenderbuffer'],
      ['createVertexArray', 'deleteVertexArray', 'WebGLVertexArrayObject'],
      ['createQuery', 'deleteQuery', 'WebGLQuery'],
      ['createSampler', 'deleteSampler', 'WebGLSampler'],
      ['fenceSync', 'deleteSync', 'WebGLSync'],
    ]) {
      const create = gl[make];
      const remove = gl[free];
      gl[make] = function (...args) {
        const obj = create.apply(this, args);
        if (obj) bump(kind, 1);
        return obj;
      };
      gl[free] = function (obj) {
        release(kind, obj);
        return remove.call(this, obj);
      };
    }
  }
  globalThis.__gpuObjects = () => Object.fromEntries(live);
})();
