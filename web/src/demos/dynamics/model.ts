// The dynamics demo's runs: a pendulum or a two-link arm of uniform rods (anim-core's PlanarArm). Forward:
// constant torques from a start at rest, RK4 at 1 ms for ten seconds. Inverse: slide 4's ease-in per joint,
// its torques by Newton–Euler, and those torques fed forward again (optionally computed for a model whose
// masses are off). Every number comes from the math module; this file only starts the runs and slices them.

import type { BodiesApi } from '../../app/runtime';
import { FORWARD_SECONDS, type DynamicsState } from './state';
import { DEG } from '../../app/units';

/** The rods: link 1 2 kg, 1 m; link 2 1 kg, 0.8 m. */
export const MASSES = [2, 1] as const;
export const LENGTHS = [1, 0.8] as const;
/** The forward run's step (RK4) and the samples kept (every tenth step). */
export const FORWARD_DT = 1e-3;
export const SAMPLE_EVERY = 10;
/** Samples of an inverse run (its RK4 step is duration / samples). */
export const INVERSE_SAMPLES = 1000;

export interface Run {
  links: number;
  /** Seconds, one per sample. */
  times: Float64Array;
  /** Radians, `links` per sample: the motion drawn (forward: simulated; inverse: replayed from the torques). */
  angles: Float64Array;
  /** Inverse: the desired angles, `links` per sample; forward: none. */
  desired: Float64Array | null;
  /** N·m, `links` per sample. */
  torques: Float64Array;
  /** Forward: E − E₀ and the work the constant torques did, τ·(θ − θ₀), per sample (J; both anim-core's). */
  energyChange: Float64Array | null;
  work: Float64Array | null;
  /** Inverse: max |replayed − desired| (rad). */
  maxError: number | null;
  /** A free pendulum (one link, no torque): the small-oscillation and exact periods (s) for its amplitude
   * (rad), and the period the run swings with (anim-core's, from its turning points); null otherwise. */
  periods: { amplitude: number; small: number; exact: number; simulated: number | null } | null;
  /** Seconds the run lasts. */
  duration: number;
}

export function arm(m: BodiesApi, links: number): InstanceType<BodiesApi['PlanarArm']> {
  return new m.PlanarArm(MASSES.slice(0, links), LENGTHS.slice(0, links));
}

/** The run of the state's mode. */
export function run(m: BodiesApi, s: DynamicsState): Run {
  const a = arm(m, s.links);
  try {
    return s.mode === 'forward' ? forward(a, s) : inverse(a, s);
  } finally {
    a.free();
  }
}

function forward(a: InstanceType<BodiesApi['PlanarArm']>, s: DynamicsState): Run {
  const n = s.links;
  const steps = Math.round(FORWARD_SECONDS / FORWARD_DT);
  const q0 = s.start.slice(0, n).map((d) => d * DEG);
  const tau = s.torque.slice(0, n);
  const r = a.simulate(q0, new Array(n).fill(0), tau, FORWARD_DT, steps);
  // Every SAMPLE_EVERY-th state of the run (slices only: E − E₀ and the work are anim-core's).
  const count = steps / SAMPLE_EVERY + 1;
  const times = new Float64Array(count);
  const angles = new Float64Array(n * count);
  const energyChange = new Float64Array(count);
  const work = new Float64Array(count);
  for (let k = 0; k < count; k++) {
    const i = k * SAMPLE_EVERY;
    times[k] = i * FORWARD_DT;
    angles.set(r.angles.subarray(n * i, n * i + n), n * k);
    energyChange[k] = r.energyChange[i]!;
    work[k] = r.work[i]!;
  }
  const torques = new Float64Array(n * count);
  for (let k = 0; k < count; k++) torques.set(tau, n * k);
  const free = n === 1 && tau[0] === 0 ? a.pendulumPeriods(q0[0]!) : undefined;
  const periods = free ? { ...free, simulated: r.swingPeriod ?? null } : null;
  return { links: n, times, angles, desired: null, torques, energyChange, work, maxError: null, periods, duration: FORWARD_SECONDS };
}

function inverse(a: InstanceType<BodiesApi['PlanarArm']>, s: DynamicsState): Run {
  const n = s.links;
  const from = s.from.slice(0, n).map((d) => d * DEG);
  const to = s.to.slice(0, n).map((d) => d * DEG);
  const r = a.easedMotion(from, to, s.duration, INVERSE_SAMPLES, { modelScale: 1 + s.modelError / 100, feedback: s.feedback });
  return { links: n, times: r.times, angles: r.replayed, desired: r.desired, torques: r.torques, energyChange: null, work: null, maxError: r.maxError, periods: null, duration: s.duration };
}

/** The sample shown at time `t` (the last one at or before it, clamped to the run). */
export function sampleAt(r: Run, t: number): number {
  const every = r.times.length > 1 ? r.times[1]! - r.times[0]! : 1;
  return Math.min(r.times.length - 1, Math.max(0, Math.floor(t / every + 1e-9)));
}

/** Joint `j`'s values over the run (every `links`-th number from `j`), in degrees when `degrees`. */
export function series(values: Float64Array, links: number, j: number, degrees = false): number[] {
  const out: number[] = [];
  for (let i = j; i < values.length; i += links) out.push(degrees ? values[i]! / DEG : values[i]!);
  return out;
}
