// Every 3D view on the page, for the fault-injection tests (`playground.views`): a module of its own so
// that the page's entry can name the list without loading the renderer's code.

/** What the tests may do to a view: lose its GPU as a driver reset would. */
export interface FaultTarget {
  loseForTests(): void;
}

export const VIEWS: FaultTarget[] = [];
