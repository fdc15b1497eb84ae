// The demos, in the lecture's order. Each module is loaded only when its demo is opened.

import type { DemoInfo } from './types';

export const DEMOS: readonly DemoInfo[] = [
  { id: 'slerp', title: 'slerpTitle', card: 'demoSlerpCard', load: () => import('./slerp/index') },
];

export function findDemo(id: string): DemoInfo | undefined {
  return DEMOS.find((d) => d.id === id);
}
