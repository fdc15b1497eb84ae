// Typed arrays joined end to end: the parts of a scene (each body's surface, each orbit's segments) become
// the one buffer the renderer or a caller takes.

type Typed = Float32Array | Float64Array;

/** `parts` one after another in a new array of their kind (`like`'s constructor); empty for no parts. */
export function concat<T extends Typed>(like: { new (n: number): T }, parts: readonly ArrayLike<number>[]): T {
  const out = new like(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}
