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

/** "line L, column C: " of a BVH error (nothing for a clip built from parts, line 0). */
function at(p: Params, lang: 'pl' | 'en'): string {
  if (!p.line) return '';
  return lang === 'pl' ? `wiersz ${n(p.line)}, kolumna ${n(p.column)}: ` : `line ${n(p.line)}, column ${n(p.column)}: `;
}

/** What the BVH reader expected, in Polish (its keywords stay as the file writes them). */
function expectedPl(v: Params[string]): string {
  const words: Record<string, string> = {
    'a number': 'liczby', 'a joint name': 'nazwy stawu', 'the end of the line': 'końca wiersza', 'a channel count': 'liczby kanałów',
    'a channel count from 0 to 6': 'liczby kanałów od 0 do 6', 'a frame count': 'liczby klatek', 'a frame time': 'czasu klatki',
    'a channel name': 'nazwy kanału', 'ROOT or MOTION': 'ROOT albo MOTION', 'JOINT, End Site or }': 'JOINT, End Site albo }',
  };
  const s = String(v ?? '');
  return words[s] ?? s;
}


/**
 * The page's own words for the errors that carry a `code`: the JS API's (anim-wasm's `args::fail` and
 * anim-core's `AnimError::code`), the keyframe import's and the answer reader's. An error without a code,
 * or with one not listed here, is shown with its own (English) message.
 */
const TEXTS: Record<string, { pl: Text; en: Text }> = {
  'zero-vector': { pl: (a) => `${a}: wektor ma długość zero, więc nie wyznacza kierunku`, en: (a) => `${a}: the vector has zero length, so it has no direction` },
  'zero-quaternion': { pl: (a) => `${a}: kwaternion zerowy nie ma odwrotności ani kierunku`, en: (a) => `${a}: the zero quaternion has no inverse and no direction` },
  'parallel-vectors': { pl: (a) => `${a}: kierunki są równoległe, więc nie wyznaczają płaszczyzny`, en: (a) => `${a}: the directions are parallel, so they fix no plane` },
  diverged: { pl: (a, p) => `${a}: ruch przestał być skończony w kroku ${n(p.step)}; zmniejsz krok czasowy`, en: (a, p) => `${a}: the motion stopped being finite at step ${n(p.step)}; make the time step smaller` },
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
  'file-too-large': { pl: (_a, p) => `plik ma ${n(p.length)} bajtów, więcej niż ${n(p.max)}`, en: (_a, p) => `the file has ${n(p.length)} bytes, more than ${n(p.max)}` },
  'not-a-string': { pl: (a) => `${a} musi być tekstem`, en: (a) => `${a} must be a string` },
  'gltf-syntax': { pl: () => 'to nie jest ani JSON glTF, ani plik .glb', en: () => 'this is neither glTF JSON nor a .glb file' },
  'gltf-version': { pl: () => 'czytany jest tylko glTF 2.0 (asset.version musi być "2.0")', en: () => 'only glTF 2.0 is read (asset.version must be "2.0")' },
  'gltf-no-animation': { pl: () => 'plik nie ma animacji położenia ani obrotu węzła', en: () => 'the file has no animation of a node’s translation or rotation' },
  'gltf-accessor': { pl: (_a, p) => `akcesor ${n(p.index)} jest błędny (${n(p.why)})`, en: (_a, p) => `accessor ${n(p.index)} is bad (${n(p.why)})` },
  'gltf-buffer': { pl: () => 'bufor pliku jest uszkodzony albo go brak', en: () => 'a buffer of the file is damaged or missing' },
  'gltf-external': { pl: () => 'plik odwołuje się do innych plików: zapisz go z osadzonymi buforami albo jako .glb', en: () => 'the file refers to other files: save it with embedded buffers, or as .glb' },
  'gltf-interpolation': { pl: (_a, p) => `nieznana interpolacja ${n(p.what)}`, en: (_a, p) => `unknown interpolation ${n(p.what)}` },
  'gltf-keys': { pl: (_a, p) => `więcej niż ${n(p.max)} kluczy`, en: (_a, p) => `more than ${n(p.max)} keys` },
  'gltf-times': { pl: () => 'czasy kluczy muszą rosnąć i być wspólne dla położenia i obrotu', en: () => 'key times must increase, and be shared by translation and rotation' },
  'bvh-expected': { pl: (_a, p) => `${at(p, 'pl')}oczekiwano ${expectedPl(p.expected)}, jest ${p.found === 'end of file' ? 'koniec pliku' : n(p.found)}`, en: (_a, p) => `${at(p, 'en')}expected ${n(p.expected)}, found ${n(p.found)}` },
  'bvh-unknown-channel': { pl: (_a, p) => `${at(p, 'pl')}nieznany kanał „${n(p.found)}” (dozwolone: Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation)`, en: (_a, p) => `${at(p, 'en')}unknown channel “${n(p.found)}” (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)` },
  'bvh-not-a-number': { pl: (_a, p) => `${at(p, 'pl')}oczekiwano liczby (w granicach ±1e12), jest „${n(p.found)}”`, en: (_a, p) => `${at(p, 'en')}expected a number (within ±1e12), found “${n(p.found)}”` },
  'bvh-wrong-count': { pl: (_a, p) => `${at(p, 'pl')}w wierszu jest ${n(p.count)} wartości, a kanały hierarchii wymagają ${n(p.expected)}`, en: (_a, p) => `${at(p, 'en')}the row has ${n(p.count)} values, the hierarchy’s channels need ${n(p.expected)}` },
  'bvh-no-motion': { pl: () => 'plik kończy się bez sekcji MOTION', en: () => 'the file ends without a MOTION section' },
  'bvh-unbalanced': { pl: (_a, p) => `${at(p, 'pl')}nawiasy klamrowe nie tworzą par`, en: (_a, p) => `${at(p, 'en')}unbalanced braces` },
  'bvh-too-many-joints': { pl: (_a, p) => `więcej niż ${n(p.max)} stawów`, en: (_a, p) => `more than ${n(p.max)} joints` },
  'bvh-too-many-frames': { pl: (_a, p) => `więcej niż ${n(p.max)} klatek (lub wartości) ruchu`, en: (_a, p) => `more than ${n(p.max)} frames (or values) of motion` },
  'bvh-frame-count': { pl: (_a, p) => `${at(p, 'pl')}„Frames:” podaje ${n(p.expected)}, a plik ma ${n(p.count)} wierszy ruchu`, en: (_a, p) => `${at(p, 'en')}Frames: says ${n(p.expected)}, the file has ${n(p.count)} rows of motion` },
  'bvh-hierarchy': { pl: (_a, p) => `${at(p, 'pl')}hierarchia nie jest drzewem albo kanał powtarza się`, en: (_a, p) => `${at(p, 'en')}the hierarchy is not a tree, or a channel is listed twice` },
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
