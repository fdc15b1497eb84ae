// One way to turn whatever a call into wasm threw into what a student reads. A Rust panic traps as
// "RuntimeError: unreachable" (release builds abort on panic); the panic hook kept its message, and
// that message is what the page shows, with the advice to reload (a module that panicked is not to be
// trusted further).

import { t, type Lang } from './i18n';

/** The text for an error caught where the page calls into wasm; `panic` is the module's `lastPanic()`. */
export function describeError(e: unknown, lang: Lang, panic: string | undefined): string {
  const trapped = typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError;
  if (trapped || panic) {
    const what = panic ?? (e instanceof Error ? e.message : String(e));
    return `${t(lang, 'panicBody')}\n${what}`;
  }
  return e instanceof Error ? e.message : String(e);
}
