// A small picture for each demo on the index page: SVG built with DOM calls, drawn in the scene's colours.

const NS = 'http://www.w3.org/2000/svg';

function svg(...children: SVGElement[]): SVGSVGElement {
  const s = document.createElementNS(NS, 'svg');
  s.setAttribute('viewBox', '0 0 120 72');
  s.setAttribute('class', 'picture');
  s.setAttribute('aria-hidden', 'true');
  s.append(...children);
  return s;
}

function el(tag: string, attrs: Record<string, string | number>): SVGElement {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  return e;
}

const line = (d: string, stroke: string, width = 2.5, dash = '') => el('path', { d, stroke, 'stroke-width': width, fill: 'none', 'stroke-linecap': 'round', 'stroke-dasharray': dash });
const dot = (cx: number, cy: number, fill: string, r = 4) => el('circle', { cx, cy, r, fill });

/** A plane seen from above, nose to the right, turned by `deg`. */
function plane(x: number, y: number, deg: number, opacity = 1): SVGElement {
  const g = el('g', { transform: `translate(${x} ${y}) rotate(${deg})`, opacity });
  g.append(
    line('M -14 0 L 12 0', '#c8ccd6', 5),
    line('M 12 0 L 18 0', '#f26605', 5),
    line('M -2 -16 L -2 16', '#8c99ad', 4),
    line('M -2 -16 L -2 -19', '#e5534b', 4), line('M -2 16 L -2 19', '#46b45a', 4),
    line('M -13 -6 L -13 6', '#8c99ad', 3),
  );
  return g;
}

const ORANGE = '#f08c1a', BLUE = '#4a8cff', PURPLE = '#a060f0', GREY = '#5b6472', RED = '#e5534b', GREEN = '#46b45a', ZBLUE = '#4a7bff';

export function demoPicture(id: string): SVGSVGElement {
  switch (id) {
    case 'hermite':
      return svg(line('M 8 62 L 112 62', GREY, 1), line('M 10 60 C 40 10, 70 12, 110 12', ORANGE), dot(10, 60, '#e6e9ee'), dot(110, 12, '#e6e9ee'), line('M 10 60 L 30 32', GREEN, 2));
    case 'follow':
      return svg(line('M 10 60 Q 60 -10 110 40', ORANGE), line('M 10 64 Q 55 10 96 44', BLUE, 2), line('M 10 58 Q 62 -4 104 38', PURPLE, 2), plane(108, 40, 40));
    case 'orientation':
      return svg(plane(60, 44, -20), line('M 60 44 L 60 8', '#f0c419', 3), line('M 54 14 L 60 6 L 66 14', '#f0c419', 3));
    case 'ypr':
      return svg(plane(60, 36, -30), line('M 26 54 A 36 20 0 0 0 94 54', GREEN), line('M 100 14 A 14 30 0 0 1 100 58', RED), line('M 30 10 A 30 10 0 0 0 90 10', ZBLUE));
    case 'euler-troubles':
      return svg(el('ellipse', { cx: 60, cy: 36, rx: 44, ry: 14, stroke: GREEN, 'stroke-width': 3, fill: 'none' }), el('ellipse', { cx: 60, cy: 36, rx: 36, ry: 11, stroke: ZBLUE, 'stroke-width': 3, fill: 'none' }), el('ellipse', { cx: 60, cy: 36, rx: 10, ry: 32, stroke: RED, 'stroke-width': 3, fill: 'none' }));
    case 'quaternions': {
      const t = el('text', { x: 60, y: 48, 'text-anchor': 'middle', 'font-size': 30, fill: '#e6e9ee', 'font-family': 'serif', 'font-style': 'italic' });
      t.textContent = 'q v q⁻¹';
      return svg(t);
    }
    case 'quat-matrix': {
      const cells: SVGElement[] = [];
      for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) cells.push(el('rect', { x: 62 + 16 * c, y: 12 + 16 * r, width: 12, height: 12, fill: r === c ? ORANGE : GREY }));
      const t = el('text', { x: 30, y: 44, 'text-anchor': 'middle', 'font-size': 24, fill: '#e6e9ee', 'font-family': 'serif', 'font-style': 'italic' });
      t.textContent = 'q ⇄';
      return svg(t, ...cells);
    }
    case 'slerp':
      return svg(line('M 14 64 L 14 8', GREY, 1), line('M 14 64 L 112 64', GREY, 1), line('M 14 12 A 52 52 0 0 1 66 64', ORANGE), line('M 14 12 L 66 64', BLUE, 2), dot(40, 20, ORANGE), dot(31, 29, BLUE));
    case 'convert': {
      // One rotation, two notations: a quaternion's four numbers ⇄ a matrix's nine.
      const t = el('text', { x: 34, y: 44, 'text-anchor': 'middle', 'font-size': 20, fill: '#e6e9ee', 'font-family': 'serif', 'font-style': 'italic' });
      t.textContent = '(w, x, y, z)';
      return svg(t, line('M 30 56 L 90 56', ORANGE, 2), line('M 84 51 L 90 56 L 84 61', ORANGE, 2), line('M 36 62 L 30 56 L 36 51', BLUE, 2),
        ...[0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => el('rect', { x: 82 + 10 * c, y: 10 + 10 * r, width: 7, height: 7, fill: r === c ? ORANGE : GREY }))));
    }
    case 'quaternion-sphere':
      // The projected sphere: its equator, a great circle, slerp's arc and lerp's chord, q and −q opposite.
      return svg(el('circle', { cx: 60, cy: 36, r: 28, fill: 'none', stroke: GREY, 'stroke-width': 1.5 }), el('ellipse', { cx: 60, cy: 36, rx: 28, ry: 9, fill: 'none', stroke: ZBLUE, 'stroke-width': 1 }),
        line('M 35 23 A 28 28 0 0 1 85 23', ORANGE), line('M 35 23 L 85 23', '#e6e9ee', 1.5), dot(35, 23, BLUE), dot(85, 23, PURPLE), dot(85, 49, PURPLE, 3), dot(60, 9, '#f0c419', 3));
    case 'keyframes':
      return svg(line('M 8 56 L 112 56', GREY, 1.5), ...[16, 48, 80, 106].map((x) => el('path', { d: `M ${x} 48 L ${x + 6} 56 L ${x} 64 L ${x - 6} 56 Z`, fill: '#e6e9ee' })), line('M 16 36 C 30 6, 60 40, 80 18 S 100 30, 106 26', ORANGE), plane(62, 26, 10, 0.9));
    case 'mocap': {
      // A walking figure: head, spine, two arms and two legs mid-stride, and the hips' trail.
      return svg(
        line('M 14 66 Q 60 58 106 66', GREY, 1.5, '3 3'),
        dot(60, 10, '#e6e9ee', 5),
        line('M 60 16 L 60 38', '#c8ccd6', 3),
        line('M 60 22 L 48 34 L 44 44', BLUE, 2.5), line('M 60 22 L 72 32 L 80 40', ORANGE, 2.5),
        line('M 60 38 L 50 52 L 44 64', BLUE, 2.5), line('M 60 38 L 70 50 L 78 62', ORANGE, 2.5),
        ...[[60, 22], [60, 38], [48, 34], [72, 32], [50, 52], [70, 50]].map(([x, y]) => dot(x!, y!, '#f0c419', 2.5)),
      );
    }
    case 'particles': {
      // A fountain: sparks thrown up in a cone, falling back in arcs.
      const sparks: SVGElement[] = [];
      for (let k = 0; k < 7; k++) {
        const dx = (k - 3) * 9;
        sparks.push(line(`M 60 64 Q ${60 + dx} ${10 + Math.abs(k - 3) * 4} ${60 + 2 * dx} 64`, k % 2 ? ORANGE : '#f0c419', 1.5, '2 4'));
        sparks.push(dot(60 + dx * 1.4, 22 + Math.abs(k - 3) * 6, k % 2 ? ORANGE : '#f0c419', 2));
      }
      return svg(line('M 8 66 L 112 66', GREY, 1.5), ...sparks);
    }
    case 'rigid-body': {
      // A tumbling box: a cube drawn twice, turned, with its spin arrow.
      const box = (x: number, y: number, deg: number, opacity: number) => {
        const g = el('g', { transform: `translate(${x} ${y}) rotate(${deg})`, opacity });
        g.append(el('rect', { x: -12, y: -18, width: 24, height: 36, fill: '#8c99ad', stroke: '#c8ccd6', 'stroke-width': 1.5 }), line('M -12 -18 L -4 -24 L 20 -24 L 12 -18', '#c8ccd6', 1.5));
        return g;
      };
      return svg(box(36, 40, -20, 0.45), box(80, 36, 30, 1), line('M 62 10 A 22 8 0 1 1 98 10', GREEN, 2), line('M 94 6 L 98 10 L 92 13', GREEN, 2));
    }
    case 'elastic': {
      // A cloth hanging from two pinned corners: a sagging grid of springs.
      const rows: SVGElement[] = [];
      for (let r = 0; r <= 4; r++) rows.push(line(`M 20 ${12 + 12 * r} Q 60 ${24 + 16 * r} 100 ${12 + 12 * r}`, r === 0 ? BLUE : '#8c99ad', r === 0 ? 2.5 : 1.5));
      for (let c = 0; c <= 4; c++) rows.push(line(`M ${20 + 20 * c} 12 L ${20 + 20 * c + (c - 2) * 2} 62`, '#8c99ad', 1));
      return svg(...rows, dot(20, 12, RED, 3.5), dot(100, 12, RED, 3.5));
    }
    case 'dynamics':
      // A double pendulum: two rods, the joints, and the tip's trace.
      return svg(line('M 40 8 L 80 8', GREY, 2), line('M 60 8 L 38 34', '#c8ccd6', 4), line('M 38 34 L 54 60', '#c8ccd6', 4), dot(60, 8, '#f0c419'), dot(38, 34, '#f0c419'), dot(54, 60, ORANGE, 3.5), line('M 54 60 C 74 70, 100 52, 96 30 S 70 20, 66 40', ORANGE, 1.5, '3 3'));
    case 'kinematics':
      // An arm of bones reaching its target: the chain, its joints and the target.
      return svg(line('M 14 64 L 38 44 L 66 40 L 88 20', '#c8ccd6', 4), ...[[14, 64], [38, 44], [66, 40]].map(([x, y]) => dot(x!, y!, '#f0c419', 3.5)), dot(92, 16, '#f0c419', 6), line('M 14 64 L 40 60 L 64 56 L 86 42', PURPLE, 1.5, '3 3'));
    case 'sky': {
      // The sun's arc over the horizon through its keys, a cloud, and the cloud's shadow on the ground.
      const keys = [[14, 62], [34, 30], [60, 16], [86, 30], [106, 62]].map(([x, y]) => dot(x!, y!, '#f0c419', 2.5));
      const cloud = ['M 40 44 a 8 8 0 0 1 14 -6 a 10 10 0 0 1 18 2 a 7 7 0 0 1 4 12 L 44 52 a 6 6 0 0 1 -4 -8 Z'];
      return svg(
        line('M 14 62 Q 60 -8 106 62', '#f0c419', 1.5, '3 3'), ...keys, dot(86, 30, ORANGE, 6),
        el('path', { d: cloud[0]!, fill: '#dde3ec', stroke: '#c8ccd6', 'stroke-width': 1 }),
        line('M 8 66 L 112 66', GREEN, 2), line('M 30 66 L 62 66', '#1d3b12', 4),
      );
    }
    default:
      return svg();
  }
}
