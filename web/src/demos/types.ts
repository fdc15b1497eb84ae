// What a demo module gets from the page and gives back.

import type { Backend, MathApi } from '../app/runtime';
import type { PageParams } from '../app/params';
import type { StringKey } from '../app/i18n';

export interface DemoContext {
  /** The demo's root element; it carries `data-ready="true"` once the first frame is drawn. */
  root: HTMLElement;
  page: PageParams;
  math: MathApi;
  /** The backends the 3D views try, in order. */
  backends: readonly Backend[];
  /** Writes the demo's state into the URL (replacing the history entry). */
  setUrlState(state: Record<string, string>): void;
  /** Tells the page (and tests) that the first frame is on screen. */
  markReady(): void;
}

export interface DemoInfo {
  id: string;
  title: StringKey;
  card: StringKey;
  /** The lecture's slides it makes live. */
  slides: string;
  /** Loads the demo's module only when it is opened. */
  load(): Promise<{ mount(ctx: DemoContext): Promise<void> }>;
}
