// Wasm objects the page owns: each must be freed exactly once, also when the code between its creation
// and its hand-off throws (a bad argument, a refused file), or its memory stays in the module for good.

interface Owned {
  free(): void;
}

/** Runs `use(obj)` and frees `obj` afterwards, whether it returned or threw. */
export function withOwned<T extends Owned, R>(obj: T, use: (o: T) => R): R {
  try {
    return use(obj);
  } finally {
    obj.free();
  }
}

/** Runs `build(obj)` for an object that is handed on once built: frees `obj` only when `build` throws. */
export function freeOnThrow<T extends Owned, R>(obj: T, build: (o: T) => R): R {
  try {
    return build(obj);
  } catch (e) {
    obj.free();
    throw e;
  }
}
