// Every 3D view on the page, for the fault-injection and long-session tests (`playground.views`): a module of its own so
// that the page's entry can name the list without loading the renderer's code.

/** What the tests may do to a view: lose its GPU as a driver reset would; draw a frame now; find a point on screen. */
export interface TestHooks {
  loseForTests(): void;
  /** Draws the current scene at once (not on the next animation frame); the frames presented so far. */
  drawNowForTests(): number;
  /** Whether the GPU has finished every frame submitted so far (a burst-driving test yields until it has). */
  gpuIdleForTests(): boolean;
  /** Where world point `p` is on the page (client pixels), for a test that drags a handle; null before the renderer runs. */
  clientPointForTests(p: readonly number[]): { x: number; y: number } | null;
}

export const VIEWS: TestHooks[] = [];
