// Every string of the UI, in Polish (the lecture's language) and English.

export type Lang = 'pl' | 'en';

const pl = {
  siteTitle: 'Podstawy animacji — interaktywne demonstracje',
  siteSubtitle: 'Do wykładu „Grafika Komputerowa — Podstawy animacji” (A. Denisiuk, PJATK)',
  index: 'Spis demonstracji',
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
  retry: 'Spróbuj ponownie',
  loading: 'Ładowanie…',
  badUrl: 'Niektóre parametry adresu były niepoprawne i zastąpiono je domyślnymi:',
  unknownDemo: 'Nie ma takiej demonstracji:',
  degrees: '°',
  yaw: 'odchylenie (yaw)',
  pitch: 'pochylenie (pitch)',
  roll: 'przechylenie (roll)',
  slerpTitle: 'Slerp: interpolacja orientacji',
  slerpLead:
    'Dwie orientacje zadane kątami yaw, pitch, roll (R = R_yaw · R_pitch · R_roll) i ich sferyczna interpolacja liniowa q(t) = slerp(q₀, q₁, t), po najkrótszym łuku.',
  slerpStart: 'Orientacja początkowa q₀',
  slerpEnd: 'Orientacja końcowa q₁',
  slerpT: 'parametr t',
  slerpCurrent: 'Bieżąca orientacja q(t)',
  slerpAngle: 'kąt obrotu z q₀ do q₁',
  slerpPhi: 'kąt φ między q₀ i q₁ (w 4D)',
  slerpFlip: 'q₀·q₁ < 0: q₁ zastąpiono przez −q₁ (ten sam obrót), aby iść krótszą drogą.',
  demoSlerpCard: 'Slerp: dwie orientacje samolotu i ich interpolacja po łuku koła wielkiego.',
} as const;

export type StringKey = keyof typeof pl;

const en: Record<StringKey, string> = {
  siteTitle: 'Animation basics — interactive demos',
  siteSubtitle: 'For the lecture “Computer Graphics — Basics of animation” (A. Denisiuk, PJATK)',
  index: 'All demos',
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
  retry: 'Try again',
  loading: 'Loading…',
  badUrl: 'Some parameters of the address were invalid and were replaced by defaults:',
  unknownDemo: 'There is no such demo:',
  degrees: '°',
  yaw: 'yaw',
  pitch: 'pitch',
  roll: 'roll',
  slerpTitle: 'Slerp: interpolating orientations',
  slerpLead:
    'Two orientations given by yaw, pitch and roll (R = R_yaw · R_pitch · R_roll), and their spherical linear interpolation q(t) = slerp(q₀, q₁, t) along the shortest arc.',
  slerpStart: 'Start orientation q₀',
  slerpEnd: 'End orientation q₁',
  slerpT: 'parameter t',
  slerpCurrent: 'Current orientation q(t)',
  slerpAngle: 'rotation angle from q₀ to q₁',
  slerpPhi: 'angle φ between q₀ and q₁ (in 4D)',
  slerpFlip: 'q₀·q₁ < 0: q₁ was replaced by −q₁ (the same rotation) to take the shorter way.',
  demoSlerpCard: 'Slerp: two orientations of an airplane and their interpolation along a great circle.',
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
