// One way to turn whatever a call into wasm threw into what a student reads. A Rust panic traps as
// "RuntimeError: unreachable" (release builds abort on panic); the panic hook kept its message, and
// that message is what the page shows, with the advice to reload (a module that panicked is not to be
// trusted further).

import { fmtShort, pluralFormIn } from '../ui/numbers';
import { t, type Lang } from './i18n';

/**
 * The text for an error caught where the page calls into wasm; `panic` is the module's `lastPanic()`. An
 * error with a code is said in the page's language (`errorText`), one without in its own words.
 */
export function describeError(e: unknown, lang: Lang, panic: string | undefined): string {
  const trapped = typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError;
  if (trapped || panic) {
    const what = panic ?? (e instanceof Error ? e.message : String(e));
    return `${t(lang, 'panicBody')}\n${what}`;
  }
  return errorText(e, lang);
}

type Params = Record<string, string | number | undefined>;
/** An error's text from its argument's name, its parameters and (for the GPU's errors) its own message. */
type Text = (arg: string, p: Params, message: string) => string;

const n = (v: string | number | undefined) => (typeof v === 'number' ? fmtShort(v, 6) : String(v ?? ''));

/** The range an `out-of-range` error names: its text, or `[min, max]` from its bounds (a semicolon between
 * them in Polish, whose numbers have decimal commas). */
const range = (p: Params, lang: 'pl' | 'en') =>
  p.range !== undefined ? (lang === 'pl' ? rangePl(String(p.range)) : n(p.range)) : `[${n(p.min)}${lang === 'pl' ? ';' : ','} ${n(p.max)}]`;

/** The ranges anim-core states in words, in Polish. */
const RANGES_PL: Record<string, string> = {
  'a block within the box': 'blok mieszczący się w pudle',
  'a point index': 'indeks punktu',
  'point indices': 'indeksy punktów',
  'a positive rest length': 'dodatnią długość spoczynkową',
  'at most the sum of the other two moments': 'co najwyżej sumę dwóch pozostałych momentów',
  'finite numbers': 'liczby skończone',
  "the flock's own perception and box": 'zasięg widzenia i pudło tego stada',
  "the fluid's own radius and box": 'promień i pudło tej cieczy',
  'joints with a parent': 'przeguby mające przegub nadrzędny',
  '1 (a pendulum)': '1 (wahadło)',
  'a child at a distance from the joint': 'przegub potomny w pewnej odległości od przegubu',
  'a child of the joint': 'przegub potomny tego przegubu',
  'names of which at least one is matched': 'nazwy, z których choć jedna zostaje dopasowana',
  "a target joint's index": 'indeks stawu docelowego',
  "a source joint's index": 'indeks stawu nagrania',
  'a joint index below the transforms given': 'indeks przegubu mniejszy od liczby podanych przekształceń',
  'a joint index': 'indeks przegubu',
  'a positive sum for every vertex': 'dodatnią sumę dla każdego wierzchołka',
  'a skeleton with at least one bone': 'szkielet z co najmniej jedną kością',
  'a vertex index': 'indeks wierzchołka',
  "an earlier joint's index": 'indeks wcześniejszego przegubu',
  'at most 4194304 vertices': 'co najwyżej 4194304 wierzchołki',
  finite: 'liczby skończone',
  'finite, within ±1e12': 'liczby skończone w granicach ±1e12',
  'unit quaternions (|q| = 1 to 1e-6)': 'kwaterniony jednostkowe (|q| = 1 z dokładnością 1e-6)',
};
/** The names that bound some ranges (`[0.002, radius]`), in Polish. */
const RANGE_WORDS_PL: Record<string, string> = {
  radius: 'promień',
  '2 radius': '2 promienie',
  length: 'długość',
  perception: 'zasięg widzenia',
  'lifetime min': 'najkrótszy czas życia',
  'speed min': 'najmniejsza prędkość',
  jointCount: 'liczba przegubów',
  links: 'liczba prętów',
};

/**
 * A range anim-core writes (`[0.001, 1e4]`, `(0, ∞)`, `[0, jointCount)`, or words) as Polish writes it: the
 * ends separated by a semicolon, decimal commas, the named ends and the worded ranges translated.
 */
export function rangePl(text: string): string {
  if (RANGES_PL[text]) return RANGES_PL[text]!;
  const m = text.match(/^([[(])(.*), (.*)([\])])$/);
  if (!m) return text;
  const end = (v: string) => RANGE_WORDS_PL[v] ?? v.replace(/(\d)\.(\d)/g, '$1,$2');
  return `${m[1]}${end(m[2]!)}; ${end(m[3]!)}${m[4]}`;
}

/** "line L, column C: " of a BVH error (nothing for a clip built from parts, line 0). */
function at(p: Params, lang: 'pl' | 'en'): string {
  if (!p.line) return '';
  return lang === 'pl' ? `wiersz ${n(p.line)}, kolumna ${n(p.column)}: ` : `line ${n(p.line)}, column ${n(p.column)}: `;
}

/** `count` followed by the Polish noun's form for it: `forms` is [1, 2–4, 5 and more] (liczba, liczby, liczb). */
function countPl(count: Params[string], forms: [string, string, string]): string {
  return `${n(count)} ${pluralFormIn('pl', Number(count), forms)}`;
}
const NUMBERS: [string, string, string] = ['liczba', 'liczby', 'liczb'];
const BYTES: [string, string, string] = ['bajt', 'bajty', 'bajtów'];
/** A list of quoted words (`"a", "b"`, as Rust and the JSON reader quote them) with Polish quotation marks: „a”, „b”. */
const quotedPl = (v: Params[string]): string => n(v).replace(/"([^"]*)"/g, '„$1”');
/** `count` followed by the English noun, with an `s` where the count takes the plural. */
const countEn = (count: Params[string], noun: string): string => `${n(count)} ${pluralFormIn('en', Number(count), [noun, `${noun}s`])}`;

/** `v`'s Polish text in `table`, or `v` itself (a word the table does not have is shown as given). */
function polishOr(table: Record<string, string>, v: Params[string]): string {
  const s = String(v ?? '');
  return table[s] ?? s;
}

/**
 * The reasons given in English (`why`) for refusing keys or a skeleton (anim-core) or a glTF accessor
 * (web/src/demos/keyframes/gltf.ts), in Polish.
 */
const REASONS_PL: Record<string, string> = {
  'a key time is not finite': 'czas klucza nie jest liczbą skończoną',
  'key times must be strictly increasing': 'czasy kluczy muszą ściśle rosnąć',
  'a track needs at least one key': 'ścieżka potrzebuje co najmniej jednego klucza',
  'needs 1 to 1024 joints': 'potrzeba od 1 do 1024 przegubów',
  'a parent must come before its child': 'przegub nadrzędny musi poprzedzać podrzędny',
  'the offset is not finite or beyond ±1e12': 'przesunięcie nie jest skończone albo przekracza ±1e12',
  missing: 'brak go',
  'not 32-bit floats': 'nie są to 32-bitowe liczby zmiennoprzecinkowe',
  'a bad count': 'zła liczba elementów',
  'no buffer view (sparse accessors are not read)': 'nie ma widoku bufora (akcesory rzadkie nie są czytane)',
  'its buffer is missing': 'brak jego bufora',
  'outside its buffer': 'wychodzi poza swój bufor',
  'a value is not finite': 'jedna z wartości nie jest skończona',
  count: 'liczba wartości nie pasuje do liczby czasów',
  "the file ends inside a joint (a '}' is missing)": 'plik kończy się wewnątrz stawu (brakuje „}”)',
  "a '}' with no '{' before it": '„}” bez „{” przed nim',
  'a channel is listed twice': 'kanał jest wymieniony dwa razy',
};

/** A reason of REASONS_PL in Polish; a glTF accessor's "type X, expected Y" too. */
function reasonPl(v: Params[string]): string {
  const type = String(v ?? '').match(/^type (.*), expected (.*)$/);
  return type ? `typ ${type[1]}, a potrzebny ${type[2]}` : polishOr(REASONS_PL, v);
}

/** A body record the renderer refused (`bad-scene-data`: its `problem` and numbers). */
function sceneData(a: string, p: Params, lang: 'pl' | 'en'): string {
  if (p.problem === 'length') {
    return lang === 'pl' ? `${a}: ${countPl(p.floats, NUMBERS)} to nie wielokrotność ${n(p.record)}` : `${a}: ${n(p.floats)} floats is not a multiple of ${n(p.record)}`;
  }
  if (p.problem === 'count') {
    return lang === 'pl' ? `${a}: ${countPl(p.floats, NUMBERS)}, a potrzeba ${n(p.expected)}` : `${a}: ${n(p.floats)} floats, expected ${n(p.expected)}`;
  }
  if (p.problem === 'zero-direction') {
    return lang === 'pl' ? `${a}: kierunek do światła jest zerowy` : `${a}: the direction towards the light is zero`;
  }
  if (p.problem === 'non-finite') {
    return lang === 'pl' ? `${a}: element ${n(p.record)}, liczba ${n(p.index)} nie jest skończona` : `${a}: item ${n(p.record)}, float ${n(p.index)} is not a finite number`;
  }
  return lang === 'pl' ? `${a}: ciało ${n(p.record)} ma rodzaj ${n(p.kind)}, a nie jeden z 0–${n(p.max)}` : `${a}: body ${n(p.record)} has kind ${n(p.kind)}, not one of 0–${n(p.max)}`;
}

/** What the BVH reader expected, in Polish (its keywords stay as the file writes them). */
const EXPECTED_PL: Record<string, string> = {
  'a number': 'liczby', 'a joint name': 'nazwy stawu', 'the end of the line': 'końca wiersza', 'a channel count': 'liczby kanałów',
  'a channel count from 0 to 6': 'liczby kanałów od 0 do 6', 'a frame count': 'liczby klatek', 'a frame time': 'czasu klatki',
  'a channel name': 'nazwy kanału', 'ROOT or MOTION': 'ROOT albo MOTION', 'JOINT, End Site or }': 'JOINT, End Site albo }',
};


/**
 * The page's own words for the errors that carry a `code`: the JS API's (anim-wasm's `args::fail` and
 * anim-core's `AnimError::code`), the keyframe import's and the answer reader's. Every code the Rust sources
 * emit has its text here (error-codes.test.ts reads them from the sources); an error without a code is shown
 * with its own message.
 */
const TEXTS: Record<string, { pl: Text; en: Text }> = {
  'zero-vector': { pl: (a) => `${a}: wektor ma długość zero, więc nie wyznacza kierunku`, en: (a) => `${a}: the vector has zero length, so it has no direction` },
  'zero-quaternion': { pl: (a) => `${a}: kwaternion zerowy nie ma odwrotności ani kierunku`, en: (a) => `${a}: the zero quaternion has no inverse and no direction` },
  'parallel-vectors': { pl: (a) => `${a}: kierunki są równoległe, więc nie wyznaczają płaszczyzny`, en: (a) => `${a}: the directions are parallel, so they fix no plane` },
  diverged: {
    pl: (a, p) => `${a}: ${p.method === undefined ? 'ruch' : `metoda ${String(p.method)}`} — rozbieżność w kroku ${n(p.step)} (stan przestałby być skończony); zmniejsz krok czasowy`,
    en: (a, p) => `${a}: ${p.method === undefined ? 'the motion' : `the method ${String(p.method)}`} diverged at step ${n(p.step)} (the state would stop being finite); make the time step smaller`,
  },
  overflow: { pl: (a) => `${a}: obliczenie wykracza poza zakres liczb (około ±1,8e308); podaj mniejsze wartości`, en: (a) => `${a}: the computation passes the range of numbers (about ±1.8e308); give smaller values` },
  'not-finite': { pl: (a) => `${a} musi być liczbą skończoną`, en: (a) => `${a} must be a finite number` },
  'not-a-number': { pl: (a) => `${a} musi być liczbą`, en: (a) => `${a} must be a number` },
  'not-an-array': { pl: (a) => `${a} musi być tablicą liczb`, en: (a) => `${a} must be an array of numbers` },
  'wrong-length': { pl: (a, p) => `${a}: potrzeba ${n(p.expected)} liczb, jest ${n(p.actual)}`, en: (a, p) => `${a} must have ${n(p.expected)} numbers, got ${n(p.actual)}` },
  'not-a-rotation': { pl: (a, p) => `${a}: to nie jest macierz obrotu (wyznacznik ${n(p.determinant)})`, en: (a, p) => `${a}: the matrix is not a rotation (determinant ${n(p.determinant)})` },
  'empty-interval': { pl: (_a, p) => `przedział [${n(p.u0)}, ${n(p.u1)}] jest pusty: u₁ musi być większe od u₀`, en: (_a, p) => `the interval [${n(p.u0)}, ${n(p.u1)}] is empty: u₁ must be greater than u₀` },
  'out-of-range': { pl: (a, p) => `${a} = ${n(p.value)} leży poza ${range(p, 'pl')}`, en: (a, p) => `${a} = ${n(p.value)} is outside ${range(p, 'en')}` },
  unreadable: { pl: (_a, p) => `nie rozumiem „${n(p.text)}”`, en: (_a, p) => `cannot read “${n(p.text)}”` },
  'json-too-large': { pl: (_a, p) => `tekst ma ${countPl(p.length, ['znak', 'znaki', 'znaków'])}, więcej niż ${n(p.max)}`, en: (_a, p) => `the text has ${countEn(p.length, 'character')}, more than ${n(p.max)}` },
  'json-file-too-large': { pl: (_a, p) => `plik ma ${countPl(p.length, BYTES)}, więcej niż ${n(p.max)}`, en: (_a, p) => `the file has ${countEn(p.length, 'byte')}, more than ${n(p.max)}` },
  'file-too-large': { pl: (_a, p) => `plik ma ${countPl(p.length, BYTES)}, więcej niż ${n(p.max)}`, en: (_a, p) => `the file has ${countEn(p.length, 'byte')}, more than ${n(p.max)}` },
  'no-great-circle': { pl: (a) => `${a}: kwaterniony są równe albo przeciwne (±a), więc przez oba przechodzi każde koło wielkie, nie jedno`, en: (a) => `${a}: the quaternions are equal or opposite (±a), so every great circle passes through both, not one` },
  'not-a-string': { pl: (a) => `${a} musi być tekstem`, en: (a) => `${a} must be a string` },
  'unknown-joint': {
    pl: (a, p) => (p.side === 'source' ? `${a}: nagranie nie ma stawu o tej nazwie` : `${a}: szkielet docelowy nie ma stawu o tej nazwie`),
    en: (a, p) => (p.side === 'source' ? `${a}: the recording has no joint of that name` : `${a}: the target skeleton has no joint of that name`),
  },
  'wrong-name-count': { pl: (a, p) => `${a}: potrzeba ${n(p.expected)} nazw (po jednej na staw), jest ${n(p.actual)}`, en: (a, p) => `${a} must have ${n(p.expected)} names (one a joint), got ${n(p.actual)}` },
  'no-joint-matched': { pl: (a) => `${a}: żaden staw szkieletu docelowego nie pasuje do stawu nagrania (ani nazwą, ani przez options.map)`, en: (a) => `${a}: no joint of the target matches a joint of the recording (by name or by options.map)` },
  'wrong-clip': { pl: (a, p) => `${a}: to nagranie ma ${n(p.actual)} stawów, a przeniesienie zrobiono dla nagrania z ${n(p.expected)}`, en: (a, p) => `${a} has ${n(p.actual)} joints; the retarget was made for a clip of ${n(p.expected)}` },
  'gltf-syntax': { pl: () => 'to nie jest ani JSON glTF, ani plik .glb', en: () => 'this is neither glTF JSON nor a .glb file' },
  'gltf-version': { pl: () => 'czytany jest tylko glTF 2.0 (asset.version musi być „2.0”)', en: () => 'only glTF 2.0 is read (asset.version must be “2.0”)' },
  'gltf-no-animation': { pl: () => 'plik nie ma animacji położenia ani obrotu węzła', en: () => 'the file has no animation of a node’s translation or rotation' },
  'gltf-accessor': { pl: (_a, p) => `akcesor ${n(p.index)} jest błędny (${reasonPl(p.why)})`, en: (_a, p) => `accessor ${n(p.index)} is bad (${n(p.why)})` },
  'gltf-buffer': { pl: () => 'bufor pliku jest uszkodzony albo go brak', en: () => 'a buffer of the file is damaged or missing' },
  'gltf-external': { pl: () => 'plik odwołuje się do innych plików: zapisz go z osadzonymi buforami albo jako .glb', en: () => 'the file refers to other files: save it with embedded buffers, or as .glb' },
  'gltf-interpolation': { pl: (_a, p) => `nieznana interpolacja ${n(p.what)}`, en: (_a, p) => `unknown interpolation ${n(p.what)}` },
  'gltf-keys': { pl: (_a, p) => `więcej niż ${countPl(p.max, ['klucz', 'klucze', 'kluczy'])}`, en: (_a, p) => `more than ${n(p.max)} keys` },
  'gltf-times': { pl: () => 'czasy kluczy muszą rosnąć i być wspólne dla położenia i obrotu', en: () => 'key times must increase, and be shared by translation and rotation' },
  'bvh-expected': { pl: (_a, p) => `${at(p, 'pl')}oczekiwano ${polishOr(EXPECTED_PL, p.expected)}, jest ${p.found === 'end of file' ? 'koniec pliku' : n(p.found)}`, en: (_a, p) => `${at(p, 'en')}expected ${n(p.expected)}, found ${n(p.found)}` },
  'bvh-unknown-channel': { pl: (_a, p) => `${at(p, 'pl')}nieznany kanał „${n(p.found)}” (dozwolone: Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation)`, en: (_a, p) => `${at(p, 'en')}unknown channel “${n(p.found)}” (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)` },
  'bvh-not-a-number': { pl: (_a, p) => `${at(p, 'pl')}oczekiwano liczby (w granicach ±1e12), jest „${n(p.found)}”`, en: (_a, p) => `${at(p, 'en')}expected a number (within ±1e12), found “${n(p.found)}”` },
  'bvh-wrong-count': { pl: (_a, p) => `${at(p, 'pl')}w wierszu jest ${n(p.count)} wartości, a kanały hierarchii wymagają ${n(p.expected)}`, en: (_a, p) => `${at(p, 'en')}the row has ${n(p.count)} values, the hierarchy’s channels need ${n(p.expected)}` },
  'bvh-no-motion': { pl: () => 'plik kończy się bez sekcji MOTION', en: () => 'the file ends without a MOTION section' },
  'bvh-unbalanced': { pl: (_a, p) => `${at(p, 'pl')}nawiasy klamrowe nie tworzą par${p.why ? `: ${reasonPl(p.why)}` : ''}`, en: (_a, p) => `${at(p, 'en')}unbalanced braces${p.why ? `: ${n(p.why)}` : ''}` },
  'bvh-too-many-joints': { pl: (_a, p) => `więcej niż ${countPl(p.max, ['staw', 'stawy', 'stawów'])}`, en: (_a, p) => `more than ${n(p.max)} joints` },
  'bvh-too-many-frames': { pl: (_a, p) => `więcej niż ${countPl(p.max, ['klatka', 'klatki', 'klatek'])} (lub wartości) ruchu`, en: (_a, p) => `more than ${n(p.max)} frames (or values) of motion` },
  'bvh-frame-count': { pl: (_a, p) => `${at(p, 'pl')}„Frames:” podaje ${n(p.expected)}, a plik ma ${countPl(p.count, ['wiersz', 'wiersze', 'wierszy'])} ruchu`, en: (_a, p) => `${at(p, 'en')}Frames: says ${n(p.expected)}, the file has ${countEn(p.count, 'row')} of motion` },
  'bvh-hierarchy': { pl: (_a, p) => `${at(p, 'pl')}zła hierarchia: ${p.why ? reasonPl(p.why) : 'nie jest drzewem albo kanał się powtarza'}`, en: (_a, p) => `${at(p, 'en')}a bad hierarchy: ${p.why ? n(p.why) : 'not a tree, or a channel listed twice'}` },
  'json-syntax': { pl: () => 'to nie jest poprawny JSON', en: () => 'this is not valid JSON' },
  'json-not-object': { pl: () => 'oczekiwano obiektu JSON', en: () => 'expected a JSON object' },
  'json-format': { pl: () => 'pole format musi mieć wartość „animation-basics-keyframes”', en: () => 'format must be “animation-basics-keyframes”' },
  'json-choice': { pl: (_a, p) => `pole ${n(p.what)} musi być jedną z wartości: ${quotedPl(p.values)}`, en: (_a, p) => `${n(p.what)} must be one of ${n(p.values)}` },
  'json-duration': { pl: () => 'duration musi być liczbą z przedziału (0, 600]', en: () => 'duration must be a number in (0, 600]' },
  'json-keys': { pl: () => 'pole „keys” musi być tablicą od 1 do 100 kluczy', en: () => 'keys must be an array of 1 to 100 keys' },
  'json-key-object': { pl: (_a, p) => `${n(p.what)} musi być obiektem`, en: (_a, p) => `${n(p.what)} must be an object` },
  'json-key-time': { pl: (_a, p) => `${n(p.what)} musi być liczbą skończoną`, en: (_a, p) => `${n(p.what)} must be a finite number` },
  'json-triple': { pl: (_a, p) => `${n(p.what)} musi być tablicą 3 liczb skończonych`, en: (_a, p) => `${n(p.what)} must be an array of 3 finite numbers` },
  'json-times-distinct': { pl: () => 'czasy kluczy muszą być różne', en: () => 'key times must all differ' },
  'not-a-point': { pl: (a) => `${a} musi być liczbą albo tablicą liczb`, en: (a) => `${a} must be a number or an array of numbers` },
  empty: { pl: (a) => `${a}: tablica nie może być pusta`, en: (a) => `${a} must not be empty` },
  'shape-mismatch': { pl: (a, p) => `${a} musi mieć kształt pierwszego punktu (${countPl(p.expected, NUMBERS)}), ma ${countPl(p.actual, NUMBERS)}`, en: (a, p) => `${a} must have the shape of the first point (${n(p.expected)} numbers), got ${n(p.actual)}` },
  'not-a-float32array': { pl: (a) => `${a} musi być tablicą Float32Array`, en: (a) => `${a} must be a Float32Array` },
  'not-a-number-or-float32array': { pl: (a) => `${a} musi być liczbą albo tablicą Float32Array`, en: (a) => `${a} must be a number or a Float32Array` },
  'not-a-choice': { pl: (a, p) => `${a} musi mieć jedną z wartości: ${quotedPl(p.values)}`, en: (a, p) => `${a} must be one of ${n(p.values)}` },
  'not-whole-items': { pl: (a, p) => `${a}: po ${countPl(p.per, NUMBERS)} na element, a jest ich ${n(p.actual)}`, en: (a, p) => `${a} must hold ${n(p.per)} numbers per item, got ${n(p.actual)}` },
  'not-an-object': { pl: (a) => `${a} musi być obiektem`, en: (a) => `${a} must be an object` },
  'not-an-integer': { pl: (a, p) => `${a} musi być liczbą całkowitą, jest ${n(p.value)}`, en: (a, p) => `${a} must be a whole number, got ${n(p.value)}` },
  'not-a-boolean': { pl: (a) => `${a} musi mieć wartość true albo false`, en: (a) => `${a} must be true or false` },
  'not-positive': { pl: (a, p) => `${a} musi być dodatnie, jest ${n(p.value)}`, en: (a, p) => `${a} must be positive, got ${n(p.value)}` },
  'not-a-quat-buffer': { pl: (a) => `${a} musi być niezwolnionym obiektem QuatBuffer`, en: (a) => `${a} must be a QuatBuffer (not freed)` },
  'bad-count': { pl: (a, p) => `${a} musi być liczbą całkowitą od 1 do ${n(p.max)}, jest ${n(p.value)}`, en: (a, p) => `${a} must be a whole number from 1 to ${n(p.max)}, got ${n(p.value)}` },
  'too-many-buffers': { pl: (a) => `${a}: ten moduł utworzył już 4\u00a0294\u00a0967\u00a0295 buforów; wczytaj go ponownie`, en: (a) => `${a}: this module has made 4,294,967,295 buffers; reload it` },
  'missing-pair': { pl: (a, p) => `${a}: potrzebne razem z ${n(p.with)}`, en: (a, p) => `${a} is needed with ${n(p.with)}` },
  'too-many': { pl: (a, p) => `${a} może mieć najwyżej ${countPl(p.max, ['element', 'elementy', 'elementów'])}`, en: (a, p) => `${a} holds at most ${n(p.max)}` },
  'bad-euler-axes': { pl: (a) => `${a} musi być trzema osiami spośród X, Y, Z bez dwóch jednakowych obok siebie (np. „YXZ” albo „ZXZ”)`, en: (a) => `${a} must be three of X, Y, Z with no two neighbours equal (like “YXZ” or “ZXZ”)` },
  antipodal: { pl: (a) => `${a} = −a: wzór ze slajdu 18 daje tu 0/0 (każdy wielki okrąg jest najkrótszy)`, en: (a) => `${a} = −a: slide 18’s formula is 0/0 there (every great circle is a shortest one)` },
  'length-mismatch': { pl: (a, p) => `${a}: ${n(p.name)} ma długość ${n(p.actual)}, a powinna mieć ${n(p.expected)}`, en: (a, p) => `${a}: ${n(p.name)} has length ${n(p.actual)}, expected ${n(p.expected)}` },
  'bad-keys': { pl: (a, p) => `${a}: złe klucze: ${reasonPl(p.why)}`, en: (a, p) => `${a}: bad keys: ${n(p.why)}` },
  'bad-skeleton': { pl: (a, p) => `${a}: przegub ${n(p.joint)}: ${reasonPl(p.why)}`, en: (a, p) => `${a}: joint ${n(p.joint)}: ${n(p.why)}` },
  'bad-scene-data': { pl: (a, p) => sceneData(a, p, 'pl'), en: (a, p) => sceneData(a, p, 'en') },
  // The GPU's own failures: what wgpu said is the detail, in its words.
  'no-adapter': { pl: (_a, _p, m) => `nie znaleziono karty graficznej (${m})`, en: (_a, _p, m) => m },
  'no-device': { pl: (_a, _p, m) => `karta graficzna nie udostępniła urządzenia (${m})`, en: (_a, _p, m) => m },
  'device-lost': { pl: (_a, _p, m) => `karta graficzna przestała rysować (${m})`, en: (_a, _p, m) => m },
  'gpu-error': { pl: (_a, _p, m) => `błąd karty graficznej (${m})`, en: (_a, _p, m) => m },
  canvas: { pl: (_a, _p, m) => `nie można rysować na płótnie (${m})`, en: (_a, _p, m) => m },
  'no-texture': { pl: (_a, _p, m) => `nie udało się pobrać obrazu płótna (${m})`, en: (_a, _p, m) => m },
};

/** Every code that has its text in both languages. */
export const ERROR_CODES: readonly string[] = Object.keys(TEXTS);

/** What to show for an error in the page's language: its code's text where it has one, else its message. */
export function errorText(e: unknown, lang: Lang): string {
  const err = e as { code?: unknown; argument?: unknown; params?: unknown; message?: unknown };
  const text = typeof err?.code === 'string' ? TEXTS[err.code] : undefined;
  const message = e instanceof Error ? e.message : String(e);
  if (text) return text[lang](typeof err.argument === 'string' ? err.argument : '', (err.params ?? {}) as Params, message);
  return message;
}
