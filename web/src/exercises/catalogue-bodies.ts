// The exercises of the demos of bodies and of keyframes (slides 1–5): each one's truth is a run or a closed form
// of anim-core through the bodies module's classes, freed when done.

import { list, url } from './url';
import WALK from '../demos/mocap/walk.bvh?raw';
import { withOwned } from '../app/owned';
import { DEG } from '../app/units';
import { DEFAULT_STATE as KINEMATICS } from '../demos/kinematics/state';
import { planarRig, solveWith, startPose } from '../demos/kinematics/model';
import type { Exercise } from './types';

/** The dynamics demo's rods (model.ts): masses 2 and 1 kg, lengths 1 and 0.8 m. */
const ROD = { mass: 2, length: 1 };
/** The kinematics demo's planar arm (model.ts): bones 2 and 1.6 long. */
const PLANAR = [2, 1.6] as const;

/** The target of the two-link question: at distance r, angle φ from +x (by a turn of [r, 0, 0] about z). */
const target = (m: Parameters<Exercise['truth']>[0], r: number, phi: number) => m.quatRotate(m.quatFromAxisAngle([0, 0, 1], phi * DEG), [r, 0, 0]);

/** A throw's direction θ° above +x (in the x–y plane): [1, 0, 0] turned by θ about z. */
const launchDirection = (m: Parameters<Exercise['truth']>[0], th: number) => m.quatRotate(m.quatFromAxisAngle([0, 0, 1], th * DEG), [1, 0, 0]);

/** The keyframes demo's animation with two keys (its JSON, as its URL takes it). */
function twoKeys(mode: string, orientation: string, keys: { time: number; position: number[]; ypr: number[] }[], duration: number): string {
  return JSON.stringify({
    format: 'animation-basics-keyframes', version: 1, duration, position: mode, orientation,
    keys: keys.map((k) => ({ time: k.time, position: k.position, ypr: k.ypr, tangent: [0, 0, 0] })),
  });
}

export const BODY_EXERCISES: readonly Exercise[] = [
  {
    id: 'naive', demo: 'mocap', slide: '1, 12',
    title: { pl: 'Kanał kąta między klatkami', en: 'An angle channel between frames' },
    prompt: {
      pl: 'Między dwiema klatkami nagrania kanał obrotu bioder idzie z {a}° do {b}°. Ile wynosi w połowie, gdy interpoluje się sam kanał (liczby kątów, jak „interpolacja kątów Eulera” odtwarzacza)?',
      en: 'Between two frames of the recording the hips’ rotation channel goes from {a}° to {b}°. What is it halfway when the channel itself is interpolated (the angles’ numbers, as the player’s “interpolating the Euler angles” does)?',
    },
    ranges: { a: { min: 120, max: 175, step: 5 }, b: { min: -175, max: -120, step: 5 } }, defaults: { a: 170, b: -170 },
    answer: { kind: 'angles', n: 1, tolerance: 0.5 },
    setup: () => ({ interp: 'euler' }),
    truth: (m, p) => [m.lerpAngleNaive(p.a! * DEG, p.b! * DEG, 0.5) / DEG],
  },
  {
    id: 'joints', demo: 'mocap', slide: '1', bodies: true,
    title: { pl: 'Szkielet nagrania', en: 'The recording’s skeleton' },
    prompt: {
      pl: 'Dołączone nagranie chodu (BVH): ile ma stawów, licząc końce kończyn (End Site)? Policz je w drzewie na stronie po sprawdzeniu.',
      en: 'The bundled walk (BVH): how many joints does it have, counting the ends of the limbs (End Site)? Count them in the tree on the page after checking.',
    },
    ranges: {}, defaults: {},
    answer: { kind: 'number', tolerance: 0.5 },
    setup: () => ({ t: '1' }),
    truth: (m) => [withOwned(m.Bvh.parse(WALK), (b) => b.jointCount)],
  },
  {
    id: 'period', demo: 'dynamics', slide: '3', bodies: true,
    title: { pl: 'Okres małych drgań wahadła', en: 'The small-oscillation period of a pendulum' },
    prompt: {
      pl: 'Jednorodny pręt: masa 2 kg, długość 1 m, zawieszony na końcu (g = 9,81 m/s²). Jaki jest okres małych drgań T₀ = 2π√(I_O/(mgc)) w sekundach?',
      en: 'A uniform rod: mass 2 kg, length 1 m, hung from one end (g = 9.81 m/s²). What is its small-oscillation period T₀ = 2π√(I_O/(mgc)) in seconds?',
    },
    ranges: { amp: { min: 10, max: 60, step: 5 } }, defaults: { amp: 20 },
    answer: { kind: 'number', tolerance: 0.005 },
    setup: (_m, p) => ({ mode: 'forward', links: '1', s: list([-90 + p.amp!, 0]), tau: '0,0' }),
    truth: (m, p) => [withOwned(new m.PlanarArm([ROD.mass], [ROD.length]), (a) => a.pendulumPeriods((-90 + p.amp!) * DEG)!.small)],
  },
  {
    id: 'exact', demo: 'dynamics', slide: '3', bodies: true,
    title: { pl: 'Okres przy dużym wychyleniu', en: 'The period at a large swing' },
    prompt: {
      pl: 'Ten sam pręt (2 kg, 1 m) puszczony bez prędkości z wychylenia {amp}° od pionu. Ile trwa jego pełny okres w sekundach (dokładny, nie przybliżenie małych drgań)?',
      en: 'The same rod (2 kg, 1 m) let go at rest {amp}° from the vertical. How long is its full period in seconds (exact, not the small-oscillation approximation)?',
    },
    ranges: { amp: { min: 30, max: 150, step: 10 } }, defaults: { amp: 90 },
    answer: { kind: 'number', tolerance: 0.01 },
    setup: (_m, p) => ({ mode: 'forward', links: '1', s: list([-90 + p.amp!, 0]), tau: '0,0' }),
    truth: (m, p) => [withOwned(new m.PlanarArm([ROD.mass], [ROD.length]), (a) => a.pendulumPeriods((-90 + p.amp!) * DEG)!.exact)],
  },
  {
    id: 'hold', demo: 'dynamics', slide: '3', bodies: true,
    title: { pl: 'Moment, który trzyma pręt', en: 'The torque that holds the rod' },
    prompt: {
      pl: 'Dynamika odwrotna: jaki moment τ (N·m) w przegubie trzyma nieruchomo pręt (2 kg, 1 m) pod kątem {th}° od osi +x (g = 9,81 m/s²)?',
      en: 'Inverse dynamics: what torque τ (N·m) at the joint holds the rod (2 kg, 1 m) still at {th}° from the +x axis (g = 9.81 m/s²)?',
    },
    ranges: { th: { min: -80, max: 80, step: 10 } }, defaults: { th: 30 },
    answer: { kind: 'number', tolerance: 0.05 },
    setup: (_m, p) => ({ mode: 'forward', links: '1', s: list([p.th!, 0]), tau: '0,0' }),
    truth: (m, p) => [withOwned(new m.PlanarArm([ROD.mass], [ROD.length]), (a) => a.inverseDynamics([p.th! * DEG], [0], [0])[0]!)],
  },
  {
    id: 'elbow', demo: 'kinematics', slide: '3', bodies: true,
    title: { pl: 'Łokieć ramienia dwuczłonowego', en: 'The elbow of a two-link arm' },
    prompt: {
      pl: 'Ramię w płaszczyźnie: człony 2 i 1,6. Cel leży w odległości {r} od barku, pod kątem {phi}° od osi +x. Jaki kąt θ₂ w łokciu (względem pierwszego członu, rozwiązanie z θ₂ ≥ 0) go osiąga?',
      en: 'An arm in the plane: links 2 and 1.6. The target is {r} from the shoulder, {phi}° from the +x axis. Which elbow angle θ₂ (relative to the first link, the solution with θ₂ ≥ 0) reaches it?',
    },
    ranges: { r: { min: 0.8, max: 3.4, step: 0.2 }, phi: { min: -30, max: 120, step: 15 } }, defaults: { r: 2.6, phi: 60 },
    answer: { kind: 'angles', n: 1, tolerance: 0.5 },
    setup: (m, p) => ({ mode: 'ik', rig: 'planar', t1: list(target(m, p.r!, p.phi!)) }),
    truth: (m, p) => [m.Skeleton.twoLinkIk(PLANAR[0], PLANAR[1], Array.from(target(m, p.r!, p.phi!)).slice(0, 2)).elbowDown.angles[1]! / DEG],
  },
  {
    id: 'reach', demo: 'kinematics', slide: '3', bodies: true,
    title: { pl: 'Czy ramię sięgnie?', en: 'Will the arm reach?' },
    prompt: {
      pl: 'To samo ramię (człony 2 i 1,6). Cel w odległości {r} od barku: czy któreś ustawienie przegubów go osiąga?',
      en: 'The same arm (links 2 and 1.6). A target {r} from the shoulder: does any setting of the joints reach it?',
    },
    ranges: { r: { values: [0.2, 0.3, 0.5, 1, 2, 3, 3.5, 3.7, 4, 5] } }, defaults: { r: 3.7 },
    answer: { kind: 'choice', options: (_m, _p, lang) => [{ id: 'yes', label: lang === 'pl' ? 'tak' : 'yes' }, { id: 'no', label: lang === 'pl' ? 'nie' : 'no' }] },
    setup: (m, p) => ({ mode: 'ik', rig: 'planar', t1: list(target(m, p.r!, 45)) }),
    truth: (m, p) => (m.Skeleton.twoLinkIk(PLANAR[0], PLANAR[1], Array.from(target(m, p.r!, 45)).slice(0, 2)).reachable ? 'yes' : 'no'),
  },
  {
    id: 'ccd', demo: 'kinematics', slide: '3', bodies: true,
    title: { pl: 'Jedna iteracja CCD', en: 'One iteration of CCD' },
    prompt: {
      pl: 'Ramię w płaszczyźnie (człony 2 i 1,6) zaczyna lekko zgięte, cel T leży w odległości {r} od barku, pod kątem {phi}° od osi +x. Jedna iteracja CCD obraca najpierw łokieć, tak by koniec ramienia wskazywał T, potem bark — tak samo. Przeciągnij punkt tam, gdzie będzie koniec ramienia po tej jednej iteracji.',
      en: 'An arm in the plane (links 2 and 1.6) starts slightly bent; the target T is {r} from the shoulder, {phi}° from the +x axis. One iteration of CCD turns the elbow first so that the arm’s tip points at T, then the shoulder the same way. Drag the point to where the tip is after that one iteration.',
    },
    ranges: { r: { min: 1, max: 3.4, step: 0.2 }, phi: { min: -30, max: 180, step: 15 } }, defaults: { r: 2.8, phi: 0 },
    answer: {
      kind: 'point', tolerance: 0.1, start: [0, 0],
      plot: (m, p, lang) => {
        const arm = withOwned(startPose(m, planarRig(), { start: 'bent', limits: 'none' }), (s) => s.worldPositions());
        const t = target(m, p.r!, p.phi!);
        return {
          x: [-4, 4], y: [-2, 4], xLabel: 'x', yLabel: 'y',
          series: [{ xs: [arm[0]!, arm[3]!, arm[6]!], ys: [arm[1]!, arm[4]!, arm[7]!], color: '#4a8cff', label: lang === 'pl' ? 'ramię na starcie' : 'the arm at the start', width: 3 }],
          markers: [{ x: arm[3]!, y: arm[4]!, color: '#4a8cff', label: lang === 'pl' ? 'łokieć' : 'elbow' }, { x: t[0]!, y: t[1]!, color: '#e5534b', label: 'T' }],
        };
      },
    },
    // The start pose in forward mode (the solved arm would give the answer away); inverse mode, one CCD
    // iteration and the target are set for the student to switch to after checking.
    setup: (m, p) => ({ mode: 'fk', rig: 'planar', a: '0,12,0,0,0,0,0,0', method: 'ccd', iterations: '1', t1: list(target(m, p.r!, p.phi!)) }),
    truth: (m, p) => {
      const t = target(m, p.r!, p.phi!);
      const solved = solveWith(m, planarRig(), { ...KINEMATICS, rig: 'planar', start: 'bent', limits: 'none', iterations: 1, poleOn: false, target: [t[0]!, t[1]!, 0] }, 'ccd');
      return [solved.positions[6]!, solved.positions[7]!];
    },
  },
  {
    id: 'det', demo: 'rigid-body', slide: '2, 17', bodies: true,
    title: { pl: 'Jak rośnie det R w kroku metody Eulera', en: 'How det R grows in an Euler step' },
    prompt: {
      pl: 'Jawna metoda Eulera na macierzy: R ← R + Δt[ω]×R. Ile razy rośnie det R w jednym kroku dla |ω| = {w} rad/s i Δt = {dt} ms? (det(I + Δt[ω]×) = 1 + |ω|²Δt².)',
      en: 'Explicit Euler on the matrix: R ← R + Δt[ω]×R. By what factor does det R grow in one step for |ω| = {w} rad/s and Δt = {dt} ms? (det(I + Δt[ω]×) = 1 + |ω|²Δt².)',
    },
    ranges: { w: { min: 1, max: 10, step: 0.5 }, dt: { values: [5, 10, 20, 50] } }, defaults: { w: 4, dt: 10 },
    answer: { kind: 'number', tolerance: 0.0005 },
    setup: (_m, p) => ({ spin: url(p.w!), dt: String(p.dt) }),
    truth: (m, p) => [m.RigidBody.detGrowth('matrix-euler', [p.w!, 0, 0], p.dt! / 1000)],
  },
  {
    id: 'unnormalized', demo: 'rigid-body', slide: '13–18', bodies: true,
    title: { pl: 'Kwaternion bez normalizacji', en: 'The quaternion without normalising' },
    prompt: {
      pl: 'Metoda Eulera na kwaternionie bez normalizacji: q ← q + ½Δt·ω·q. Ile razy rośnie det R jego macierzy w jednym kroku dla |ω| = {w} rad/s i Δt = {dt} ms? (‖q‖² rośnie o 1 + |ω|²Δt²/4.)',
      en: 'Euler on the quaternion without normalising: q ← q + ½Δt·ω·q. By what factor does the det R of its matrix grow in one step for |ω| = {w} rad/s and Δt = {dt} ms? (‖q‖² grows by 1 + |ω|²Δt²/4.)',
    },
    ranges: { w: { min: 1, max: 10, step: 0.5 }, dt: { values: [10, 20, 50] } }, defaults: { w: 4, dt: 50 },
    answer: { kind: 'number', tolerance: 0.0005 },
    setup: (_m, p) => ({ spin: url(p.w!), dt: String(p.dt) }),
    truth: (m, p) => [m.RigidBody.detGrowth('quaternion-euler-unnormalized', [p.w!, 0, 0], p.dt! / 1000)],
  },
  {
    id: 'growth', demo: 'elastic', slide: '2', bodies: true,
    title: { pl: 'Wzrost energii w jawnej metodzie Eulera', en: 'Explicit Euler’s growth' },
    prompt: {
      pl: 'Tkanina 16 × 16 o sztywności k = {k}: jej najszybsze drgania mają ω ≤ {omega} rad/s. Ile razy jawna metoda Eulera powiększa ich amplitudę w jednym kroku Δt = {dt} ms? (|1 ± iωΔt|.)',
      en: 'A 16 × 16 cloth of stiffness k = {k}: its fastest vibration has ω ≤ {omega} rad/s. By what factor does explicit Euler enlarge its amplitude in one step of Δt = {dt} ms? (|1 ± iωΔt|.)',
    },
    ranges: { k: { min: 100, max: 2000, step: 100 }, dt: { values: [0.5, 1, 2, 4] } }, defaults: { k: 400, dt: 1 },
    answer: { kind: 'number', tolerance: 0.0005 },
    given: (m, p) => ({ omega: withOwned(m.MassSpring.cloth(16, 1, 0.5, 1, 'explicit-euler', { stiffness: p.k!, damping: 0.01, ground: -1.2 }), (c) => c.frequencyBound()) }),
    setup: (_m, p) => ({ body: 'cloth', k: url(p.k!), dt: String(p.dt) }),
    truth: (m, p) => [withOwned(m.MassSpring.cloth(16, 1, 0.5, 1, 'explicit-euler', { stiffness: p.k!, damping: 0.01, ground: -1.2 }), (c) => c.explicitEulerGrowth(p.dt! / 1000))],
  },
  {
    id: 'stable', demo: 'elastic', slide: '2', bodies: true,
    title: { pl: 'Który całkownik wytrzyma?', en: 'Which integrator holds?' },
    prompt: {
      pl: 'Galareta 5³ o sztywności k = {k}, krok Δt = {dt} ms, przez 2 s. Który całkownik wybuchnie pierwszy (energia ucieka do nieskończoności)?',
      en: 'A 5³ jelly of stiffness k = {k}, step Δt = {dt} ms, for 2 s. Which integrator blows up first (the energy runs away to infinity)?',
    },
    ranges: { k: { min: 200, max: 5000, step: 200 }, dt: { values: [1, 2, 4] } }, defaults: { k: 400, dt: 2 },
    answer: {
      kind: 'choice', options: (_m, _p, lang) => [
        { id: 'explicit-euler', label: lang === 'pl' ? 'jawny Euler' : 'explicit Euler' },
        { id: 'semi-implicit-euler', label: lang === 'pl' ? 'półjawny Euler' : 'semi-implicit Euler' },
        { id: 'verlet', label: 'Verlet' },
        { id: 'none', label: lang === 'pl' ? 'żaden przez 2 s' : 'none within 2 s' },
      ],
    },
    setup: (_m, p) => ({ body: 'jelly', k: url(p.k!), dt: String(p.dt) }),
    truth: (m, p) => {
      const steps = Math.round(2000 / p.dt!);
      const taken = (['explicit-euler', 'semi-implicit-euler', 'verlet'] as const).map((name) => ({
        name, n: withOwned(m.MassSpring.jelly(5, 0.5, 1, 0.8, name, { stiffness: p.k!, damping: 0.01, ground: 0 }), (j) => j.step(p.dt! / 1000, steps)),
      }));
      const first = taken.filter((t) => t.n < steps).sort((a, b) => a.n - b.n)[0];
      return first ? first.name : 'none';
    },
  },
  {
    id: 'alive', demo: 'particles', slide: '2', bodies: true,
    title: { pl: 'Ile cząstek żyje?', en: 'How many particles are alive?' },
    prompt: {
      pl: 'Emiter rodzi {rate} cząstek na sekundę, każda żyje dokładnie {life} s. Ile cząstek żyje po {t} s?',
      en: 'An emitter gives birth to {rate} particles a second, each living exactly {life} s. How many are alive after {t} s?',
    },
    ranges: { rate: { min: 50, max: 500, step: 50 }, life: { min: 0.5, max: 3, step: 0.5 }, t: { min: 4, max: 8, step: 1 } }, defaults: { rate: 200, life: 1.5, t: 5 },
    answer: { kind: 'number', tolerance: 2.5 },
    setup: () => ({ preset: 'fountain' }),
    truth: (m, p) => [withOwned(new m.ParticleSystem('fountain', 10_000, 1, p.rate!, 1 / 120), (s) => {
      s.setEmitter({ rate: p.rate!, lifetime: [p.life!, p.life!] });
      s.advance(p.t!);
      return s.count;
    })],
  },
  {
    id: 'born', demo: 'particles', slide: '2', bodies: true,
    title: { pl: 'Ile cząstek się urodziło?', en: 'How many particles were born?' },
    prompt: {
      pl: 'Emiter rodzi {rate} cząstek na sekundę. Ile urodziło się przez pierwsze {t} s (także tych, które już zgasły)?',
      en: 'An emitter gives birth to {rate} particles a second. How many were born in the first {t} s (those already gone included)?',
    },
    ranges: { rate: { min: 50, max: 500, step: 50 }, t: { min: 1, max: 8, step: 0.5 } }, defaults: { rate: 200, t: 2.5 },
    answer: { kind: 'number', tolerance: 2.5 },
    setup: () => ({ preset: 'fountain' }),
    truth: (m, p) => [withOwned(new m.ParticleSystem('fountain', 10_000, 1, p.rate!, 1 / 120), (s) => { s.advance(p.t!); return s.born; })],
  },
  {
    id: 'landing', demo: 'particles', slide: '2', bodies: true,
    title: { pl: 'Gdzie spadnie iskra?', en: 'Where will the spark land?' },
    prompt: {
      pl: 'Iskra fontanny wylatuje z punktu (0; {h}) m z prędkością {v} m/s pod kątem {th}° nad osią +x; działa tylko ciężkość, g = 9,81 m/s² (bez oporu powietrza). Przeciągnij punkt tam, gdzie pierwszy raz dotknie ziemi (y = 0).',
      en: 'A fountain’s spark leaves (0, {h}) m at {v} m/s, {th}° above the +x axis; only gravity acts, g = 9.81 m/s² (no air drag). Drag the point to where it first touches the ground (y = 0).',
    },
    ranges: { h: { min: 0.5, max: 2, step: 0.5 }, v: { min: 2, max: 6, step: 1 }, th: { min: 15, max: 75, step: 15 } }, defaults: { h: 1, v: 5, th: 45 },
    answer: {
      kind: 'point', tolerance: 0.15, start: [0, 0],
      plot: (m, p, lang) => {
        const d = launchDirection(m, p.th!);
        return {
          x: [-0.5, 6.5], y: [-0.5, 4.5], xLabel: 'x (m)', yLabel: 'y (m)',
          series: [{ xs: [-0.5, 6.5], ys: [0, 0], color: '#8a8f98', label: lang === 'pl' ? 'ziemia' : 'the ground', width: 2 }],
          markers: [{ x: 0, y: p.h!, color: '#4a8cff', label: lang === 'pl' ? 'punkt startu' : 'start' }],
          arrows: [{ x: 0, y: p.h!, dx: 0.2 * p.v! * d[0]!, dy: 0.2 * p.v! * d[1]!, color: '#46b45a', label: lang === 'pl' ? 'v · 0,2 s' : 'v · 0.2 s' }],
        };
      },
    },
    setup: () => ({ preset: 'fountain' }),
    // One particle of anim-core's fountain thrown as the question says, on a ground that stops it where it
    // lands (friction 1: no sliding, restitution 0: no bounce), 5 s later.
    truth: (m, p) => withOwned(new m.ParticleSystem('fountain', 1, 1, 1000, 1 / 120), (s) => {
      s.setEmitter({ rate: 1000, lifetime: [10, 10], origin: [0, p.h!, 0], radius: 0, direction: Array.from(launchDirection(m, p.th!)), cone: 0, speed: [p.v!, p.v!] });
      s.setForces({ gravity: [0, -9.81, 0], drag: 0, turbulence: 0, attractors: [] });
      s.setGround({ height: 0, restitution: 0, friction: 1 });
      s.step(600);
      const st = s.state();
      return [st[0]!, st[1]!];
    }),
  },
  {
    id: 'linear', demo: 'sky', slide: '4–5', bodies: true,
    title: { pl: 'Wysokość słońca między kluczami', en: 'The sun’s elevation between keys' },
    prompt: {
      pl: 'Klucze światła dnia, interpolacja liniowa: o {h0} h słońce stoi {e0}° nad horyzontem, o {h1} h {e1}°. Jak wysoko stoi o {hour} h?',
      en: 'The day’s light keys, linear interpolation: at {h0} h the sun is {e0}° above the horizon, at {h1} h {e1}°. How high is it at {hour} h?',
    },
    ranges: { key: { values: [1, 2, 3, 4, 5] }, at: { min: 0.1, max: 0.9, step: 0.1 } }, defaults: { key: 2, at: 0.5 },
    answer: { kind: 'angles', n: 1, tolerance: 0.5 },
    given: (m, p) => withOwned(new m.Sky({ interpolation: 'linear' }), (sky) => {
      const k = sky.keys(), a = 10 * (p.key! - 1), b = 10 * p.key!;
      const h0 = k[a]!, h1 = k[b]!;
      return { h0, h1, e0: Number((k[a + 2]! / DEG).toFixed(2)), e1: Number((k[b + 2]! / DEG).toFixed(2)), hour: Number((h0 + p.at! * (h1 - h0)).toFixed(2)) };
    }),
    setup: () => ({ interp: 'linear' }),
    truth: (m, p) => withOwned(new m.Sky({ interpolation: 'linear' }), (sky) => {
      const k = sky.keys(), h0 = k[10 * (p.key! - 1)]!, h1 = k[10 * p.key!]!;
      return [sky.light(Number((h0 + p.at! * (h1 - h0)).toFixed(2)))[14]! / DEG];
    }),
  },
  {
    id: 'catmull', demo: 'sky', slide: '4–5', bodies: true,
    title: { pl: 'Catmull–Rom a linia prosta', en: 'Catmull–Rom against a straight line' },
    prompt: {
      pl: 'Te same klucze, teraz przez Catmull–Rom. Czy o {hour} h słońce stoi wyżej, niż wskazuje interpolacja liniowa?',
      en: 'The same keys, now through Catmull–Rom. At {hour} h, is the sun higher than linear interpolation says?',
    },
    ranges: { hour: { min: 6, max: 20, step: 0.5 } }, defaults: { hour: 9 },
    answer: { kind: 'choice', options: (_m, _p, lang) => [{ id: 'higher', label: lang === 'pl' ? 'wyżej' : 'higher' }, { id: 'lower', label: lang === 'pl' ? 'niżej albo tak samo' : 'lower or the same' }] },
    setup: (_m, p) => ({ interp: 'catmull-rom', hour: url(p.hour!) }),
    truth: (m, p) => {
      const at = (interpolation: 'linear' | 'catmull-rom') => withOwned(new m.Sky({ interpolation }), (sky) => sky.light(p.hour!)[14]!);
      return at('catmull-rom') > at('linear') ? 'higher' : 'lower';
    },
  },
  {
    id: 'linear', demo: 'keyframes', slide: '1, 4',
    title: { pl: 'Położenie między dwoma kluczami', en: 'The position between two keys' },
    prompt: {
      pl: 'Dwa klucze położenia: x = {x0} w chwili 0 s i x = {x1} w chwili {T} s, interpolacja liniowa. Ile wynosi x w chwili {t} s?',
      en: 'Two position keys: x = {x0} at 0 s and x = {x1} at {T} s, linear interpolation. What is x at {t} s?',
    },
    ranges: { x0: { min: -3, max: 3, step: 0.5 }, x1: { min: -3, max: 3, step: 0.5 }, T: { values: [2, 4, 5] }, t: { min: 0.5, max: 1.5, step: 0.25 } },
    defaults: { x0: -3, x1: 3, T: 4, t: 1 },
    answer: { kind: 'number', tolerance: 0.005 },
    setup: (_m, p) => ({ anim: twoKeys('linear', 'slerp', [{ time: 0, position: [p.x0!, 0, 0], ypr: [0, 0, 0] }, { time: p.T!, position: [p.x1!, 0, 0], ypr: [0, 0, 0] }], p.T!), time: url(p.t!) }),
    truth: (m, p) => [m.samplePositionTrack([0, p.T!], [p.x0!, 0, 0, p.x1!, 0, 0], [0, 0, 0, 0, 0, 0], 'linear', [p.t!])[0]!],
  },
  {
    id: 'slerp', demo: 'keyframes', slide: '18',
    title: { pl: 'Odchylenie między kluczami orientacji', en: 'The yaw between orientation keys' },
    prompt: {
      pl: 'Dwa klucze orientacji: odchylenie 0° w chwili 0 s i {y}° w chwili 2 s, slerp. Ile wynosi odchylenie w chwili {t} s?',
      en: 'Two orientation keys: yaw 0° at 0 s and {y}° at 2 s, slerp. What is the yaw at {t} s?',
    },
    ranges: { y: { min: -170, max: 170, step: 10 }, t: { min: 0.25, max: 1.75, step: 0.25 } }, defaults: { y: 120, t: 0.5 },
    answer: { kind: 'angles', n: 1, tolerance: 0.5 },
    setup: (_m, p) => ({ anim: twoKeys('linear', 'slerp', [{ time: 0, position: [0, 0, 0], ypr: [0, 0, 0] }, { time: 2, position: [0, 0, 0], ypr: [p.y!, 0, 0] }], 2), time: url(p.t!) }),
    truth: (m, p) => {
      const q = m.sampleOrientationTrack([0, 2], [...m.yprToQuat(0, 0, 0), ...m.yprToQuat(p.y! * DEG, 0, 0)], 'slerp', [p.t!]);
      return [m.quatToYpr(q)[0]! / DEG];
    },
  },
];
