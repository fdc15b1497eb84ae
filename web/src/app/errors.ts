// One way to turn whatever a call into wasm threw into what a student reads. A Rust panic traps as
// "RuntimeError: unreachable" (release builds abort on panic); the panic hook kept its message, and
// that message is what the page shows, with the advice to reload (a module that panicked is not to be
// trusted further).

import { fmtShort } from '../ui/numbers';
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

type Params = Record<string, string | number | undefined>;
type Text = (arg: string, p: Params) => string;

const n = (v: string | number | undefined) => (typeof v === 'number' ? fmtShort(v, 6) : String(v ?? ''));

/**
 * The page's own words for the errors that carry a `code`: the JS API's (anim-wasm's `args::fail` and
 * anim-core's `AnimError::code`), the keyframe import's and the answer reader's. An error without a code,
 * or with one not listed here, is shown with its own (English) message.
 */
const TEXTS: Record<string, { pl: Text; en: Text }> = {
  'zero-vector': { pl: (a) => `${a}: wektor ma długość zero, więc nie wyznacza kierunku`, en: (a) => `${a}: the vector has zero length, so it has no direction` },
  'zero-quaternion': { pl: (a) => `${a}: kwaternion zerowy nie ma odwrotności ani kierunku`, en: (a) => `${a}: the zero quaternion has no inverse and no direction` },
  'parallel-vectors': { pl: (a) => `${a}: kierunki są równoległe, więc nie wyznaczają płaszczyzny`, en: (a) => `${a}: the directions are parallel, so they fix no plane` },
  overflow: { pl: (a) => `${a}: obliczenie wykracza poza zakres liczb (około ±1,8e308); podaj mniejsze wartości`, en: (a) => `${a}: the computation passes the range of numbers (about ±1.8e308); give smaller values` },
  'not-finite': { pl: (a) => `${a} musi być liczbą skończoną`, en: (a) => `${a} must be a finite number` },
  'not-a-number': { pl: (a) => `${a} musi być liczbą`, en: (a) => `${a} must be a number` },
  'not-an-array': { pl: (a) => `${a} musi być tablicą liczb`, en: (a) => `${a} must be an array of numbers` },
  'wrong-length': { pl: (a, p) => `${a}: potrzeba ${n(p.expected)} liczb, jest ${n(p.actual)}`, en: (a, p) => `${a} must have ${n(p.expected)} numbers, got ${n(p.actual)}` },
  'not-a-rotation': { pl: (a, p) => `${a}: to nie jest macierz obrotu (wyznacznik ${n(p.determinant)})`, en: (a, p) => `${a}: the matrix is not a rotation (determinant ${n(p.determinant)})` },
  'empty-interval': { pl: (_a, p) => `przedział [${n(p.u0)}, ${n(p.u1)}] jest pusty: u₁ musi być większe od u₀`, en: (_a, p) => `the interval [${n(p.u0)}, ${n(p.u1)}] is empty: u₁ must be greater than u₀` },
  'out-of-range': { pl: (a, p) => `${a} = ${n(p.value)} leży poza ${n(p.range)}`, en: (a, p) => `${a} = ${n(p.value)} is outside ${n(p.range)}` },
  unreadable: { pl: (_a, p) => `nie rozumiem „${n(p.text)}”`, en: (_a, p) => `cannot read “${n(p.text)}”` },
  'json-too-large': { pl: (_a, p) => `tekst ma ${n(p.length)} znaków, więcej niż ${n(p.max)}`, en: (_a, p) => `the text has ${n(p.length)} characters, more than ${n(p.max)}` },
  'json-file-too-large': { pl: (_a, p) => `plik ma ${n(p.length)} bajtów, więcej niż ${n(p.max)}`, en: (_a, p) => `the file has ${n(p.length)} bytes, more than ${n(p.max)}` },
  'json-syntax': { pl: () => 'to nie jest poprawny JSON', en: () => 'this is not valid JSON' },
  'json-not-object': { pl: () => 'oczekiwano obiektu JSON', en: () => 'expected a JSON object' },
  'json-format': { pl: () => 'pole format musi mieć wartość "animation-basics-keyframes"', en: () => 'format must be "animation-basics-keyframes"' },
  'json-choice': { pl: (_a, p) => `pole ${n(p.what)} musi być jedną z wartości: ${n(p.values)}`, en: (_a, p) => `${n(p.what)} must be one of ${n(p.values)}` },
  'json-duration': { pl: () => 'duration musi być liczbą z przedziału (0, 600]', en: () => 'duration must be a number in (0, 600]' },
  'json-keys': { pl: () => 'keys musi być tablicą od 1 do 100 kluczy', en: () => 'keys must be an array of 1 to 100 keys' },
  'json-key-object': { pl: (_a, p) => `${n(p.what)} musi być obiektem`, en: (_a, p) => `${n(p.what)} must be an object` },
  'json-key-time': { pl: (_a, p) => `${n(p.what)} musi być liczbą skończoną`, en: (_a, p) => `${n(p.what)} must be a finite number` },
  'json-triple': { pl: (_a, p) => `${n(p.what)} musi być tablicą 3 liczb skończonych`, en: (_a, p) => `${n(p.what)} must be an array of 3 finite numbers` },
  'json-times-distinct': { pl: () => 'czasy kluczy muszą być różne', en: () => 'key times must all differ' },
};

/** What to show for an error in the page's language: its code's text where it has one, else its message. */
export function errorText(e: unknown, lang: Lang): string {
  const err = e as { code?: unknown; argument?: unknown; params?: unknown; message?: unknown };
  const text = typeof err?.code === 'string' ? TEXTS[err.code] : undefined;
  if (text) return text[lang](typeof err.argument === 'string' ? err.argument : '', (err.params ?? {}) as Params);
  return e instanceof Error ? e.message : String(e);
}
