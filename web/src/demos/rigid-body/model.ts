// The rigid-body demo's runs: the same box, the same start, one run per integrator, sampled every 10 ms
// (or every step, for longer steps) over the whole duration. Every number comes from anim-core's
// RigidBody; this file only starts the runs, records what they report and finds the flips.

import type { BodiesApi } from '../../app/runtime';
import { DURATION, type RigidState, type SpinAxis } from './state';
import { DEG } from '../../app/units';

export type IntegratorName = 'matrix-euler' | 'quaternion-euler-unnormalized' | 'quaternion-euler' | 'exponential-map';
/** From the one that strays furthest to the one that stays. */
export const INTEGRATORS: readonly IntegratorName[] = ['matrix-euler', 'quaternion-euler-unnormalized', 'quaternion-euler', 'exponential-map'];

/** The box: edges 0.5, 1, 1.5 m along its x, y, z (the renderer's brick), 1 kg: I = (0.271, 0.208, 0.104) kg·m². */
export const SIZE = [0.5, 1, 1.5] as const;
export const MASS = 1;
/** The floor's height (the renderer's grid) and the gravity of the ground mode. */
export const FLOOR = -1.6;
export const GRAVITY = 9.81;

/** The body axis of each choice (0 x, 1 y, 2 z): moments in the ratio 13 : 10 : 5. */
export const AXIS_INDEX: Record<SpinAxis, 0 | 1 | 2> = { largest: 0, intermediate: 1, smallest: 2 };

/** One integrator's run. Per sample k: `orientation` 4 numbers (unit, w first), `matrix` 9 (row-major, as integrated). */
export interface Run {
  integrator: IntegratorName;
  /** The centre of mass, 3 numbers a sample. */
  position: Float64Array;
  orientation: Float64Array;
  matrix: Float64Array;
  /** World ω and L, 3 numbers a sample. */
  omega: Float64Array;
  momentum: Float64Array;
  /** The body-frame ω along the spin axis, rad/s. */
  spinComponent: Float64Array;
  /** E/E₀ − 1 (E kinetic, plus m g y with the floor: anim-core's `totalEnergy`). */
  energy: Float64Array;
  det: Float64Array;
  orthogonality: Float64Array;
  /** ‖q‖ (NaN for the matrix integrator). */
  qNorm: Float64Array;
  /** ‖Rᵀ L‖ / ‖L‖ − 1. */
  bodyMomentum: Float64Array;
  /** When a step would have diverged (the state is frozen from then on), or null. */
  divergedAt: number | null;
  /** Times the body-frame ω along the spin axis changed sign (the flips; none recorded with the floor). */
  flips: number[];
}

export interface Runs {
  /** Seconds between samples. */
  every: number;
  times: Float64Array;
  runs: Run[];
  /** The closed-form period of the torque-free motion (Landau–Lifshitz), or null (a steady state). */
  period: number | null;
  /** ω at the start, world frame. */
  omega0: [number, number, number];
  /** ‖L‖ at the start. */
  momentum0: number;
}

/**
 * ω at the start: |ω| = spin along the chosen axis, turned by `tilt` degrees towards the other two (equally),
 * i.e. about the axis perpendicular to both.
 */
export function startOmega(m: BodiesApi, s: Pick<RigidState, 'axis' | 'spin' | 'tilt'>): [number, number, number] {
  const a = AXIS_INDEX[s.axis];
  const along = [0, 0, 0];
  along[a] = s.spin;
  // The turn's axis: e_a × (the sum of the other two unit axes), perpendicular to the axis and to the tilt.
  const turnAxis = ([[0, -1, 1], [1, 0, -1], [-1, 1, 0]] as const)[a];
  const w = m.quatRotate(m.quatFromAxisAngle(turnAxis, s.tilt * DEG), along);
  return [w[0]!, w[1]!, w[2]!];
}

/** The sample interval for a step of `dtMs` milliseconds: 10 ms, or the step itself when it is longer. */
export function sampleEvery(dtMs: number): number {
  return Math.max(10, dtMs) / 1000;
}

/** The runs of every integrator from the state's start, over `DURATION` seconds. */
export function simulate(m: BodiesApi, s: Pick<RigidState, 'axis' | 'spin' | 'tilt' | 'dt' | 'ground'> & Partial<Pick<RigidState, 'launch'>>, duration = DURATION): Runs {
  const every = sampleEvery(s.dt);
  const dt = s.dt / 1000;
  const perSample = Math.round(every / dt);
  const n = Math.floor(duration / every + 1e-9) + 1;
  const times = Float64Array.from({ length: n }, (_, k) => k * every);
  const omega0 = startOmega(m, s);
  const axis = AXIS_INDEX[s.axis];
  let period: number | null = null;
  let momentum0 = 0;
  const runs = INTEGRATORS.map((integrator) => {
    const b = new m.RigidBody(SIZE, MASS, integrator);
    try {
      // A throw starts the run where the box was let go, with the pointer's velocity.
      const l = s.launch ?? [0, 0, 0, 0, 0, 0];
      b.setState(l.slice(0, 3), [1, 0, 0, 0], l.slice(3, 6), omega0);
      if (s.ground) b.setGround(FLOOR);
      if (integrator === 'exponential-map' && !s.ground) period = b.torqueFreePeriod() ?? null;
      const weight = s.ground ? [0, -GRAVITY * MASS, 0] : undefined;
      const energy = () => b.totalEnergy(s.ground ? GRAVITY : 0);
      // ‖L‖: the body-frame momentum's length at the start, where R = I exactly.
      const l0 = b.bodyMomentumNorm();
      momentum0 = l0;
      const e0 = energy();
      const r: Run = {
        integrator,
        position: new Float64Array(3 * n),
        orientation: new Float64Array(4 * n), matrix: new Float64Array(9 * n), omega: new Float64Array(3 * n), momentum: new Float64Array(3 * n),
        spinComponent: new Float64Array(n), energy: new Float64Array(n), det: new Float64Array(n), orthogonality: new Float64Array(n),
        qNorm: new Float64Array(n), bodyMomentum: new Float64Array(n), divergedAt: null, flips: [],
      };
      for (let k = 0; k < n; k++) {
        if (k > 0 && r.divergedAt === null) {
          const taken = b.step(dt, perSample, weight);
          if (taken < perSample) r.divergedAt = times[k - 1]! + taken * dt;
        }
        r.position.set(b.position(), 3 * k);
        r.orientation.set(b.orientation(), 4 * k);
        r.matrix.set(b.matrix(), 9 * k);
        r.omega.set(b.angularVelocity(), 3 * k);
        r.momentum.set(b.angularMomentum(), 3 * k);
        r.spinComponent[k] = b.bodyAngularVelocity()[axis]!;
        r.energy[k] = energy() / e0 - 1;
        const [ortho, det] = b.rotationDefect();
        r.orthogonality[k] = ortho!;
        r.det[k] = det!;
        r.qNorm[k] = b.quaternionNorm() ?? Number.NaN;
        r.bodyMomentum[k] = l0 > 0 ? b.bodyMomentumNorm() / l0 - 1 : 0;
      }
      // Flips of the free motion only (a bounce on the floor turns the box any way).
      if (!s.ground) r.flips = Array.from(m.RigidBody.signChanges(times, r.spinComponent));
      return r;
    } finally {
      b.free();
    }
  });
  return { every, times, runs, period, omega0, momentum0 };
}

/** The sample shown at time `t` (the last one at or before it). */
export function sampleAt(runs: Runs, t: number): number {
  return Math.min(runs.times.length - 1, Math.max(0, Math.floor(t / runs.every + 1e-9)));
}

/** The mean time between flips of a run (a full period is two of them), or null with fewer than two. */
export function flipInterval(m: BodiesApi, r: Run): number | null {
  return m.RigidBody.meanInterval(r.flips) ?? null;
}

/** `log₁₀ |x|`, floored at −16 (round-off: a measured 0 is drawn at the floor). */
export function log10Abs(x: number): number {
  return Math.max(-16, Math.log10(Math.abs(x) || 1e-16)); // pixels only: a log axis
}
