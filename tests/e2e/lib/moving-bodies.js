// The scene of the long runs (tests/e2e/memory.test.mjs and the bench's frame page): airplanes on a grid, each
// turned about y by an angle that moves with the frame, with body axes; and a way to yield to the browser
// after each frame. A browser module, loaded by both pages.

/**
 * `n` airplane records at frame `t` for a render module `mod` (its `bodyLayout()` and `BodyKind`):
 * `columns` to a row, `spacing` apart, centred on the origin, each of size `scale`.
 */
export function movingBodies(mod, n, t, { columns, spacing, scale }) {
  // The record as the renderer defines it (anim-render's Body), not written out here.
  const L = mod.bodyLayout();
  const half = (columns * spacing) / 2;
  const d = new Float32Array(L.floats * n);
  for (let i = 0; i < n; i++) {
    const a = 0.5 * (t * 0.01 + i * 0.37);
    const o = L.floats * i;
    d.set([(i % columns) * spacing - half, 0, Math.floor(i / columns) * spacing - half], o + L.position);
    d[o + L.scale] = scale;
    d.set([Math.cos(a), 0, Math.sin(a), 0], o + L.rotation);
    d[o + L.kind] = mod.BodyKind.Airplane;
    d[o + L.opacity] = 1;
    d[o + L.axes] = 1.5;
  }
  return d;
}

const channel = new MessageChannel();

/** Yields to the browser without timers (which background throttling may stretch to seconds). */
export function yieldNow() {
  return new Promise((r) => {
    channel.port1.onmessage = () => r();
    channel.port2.postMessage(0);
  });
}
