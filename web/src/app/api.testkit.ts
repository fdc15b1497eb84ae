// Shared by the JS API's tests: what a call threw, and whether a thrown value keeps the API's contract for
// errors (an Error whose message starts with the argument it names, never a trap).

/** What `f` threw (the test fails if it did not). */
export function thrown(f: () => unknown): { argument?: string; code?: string; message: string } {
  try {
    f();
  } catch (e) {
    return e as { argument?: string; code?: string; message: string };
  }
  throw new Error('did not throw');
}

/** Why `e` breaks the contract for errors, or null when it keeps it. */
export function named(e: unknown): string | null {
  if (e instanceof WebAssembly.RuntimeError) return `trapped: ${e.message}`;
  if (!(e instanceof Error)) return `threw a non-Error ${String(e)}`;
  const name = (e as Error & { argument?: unknown }).argument;
  if (typeof name !== 'string' || !e.message.startsWith(name)) return `an Error that names no argument: ${e.message}`;
  return null;
}
