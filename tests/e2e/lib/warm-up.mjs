// The warm-up of the memory tests: frames in chunks until wasm memory has stood still, so that what is
// measured afterwards is growth, not the settling of what a backend keeps in flight (see memory.test.mjs).

/**
 * Calls `play(chunk)` (which plays that many frames and resolves to `{ wasmBytes }`) until wasm memory has not
 * grown for `still` chunks in a row, and at least `min` and at most `max` frames have been played. A real leak
 * never settles; the frames measured after the cap then grow memory past the test's limit.
 * Resolves to the last chunk's result and the frames played.
 */
export async function warmUp(play, { chunk, min, max, still }) {
  let last = await play(chunk);
  let frames = chunk;
  for (let quiet = 0; frames < max && (frames < min || quiet < still); frames += chunk) {
    const next = await play(chunk);
    quiet = next.wasmBytes === last.wasmBytes ? quiet + 1 : 0;
    last = next;
  }
  return { last, frames };
}
