// Line plots on a 2D canvas: axes with ticks, several series, markers, a cursor, draggable handles.
// Drawing only: the numbers come from the demo (and through it from anim-core). Handles move by pointer
// or by keyboard (the plot is focusable: Enter picks the next handle, arrows move it, Shift ten times as
// far), each keyboard move announced in a polite live region.

import { LiveRegion } from './live';
import { fmtShort } from './numbers';
import { prepare2d } from './canvas2d';

/** Words of the keyboard help and announcements, in the page's language (`pl` or `en`). */
const WORDS = {
  pl: { keys: 'Enter: następny uchwyt, strzałki: przesunięcie, z Shift dziesięć razy dalej.', handle: 'uchwyt' },
  en: { keys: 'Enter: next handle, arrows: move it, with Shift ten times as far.', handle: 'handle' },
} as const;

export interface Series {
  xs: ArrayLike<number>;
  ys: ArrayLike<number>;
  color: string;
  label?: string;
  width?: number;
  dash?: number[];
}

export interface Marker {
  x: number;
  y: number;
  color: string;
  label?: string;
  /** A handle the student can drag (drawn larger, with a ring). */
  handle?: string;
}

export interface PlotSpec {
  x: [number, number];
  y: [number, number];
  xLabel?: string;
  yLabel?: string;
  series: Series[];
  markers?: Marker[];
  /** Vertical line at this x. */
  cursor?: number;
  /** Arrows from (x, y) by (dx, dy), in data units; a `handle` arrow is dragged by its tip. */
  arrows?: { x: number; y: number; dx: number; dy: number; color: string; handle?: string; label?: string }[];
}

const PAD = { l: 44, r: 12, t: 12, b: 30 };

/** The decimals that tell `ticks`' labels apart: the fewest (at least 3 where they suffice, as the labels
 * always had) that write their step exactly, so that 0.00025 steps do not all print as 0.000. */
export function tickDigits(values: readonly number[]): number {
  if (values.length < 2) return 3;
  const step = Math.abs(values[1]! - values[0]!);
  for (let d = 0; d <= 12; d++) {
    const scaled = step * 10 ** d;
    if (Math.abs(scaled - Math.round(scaled)) < 1e-6 * Math.max(1, scaled)) return Math.max(3, d);
  }
  return 12;
}

/** "Nice" tick values in [lo, hi]: about `n` of them, at steps of 1, 2, 2.5 or 5 times a power of ten. */
export function ticks(lo: number, hi: number, n = 5): number[] {
  const span = hi - lo;
  if (!(span > 0)) return [lo];
  const step0 = span / n;
  const mag = 10 ** Math.floor(Math.log10(step0));
  const step = [1, 2, 2.5, 5, 10].map((k) => k * mag).find((s) => s >= step0) ?? step0;
  const out: number[] = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step) out.push(Math.abs(v) < 1e-12 ? 0 : v);
  return out;
}

/** A plot bound to a canvas; `draw(spec)` redraws; handles report drags in data coordinates. */
export class Plot {
  private spec: PlotSpec | null = null;
  private dragging: string | null = null;
  /** The handle the keyboard moves (shown with a ring while the plot has focus). */
  private selected: string | null = null;
  private live: LiveRegion | null = null;

  constructor(
    readonly canvas: HTMLCanvasElement,
    private readonly onDrag?: (handle: string, x: number, y: number) => void,
    private readonly lang: 'pl' | 'en' = 'en',
  ) {
    new ResizeObserver(() => this.spec && this.draw(this.spec)).observe(canvas);
    if (onDrag) {
      this.bindDrag();
      this.bindKeys();
    }
  }

  private toPx(spec: PlotSpec, w: number, h: number) {
    const sx = (x: number) => PAD.l + ((x - spec.x[0]) / (spec.x[1] - spec.x[0])) * (w - PAD.l - PAD.r);
    const sy = (y: number) => h - PAD.b - ((y - spec.y[0]) / (spec.y[1] - spec.y[0])) * (h - PAD.t - PAD.b);
    const ix = (px: number) => spec.x[0] + ((px - PAD.l) / (w - PAD.l - PAD.r)) * (spec.x[1] - spec.x[0]);
    const iy = (py: number) => spec.y[0] + ((h - PAD.b - py) / (h - PAD.t - PAD.b)) * (spec.y[1] - spec.y[0]);
    return { sx, sy, ix, iy };
  }

  draw(spec: PlotSpec): void {
    this.spec = spec;
    const canvas = prepare2d(this.canvas);
    if (!canvas) return;
    const { g, w, h } = canvas;
    const { sx, sy } = this.toPx(spec, w, h);
    // Forced colours (high contrast): the system's text colour for every line and word the palette would
    // draw in greys, on whatever background the system chose.
    const forced = typeof matchMedia === 'function' && matchMedia('(forced-colors: active)').matches;
    const ink = forced ? getComputedStyle(this.canvas).color : '#e6e9ee';
    const muted = forced ? ink : '#9aa4b2';
    const gridLine = forced ? ink : '#2a313c';
    const axis = forced ? ink : '#5b6472';
    // Where each handle is drawn (CSS px from the canvas's top left), for tests and tools that drag them.
    if (this.onDrag) {
      this.canvas.dataset.handles = JSON.stringify(Object.fromEntries(this.handles().map((hd) => [hd.id, [Math.round(sx(hd.x)), Math.round(sy(hd.y))]])));
    }
    g.font = '11px system-ui, sans-serif';
    g.strokeStyle = gridLine;
    g.fillStyle = muted;
    g.lineWidth = 1;
    const xTicks = ticks(spec.x[0], spec.x[1]);
    const yTicks = ticks(spec.y[0], spec.y[1]);
    const [xDigits, yDigits] = [tickDigits(xTicks), tickDigits(yTicks)];
    for (const t of xTicks) {
      g.beginPath(); g.moveTo(sx(t), PAD.t); g.lineTo(sx(t), h - PAD.b); g.stroke();
      g.textAlign = 'center'; g.fillText(fmtShort(t, xDigits), sx(t), h - PAD.b + 14);
    }
    for (const t of yTicks) {
      g.beginPath(); g.moveTo(PAD.l, sy(t)); g.lineTo(w - PAD.r, sy(t)); g.stroke();
      g.textAlign = 'right'; g.fillText(fmtShort(t, yDigits), PAD.l - 5, sy(t) + 4);
    }
    g.strokeStyle = axis;
    if (spec.y[0] < 0 && spec.y[1] > 0) { g.beginPath(); g.moveTo(PAD.l, sy(0)); g.lineTo(w - PAD.r, sy(0)); g.stroke(); }
    if (spec.xLabel) { g.textAlign = 'right'; g.fillText(spec.xLabel, w - PAD.r, h - 3); }
    if (spec.yLabel) { g.textAlign = 'left'; g.fillText(spec.yLabel, 4, 10); }
    g.save();
    g.beginPath(); g.rect(PAD.l, PAD.t, w - PAD.l - PAD.r, h - PAD.t - PAD.b); g.clip();
    for (const s of spec.series) {
      g.strokeStyle = s.color; g.lineWidth = s.width ?? 2; g.setLineDash(s.dash ?? []);
      g.beginPath();
      for (let i = 0; i < s.xs.length; i++) {
        const X = sx(s.xs[i]!), Y = sy(s.ys[i]!);
        if (i === 0) g.moveTo(X, Y); else g.lineTo(X, Y);
      }
      g.stroke();
    }
    g.setLineDash([]);
    if (spec.cursor !== undefined) {
      g.strokeStyle = '#f08c1a'; g.lineWidth = 1;
      g.beginPath(); g.moveTo(sx(spec.cursor), PAD.t); g.lineTo(sx(spec.cursor), h - PAD.b); g.stroke();
    }
    for (const a of spec.arrows ?? []) {
      const x0 = sx(a.x), y0 = sy(a.y), x1 = sx(a.x + a.dx), y1 = sy(a.y + a.dy);
      g.strokeStyle = g.fillStyle = a.color; g.lineWidth = 2;
      g.beginPath(); g.moveTo(x0, y0); g.lineTo(x1, y1); g.stroke();
      const ang = Math.atan2(y1 - y0, x1 - x0);
      g.beginPath(); g.moveTo(x1, y1);
      g.lineTo(x1 - 9 * Math.cos(ang - 0.4), y1 - 9 * Math.sin(ang - 0.4));
      g.lineTo(x1 - 9 * Math.cos(ang + 0.4), y1 - 9 * Math.sin(ang + 0.4)); g.fill();
      if (a.handle) { g.beginPath(); g.arc(x1, y1, 7, 0, 2 * Math.PI); g.stroke(); }
    }
    const focused = this.onDrag && document.activeElement === this.canvas;
    const picked = focused ? this.handles().find((hd) => hd.id === this.selected) : undefined;
    if (picked) {
      g.strokeStyle = '#f08c1a'; g.lineWidth = 2.5;
      g.beginPath(); g.arc(sx(picked.x), sy(picked.y), 12, 0, 2 * Math.PI); g.stroke();
    }
    for (const m of spec.markers ?? []) {
      g.fillStyle = m.color;
      g.beginPath(); g.arc(sx(m.x), sy(m.y), m.handle ? 6 : 4, 0, 2 * Math.PI); g.fill();
      if (m.handle) { g.strokeStyle = ink; g.lineWidth = 1.5; g.beginPath(); g.arc(sx(m.x), sy(m.y), 9, 0, 2 * Math.PI); g.stroke(); }
      if (m.label) { g.fillStyle = ink; g.textAlign = 'left'; g.fillText(m.label, sx(m.x) + 8, sy(m.y) - 8); }
    }
    g.restore();
    let lx = PAD.l + 6;
    for (const s of spec.series.filter((s) => s.label)) {
      g.fillStyle = s.color; g.fillRect(lx, PAD.t + 4, 14, 3);
      g.fillStyle = ink; g.textAlign = 'left'; g.fillText(s.label!, lx + 18, PAD.t + 9);
      lx += 26 + g.measureText(s.label!).width;
    }
  }

  private handles(): { id: string; label: string; x: number; y: number }[] {
    const s = this.spec;
    if (!s) return [];
    return [
      ...(s.markers ?? []).filter((m) => m.handle).map((m) => ({ id: m.handle!, label: m.label ?? m.handle!, x: m.x, y: m.y })),
      ...(s.arrows ?? []).filter((a) => a.handle).map((a) => ({ id: a.handle!, label: a.label ?? a.handle!, x: a.x + a.dx, y: a.y + a.dy })),
    ];
  }

  /** Where the keyboard's handle is, announced: "p₁ (handle 3 of 4): u = 0.33, 1.2". */
  private announce(extra = ''): void {
    const all = this.handles();
    const i = all.findIndex((hd) => hd.id === this.selected);
    const hd = all[i];
    if (!hd || !this.spec) return;
    if (!this.live) {
      this.live = new LiveRegion({ 'data-value': 'plot-announcement' });
      this.canvas.after(this.live.element);
    }
    const x = `${this.spec.xLabel ?? 'x'} = ${fmtShort(hd.x)}`;
    const y = `${this.spec.yLabel ?? 'y'} = ${fmtShort(hd.y)}`;
    this.live.set(`${hd.label} (${WORDS[this.lang].handle} ${i + 1}/${all.length}): ${x}, ${y}.${extra ? ` ${extra}` : ''}`);
  }

  private bindKeys(): void {
    const c = this.canvas;
    c.tabIndex = 0;
    c.setAttribute('role', 'application');
    c.setAttribute('aria-roledescription', this.lang === 'pl' ? 'wykres z uchwytami' : 'plot with handles');
    c.setAttribute('aria-keyshortcuts', 'Enter ArrowLeft ArrowRight ArrowUp ArrowDown');
    const redraw = () => this.spec && this.draw(this.spec);
    c.addEventListener('focus', () => {
      this.selected ??= this.handles()[0]?.id ?? null;
      redraw();
      this.announce(WORDS[this.lang].keys);
    });
    c.addEventListener('blur', redraw);
    c.addEventListener('keydown', (e) => {
      if (!this.spec) return;
      const all = this.handles();
      if (all.length === 0) return;
      if (e.key === 'Enter' || e.key === ' ') {
        e.preventDefault();
        const i = all.findIndex((hd) => hd.id === this.selected);
        this.selected = all[(i + (e.shiftKey ? all.length - 1 : 1)) % all.length]!.id;
        redraw();
        this.announce();
        return;
      }
      const dir = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[e.key];
      const hd = all.find((x) => x.id === this.selected);
      if (!dir || !hd) return;
      e.preventDefault();
      // One step is a hundredth of the axis (Shift: a tenth), in data units, as a drag by that much would be.
      const k = e.shiftKey ? 0.1 : 0.01;
      const [x0, x1] = this.spec.x, [y0, y1] = this.spec.y;
      this.onDrag?.(hd.id, hd.x + dir[0]! * k * (x1 - x0), hd.y + dir[1]! * k * (y1 - y0));
      this.announce();
    });
  }

  private bindDrag(): void {
    const c = this.canvas;
    c.style.touchAction = 'none';
    const local = (e: PointerEvent) => {
      const r = c.getBoundingClientRect();
      return { px: e.clientX - r.left, py: e.clientY - r.top };
    };
    c.addEventListener('pointerdown', (e) => {
      if (!this.spec) return;
      const { px, py } = local(e);
      const { sx, sy } = this.toPx(this.spec, c.clientWidth, c.clientHeight);
      let best: string | null = null, bestD = 16;
      for (const hnd of this.handles()) {
        const d = Math.hypot(sx(hnd.x) - px, sy(hnd.y) - py);
        if (d < bestD) { best = hnd.id; bestD = d; }
      }
      if (best) { this.dragging = best; c.setPointerCapture(e.pointerId); e.preventDefault(); }
    });
    c.addEventListener('pointermove', (e) => {
      if (!this.dragging || !this.spec) return;
      const { px, py } = local(e);
      const { ix, iy } = this.toPx(this.spec, c.clientWidth, c.clientHeight);
      this.onDrag?.(this.dragging, ix(px), iy(py));
    });
    const end = () => (this.dragging = null);
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
  }
}
