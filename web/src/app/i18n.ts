// Every string of the UI, in Polish (the lecture's language) and English.

import { fmt, fmtCount } from '../ui/numbers';

export type { Lang } from './lang';
import type { Lang } from './lang';

const pl = {
  siteTitle: 'Podstawy animacji — interaktywne demonstracje',
  siteSubtitle: 'Do wykładu „Grafika Komputerowa — Podstawy animacji” (A. Denisiuk, PJATK)',
  language: 'Język',
  copyLink: 'Kopiuj link',
  linkCopied: 'Skopiowano link',
  play: 'Odtwórz',
  pause: 'Pauza',
  resetView: 'Widok domyślny',
  viewHelp: 'Przeciągnij, aby obrócić kamerę; kółko lub szczypanie: przybliżenie; dwuklik: widok domyślny.',
  noGpuTitle: 'Brak dostępu do grafiki 3D',
  noGpuBody:
    'Ta przeglądarka nie udostępnia ani WebGPU, ani WebGL2, więc widoku 3D nie da się narysować. Liczby i wzory poniżej działają dalej. Spróbuj aktualnej przeglądarki Chrome, Edge, Firefox lub Safari albo włącz akcelerację sprzętową.',
  gpuErrorTitle: 'Błąd grafiki',
  gpuLostBody: 'Karta graficzna przestała rysować (ponowne uruchomienie sterownika, uśpienie, zbyt wiele kart). „Spróbuj ponownie” zaczyna rysowanie od nowa.',
  retry: 'Spróbuj ponownie',
  errorTitle: 'Coś poszło nie tak',
  outlineTitle: 'Plan wykładu i demonstracje',
  noDemoYet: 'jeszcze bez demonstracji',
  allDemos: 'Wszystkie demonstracje, w kolejności slajdów',
  panicBody: 'W module obliczeniowym (Rust/WebAssembly) wystąpił błąd wewnętrzny. Odśwież stronę; jeśli błąd się powtórzy, zgłoś go z tym komunikatem:',
  reload: 'Odśwież stronę',
  details: 'Szczegóły',
  loading: 'Ładowanie…',
  badUrl: 'Niektóre parametry adresu były niepoprawne i zastąpiono je domyślnymi:',
  unknownDemo: 'Nie ma takiej demonstracji:',
  yaw: 'odchylenie (yaw)',
  pitch: 'pochylenie (pitch)',
  roll: 'przechylenie (roll)',
  demoSlerp: 'Slerp: interpolacja orientacji',
  demoSlerpCard: 'Rysunek ze slajdu 18 na żywo; lerp, nlerp i slerp tych samych orientacji obok siebie, z prędkością kątową; krótsza i dłuższa droga.',
  forLecturers: 'Każda demonstracja ma też zadania: student najpierw przewiduje, potem sprawdza.',
  setsLink: 'Ułóż zestaw zadań dla studentów',
  demoSphere: 'Sfera kwaternionów S³',
  demoConvert: 'Konwerter obrotów',
  demoConvertCard: 'Kwaternion (w na początku lub na końcu), oś i kąt, wektor obrotu, macierz, 24 kolejności kątów Eulera, zapis z wykładu i lotniczy, three.js, gl-matrix i Unity: jeden obrót w każdym zapisie, z opisaną konwencją.',
  demoSphereCard: 'Kwaterniony jednostkowe w rzucie stereograficznym: slerp po wielkim okręgu, lerp po cięciwie, q i −q naprzeciw siebie, mnożenie z lewej i z prawej jako ruch całej sfery.',
  demoHermite: 'Krzywe Hermite’a i ease-in',
  demoHermiteCard: 'Wielomiany H₀…H₃ z tabelą wartości; ruch ease-in z p₀, v₀, p₁, u₀, u₁ do przeciągania; ta sama krzywa jako krzywa Béziera.',
  demoFollow: 'Kamera podążająca za celem',
  demoFollowCard: 'Prosty filtr i filtr z regulacją prędkości obok siebie; α, tor celu (także rysowany ręcznie), odległość w czasie, wpływ liczby klatek.',
  demoOrientation: 'Modelowanie orientacji',
  demoOrientationCard: 'Kierunek „up” kamery i statku; średnia dwóch macierzy obrotu, jej wyznacznik 1/4, najbliższy obrót i środek slerp.',
  demoYpr: 'Yaw, pitch, roll (odchylenie, pochylenie, przechylenie)',
  demoYprCard: 'Suwaki kątów, macierz M_R z wartościami liczbowymi (z poprawionymi błędami slajdu), obrót krok po kroku wokół osi ruchomych i stałych, konwencja lotnicza.',
  demoEuler: 'Kłopoty z kątami Eulera',
  demoEulerCard: 'Od 170° do −170° naiwnie i krótszą drogą; dwie trójki kątów, jedna orientacja; gimbal lock z pierścieniami i slerp dla porównania.',
  demoQuat: 'Kwaterniony',
  demoQuatCard: 'Kalkulator z q_α, q_β, q_γ, ćwiczenia ze sprawdzaniem odpowiedzi, tabliczka i, j, k, obrót v ↦ q·v·q⁻¹, oś–kąt, q i −q.',
  demoQuatMatrix: 'Kwaternion ↔ macierz',
  demoQuatMatrixCard: 'Wzory ze slajdu 17 po podstawieniu liczb; od której składowej zaczyna odporna metoda i dlaczego naiwna zawodzi blisko 180°.',
  demoKeyframes: 'Klatki kluczowe',
  demoMocap: 'Przechwytywanie ruchu (motion capture): nagranie BVH',
  demoMocapCard: 'Plik BVH odtwarzany, przewijany i zwalniany; między klatkami slerp każdego stawu, interpolacja kątów Eulera albo skok — i wykres, jak bardzo się różnią (slajd 12 na danych BVH; przykład wygenerowany, własne nagranie można wczytać).',
  demoRigid: 'Bryła sztywna w ruchu swobodnym',
  demoRigidCard: 'Wirujący prostopadłościan całkowany czterema metodami obok siebie: jawna metoda Eulera dla macierzy obrotu i dla kwaternionu (z normalizacją i bez), odwzorowanie wykładnicze — energia, det R i ‖q‖ na wykresach, efekt Dżanibekowa i jego okres ze wzoru.',
  demoParticles: 'Systemy cząstek: dym, płyn, tłum',
  demoParticlesCard: 'Dym unoszony siłą wyporu i wiatrem z wirami, fontanna iskier odbijających się od podłoża, płyn po przerwaniu tamy i tłum boidów omijających przeszkody; do 100 000 cząstek, ziarno losowania w linku.',
  demoElastic: 'Obiekty elastyczne: masy i sprężyny',
  demoSky: 'Inne: oświetlenie i chmury',
  demoSkyCard: 'Słońce jednego dnia animowane klatkami kluczowymi: tor, barwa i natężenie światła na krzywych ze slajdów 4–5; chmury z szumu Perlina (fBm) niesione wiatrem, ich cienie na ziemi; liczba oktaw, próg, wiatr na żywo.',
  demoElasticCard: 'Tkanina i galaretka z mas i sprężyn, trzy metody całkowania obok siebie na żywo: jawna metoda Eulera się rozbiega, półjawna i metoda Verleta trzymają; sztywność, tłumienie i krok czasowy, przeciąganie rogu tkaniny, wykres energii.',
  demoDynamics: 'Dynamika prosta i odwrotna',
  demoDynamicsCard: 'Wahadło i ramię z dwóch prętów: stałe momenty sił → ruch (energia kontra praca), albo łagodny ruch z krzywej Hermite’a → momenty z dynamiki odwrotnej → z powrotem ruch, także z błędnym modelem mas.',
  demoKinematics: 'Kinematyka prosta i odwrotna',
  demoKinematicsCard: 'Ramię i tułów z dwiema rękami: kąty stawów → położenie, albo cel przeciągany w 3D → kąty; CCD, FABRIK, transpozycja jakobianu i DLS obok siebie, z ograniczeniami stawów i wykresem zbieżności.',
  demoKeyframesCard: 'Oś czasu z kluczami położenia i orientacji; Hermite, Catmull-Rom, ease in/out; slerp, squad, kąty Eulera; eksport i import JSON oraz glTF.',
  slides: 'slajdy',
  slide: 'slajd',
} as const;

export type StringKey = keyof typeof pl;

const en: Record<StringKey, string> = {
  siteTitle: 'Animation basics — interactive demos',
  siteSubtitle: 'For the lecture “Computer Graphics — Basics of animation” (A. Denisiuk, PJATK)',
  language: 'Language',
  copyLink: 'Copy link',
  linkCopied: 'Link copied',
  play: 'Play',
  pause: 'Pause',
  resetView: 'Reset view',
  viewHelp: 'Drag to orbit the camera; wheel or pinch to zoom; double-click to reset.',
  noGpuTitle: 'No access to 3D graphics',
  noGpuBody:
    'This browser offers neither WebGPU nor WebGL2, so the 3D view cannot be drawn. The numbers and formulas below still work. Try a current Chrome, Edge, Firefox or Safari, or turn on hardware acceleration.',
  gpuErrorTitle: 'Graphics error',
  gpuLostBody: 'The graphics device stopped drawing (a driver reset, sleep, too many tabs). “Try again” starts drawing again.',
  retry: 'Try again',
  errorTitle: 'Something went wrong',
  outlineTitle: 'The lecture’s outline and its demos',
  noDemoYet: 'no demo yet',
  allDemos: 'Every demo, in the order of the slides',
  panicBody: 'The computing module (Rust/WebAssembly) hit an internal error. Reload the page; if it happens again, please report it with this message:',
  reload: 'Reload the page',
  details: 'Details',
  loading: 'Loading…',
  badUrl: 'Some parameters of the address were invalid and were replaced by defaults:',
  unknownDemo: 'There is no such demo:',
  yaw: 'yaw',
  pitch: 'pitch',
  roll: 'roll',
  demoSlerp: 'Slerp: interpolating orientations',
  demoSlerpCard: 'The figure of slide 18 live; lerp, nlerp and slerp of the same orientations side by side, with their angular speed; the short and the long way.',
  forLecturers: 'Every demo also has exercises: a student predicts first, then checks.',
  setsLink: 'Put together a problem set for students',
  demoSphere: 'The sphere of quaternions S³',
  demoConvert: 'Rotation converter',
  demoConvertCard: 'A quaternion (w first or last), axis and angle, rotation vector, matrix, 24 Euler orders, the lecture’s and aviation’s angles, three.js, gl-matrix and Unity: one rotation in every notation, its convention spelled out.',
  demoSphereCard: 'Unit quaternions in stereographic projection: slerp along a great circle, lerp along the chord, q and −q opposite each other, multiplication from the left and the right as a motion of the whole sphere.',
  demoHermite: 'Hermite curves and ease-in',
  demoHermiteCard: 'The polynomials H₀…H₃ with their table; the ease-in motion with draggable p₀, v₀, p₁, u₀, u₁; the same curve as a Bézier curve.',
  demoFollow: 'A camera following a target',
  demoFollowCard: 'The simple and the speed-regulated filter side by side; α, the target’s path (also drawn by hand), distance over time, the effect of the frame rate.',
  demoOrientation: 'Modelling orientation',
  demoOrientationCard: 'The “up” of a camera and a spaceship; the average of two rotation matrices, its determinant 1/4, the nearest rotation and the slerp midpoint.',
  demoYpr: 'Yaw, pitch, roll',
  demoYprCard: 'Angle sliders, the matrix M_R with numbers (the slide’s misprints corrected), the rotation step by step about moving and fixed axes, the aviation convention.',
  demoEuler: 'The troubles of Euler angles',
  demoEulerCard: 'From 170° to −170° naively and the short way; two triples, one pose; gimbal lock with the rings, and slerp to compare.',
  demoQuat: 'Quaternions',
  demoQuatCard: 'A calculator with q_α, q_β, q_γ, exercises that check your answer, the i, j, k table, the rotation v ↦ q·v·q⁻¹, axis–angle, q and −q.',
  demoQuatMatrix: 'Quaternion ↔ matrix',
  demoQuatMatrixCard: 'The formulas of slide 17 with numbers; which branch the robust method took and why the naive one fails near 180°.',
  demoKeyframes: 'Keyframes',
  demoMocap: 'Motion capture: a BVH recording',
  demoMocapCard: 'A BVH file played, scrubbed and slowed; between frames slerp per joint, interpolated Euler angles or a step — and a plot of how far they differ (slide 12 on BVH data; the sample is generated, a capture of your own can be loaded).',
  demoRigid: 'A rigid body moving freely',
  demoRigidCard: 'A spinning box integrated four ways side by side: Euler on the matrix, on the quaternion with and without renormalising, the exponential map — energy, det R and ‖q‖ plotted, the Dzhanibekov flip and its closed-form period.',
  demoParticles: 'Particle systems: smoke, fluid, crowd',
  demoParticlesCard: 'Smoke lifted by buoyancy and a swirling wind, a fountain of sparks bouncing on the ground, a fluid after a dam break and a crowd of boids avoiding obstacles; up to 100,000 particles, the random seed in the link.',
  demoElastic: 'Elastic objects: masses and springs',
  demoSky: 'Others: lighting and clouds',
  demoSkyCard: 'One day’s sun animated by keyframes: the path, colour and intensity of the light on the curves of slides 4–5; clouds of Perlin noise (fBm) carried by the wind, their shadows on the ground; octaves, threshold and wind live.',
  demoElasticCard: 'A cloth and a jelly of masses and springs, three integrators side by side, live: explicit Euler diverges, semi-implicit Euler and Verlet hold; stiffness, damping and time step, a draggable corner, the energy plot.',
  demoDynamics: 'Forward and inverse dynamics',
  demoDynamicsCard: 'A pendulum and a two-rod arm: constant torques → motion (energy against work), or a gentle Hermite motion → torques by inverse dynamics → motion again, also with a wrong mass model.',
  demoKinematics: 'Forward and inverse kinematics',
  demoKinematicsCard: 'An arm and a torso with two arms: joint angles → position, or a target dragged in 3D → angles; CCD, FABRIK, the Jacobian transpose and DLS side by side, with joint limits and a convergence plot.',
  demoKeyframesCard: 'A timeline with position and orientation keys; Hermite, Catmull-Rom, ease in/out; slerp, squad, Euler angles; JSON and glTF export and import.',
  slides: 'slides',
  slide: 'slide',
};

const TABLES: Record<Lang, Record<StringKey, string>> = { pl, en };

/** The string `key` in `lang`. */
export function t(lang: Lang, key: StringKey): string {
  return TABLES[lang][key];
}

/** `pl` when the browser prefers Polish (or nothing it prefers is English), else `en`. */
export function browserLang(languages: readonly string[]): Lang {
  for (const l of languages) {
    const code = l.toLowerCase().slice(0, 2);
    if (code === 'pl') return 'pl';
    if (code === 'en') return 'en';
  }
  return 'en';
}

/** The page's own tables, for the tests (strings.test.ts). */
export const PAGE_TABLES = { pl, en } as const;

/**
 * `text` with each `{name}` replaced by `values[name]` (a number as a whole number, digits grouped); a
 * count with its noun is `{name:form|form|form}`, the noun's forms in the language's plural order
 * (Polish `{n:cząstka|cząstki|cząstek}`, English `{n:particle|particles}`, see `pluralForm`), filled with
 * the count and the form its number takes. A name without a value is left as written (`{name}`), so that
 * a missing value shows in the page rather than vanishing.
 */
export function fill(text: string, values: Readonly<Record<string, string | number>>): string {
  return text.replace(/\{(\w+)(?::([^{}]+))?\}/g, (whole, k: string, forms: string | undefined) => {
    const v = values[k];
    if (v === undefined) return whole;
    if (forms === undefined) return typeof v === 'number' ? fmt(v, 0) : v;
    return fmtCount(Number(v), forms.split('|'));
  });
}
