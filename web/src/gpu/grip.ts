// A handle held by the pointer, for a throw: the drag's recent samples (time, world point) and the velocity
// they give when the pointer lets go (Ten Minute Physics' pages throw their bodies this way). Used by the
// demos whose handles can be thrown (the rigid body's box, the cloth's corners).

/** How far back a throw looks at the pointer's motion: its velocity over the last this many milliseconds. */
export const THROW_WINDOW_MS = 80;
/** The samples a grip keeps (far more than a window's worth at any pointer rate). */
const KEPT = 64;

export interface Sample {
  /** The pointer event's time, ms. */
  t: number;
  /** The world point the handle was dragged to. */
  p: readonly number[];
}

/**
 * The velocity of a dragged point when it is let go: its displacement over the last `THROW_WINDOW_MS` of the
 * drag (world units per second), from the samples `(time ms, point)` — over the last two at least, where the
 * pointer reported less often than that; at rest with fewer than two samples or none spread over time.
 */
export function throwVelocity(samples: readonly Sample[]): [number, number, number] {
  const last = samples[samples.length - 1];
  if (!last) return [0, 0, 0];
  // The earliest sample within the window, or the one before the last where the pointer reported less often
  // than that (a slow frame): a velocity needs two samples.
  const at = samples.findIndex((x) => x.t >= last.t - THROW_WINDOW_MS);
  const first = samples[Math.min(at, samples.length - 2)] ?? last;
  const dt = (last.t - first.t) / 1000;
  if (!(dt > 0)) return [0, 0, 0];
  return [0, 1, 2].map((k) => (last.p[k]! - first.p[k]!) / dt) as [number, number, number];
}

/** Handle `index` held by the pointer: where it was dragged, when. */
export class Grip {
  readonly samples: Sample[] = [];
  constructor(readonly index: number) {}

  /** The handle was dragged to `p` at `t` (ms). */
  add(t: number, p: readonly number[]): void {
    this.samples.push({ t, p: [...p] });
    if (this.samples.length > KEPT) this.samples.shift();
  }

  /** Where the handle is now (the last point dragged to); null before the first. */
  get point(): readonly number[] | null {
    return this.samples[this.samples.length - 1]?.p ?? null;
  }

  /** The velocity to throw with, were the pointer to let go now. */
  velocity(): [number, number, number] {
    return throwVelocity(this.samples);
  }
}
