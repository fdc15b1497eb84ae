// BVH text for the tests and the bench, made here rather than downloaded: a tree of `joints` joints (a
// spine with branches), a 6-channel root and 3 rotation channels per joint in varied orders, `frames`
// frames of smooth motion with a seeded generator.

const ORDERS = ['Zrotation Xrotation Yrotation', 'Xrotation Yrotation Zrotation', 'Yrotation Zrotation Xrotation', 'Zrotation Yrotation Xrotation'];

/** A deterministic generator in [0, 1). */
export function rng(seed: number): () => number {
  let s = seed >>> 0 || 1;
  return () => {
    s ^= s << 13;
    s ^= s >>> 17;
    s ^= s << 5;
    return (s >>> 0) / 4294967296;
  };
}

/** BVH text: `joints` joints before end sites (each leaf gets an End Site), `frames` frames at 30 fps. */
export function makeBvh(joints: number, frames: number, seed = 1): string {
  const r = rng(seed);
  const parents: number[] = [-1];
  for (let i = 1; i < joints; i++) parents.push(i < 4 ? i - 1 : Math.floor(r() * i));
  const children = parents.map(() => [] as number[]);
  parents.forEach((p, i) => { if (p >= 0) children[p]!.push(i); });
  const offsets = parents.map(() => [r() * 10 - 5, r() * 10 + 2, r() * 10 - 5].map((v) => v.toFixed(4)).join(' '));
  const lines: string[] = ['HIERARCHY'];
  const order: number[] = [];
  const write = (i: number, depth: number) => {
    const pad = '\t'.repeat(depth);
    order.push(i);
    lines.push(`${pad}${i === 0 ? 'ROOT' : 'JOINT'} j${i}`, `${pad}{`, `${pad}\tOFFSET ${offsets[i]}`);
    lines.push(`${pad}\tCHANNELS ${i === 0 ? '6 Xposition Yposition Zposition ' : '3 '}${ORDERS[i % ORDERS.length]}`);
    for (const c of children[i]!) write(c, depth + 1);
    if (children[i]!.length === 0) lines.push(`${pad}\tEnd Site`, `${pad}\t{`, `${pad}\t\tOFFSET 0 3 0`, `${pad}\t}`);
    lines.push(`${pad}}`);
  };
  write(0, 0);
  lines.push('MOTION', `Frames: ${frames}`, 'Frame Time: 0.0333333');
  const phase = parents.map(() => [r() * 6, r() * 6, r() * 6]);
  const amp = parents.map(() => [r() * 60, r() * 40, r() * 60]);
  for (let f = 0; f < frames; f++) {
    const row: string[] = [];
    const t = f / 30;
    for (const i of order) {
      if (i === 0) row.push((10 * Math.sin(t)).toFixed(4), (90 + Math.sin(2 * t)).toFixed(4), (t * 20).toFixed(4));
      for (let k = 0; k < 3; k++) row.push((amp[i]![k]! * Math.sin(1.3 * t + phase[i]![k]!)).toFixed(4));
    }
    lines.push(row.join(' '));
  }
  return `${lines.join('\n')}\n`;
}
