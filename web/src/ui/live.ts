// A polite live region: text a screen reader announces when the page is idle, throttled so that a demo
// that plays, or a handle moved key by key, does not chatter. Only the latest text is announced.

import { h } from './dom';

/** The shortest time between two announcements, in milliseconds. */
export const LIVE_INTERVAL_MS = 1500;

export class LiveRegion {
  private shown = '';
  private pending: string | (() => string) | null = null;
  private last = -Infinity;
  private timer: ReturnType<typeof setTimeout> | null = null;

  /**
   * `element`: where the text goes; by default a new visually hidden `<p aria-live="polite">` with `attrs`,
   * to be put in the page.
   */
  constructor(
    attrs: Record<string, string> = {},
    readonly element: HTMLElement = h('p', { class: 'sr-only', 'aria-live': 'polite', 'aria-atomic': 'true', ...attrs }),
  ) {}

  /**
   * Announces `text` now, or when the interval since the last announcement has passed (the latest text
   * wins). `text` may be a function: it is then called only when an announcement is due, so that a caller
   * that sets it every frame (the 3D view while a demo plays) builds the words at most once an interval.
   */
  set(text: string | (() => string), now = performance.now()): void {
    if (text === this.shown && this.timer === null) return;
    this.pending = text;
    const wait = this.last + LIVE_INTERVAL_MS - now;
    if (wait <= 0) this.flush(now);
    else this.timer ??= setTimeout(() => this.flush(performance.now()), wait);
  }

  private flush(now: number): void {
    this.timer = null;
    const text = typeof this.pending === 'function' ? this.pending() : this.pending;
    this.pending = null;
    if (text === null || text === this.shown) return;
    this.shown = text;
    this.last = now;
    this.element.textContent = text;
  }
}
