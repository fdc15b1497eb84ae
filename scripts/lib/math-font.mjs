// The formulas' font: Noto Sans Math (OFL-1.1, from @fontsource/noto-sans-math), cut down to the characters
// the formulas use. MathML needs a font with an OpenType MATH table (stretchy brackets, radicals, script
// sizes, italic letters); a fresh machine has none, and the whole font is 268 kB, this cut about 12 kB.
// `npm run font` writes web/src/fonts/math.woff2; scripts/lib/math-font.test.mjs checks that the
// committed file is what this script makes, and the e2e formula test that every character any
// formula shows is in MATH_TEXT.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const ROOT = join(import.meta.dirname, '..', '..');
export const FONT_OUT = join(ROOT, 'web', 'src', 'fonts', 'math.woff2');
const SOURCE = join(ROOT, 'node_modules', '@fontsource', 'noto-sans-math', 'files', 'noto-sans-math-latin-400-normal.woff2');

/**
 * Every character a formula may show, upright. A letter here is also kept in its mathematical italic
 * form (U+1D434…, U+1D6FC…), which MathML uses for a one-letter identifier such as `<mi>q</mi>`.
 */
export const MATH_TEXT =
  ' !()*+,-./0123456789:;<=>?[]{}|~_' +
  'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz' +
  '°±²³·ΔΠΣαβγδεθλπρστφψω‖′…←→↦∈−√∘≈≡⊂⋅×⟨⟩ℓℚℝ' +
  // The accents a formula's letters carry (θ̇, θ̈, M̂): drawn as <mover> over the letter.
  '¨¯˙ˆ˜';

/** The mathematical italic form of a Latin or Greek letter, or '' (h's is U+210E, outside the block). */
export function italic(c) {
  const p = c.codePointAt(0);
  if (c === 'h') return 'ℎ';
  if (p >= 0x41 && p <= 0x5a) return String.fromCodePoint(0x1d434 + p - 0x41);
  if (p >= 0x61 && p <= 0x7a) return String.fromCodePoint(0x1d44e + p - 0x61);
  if (p >= 0x3b1 && p <= 0x3c9) return String.fromCodePoint(0x1d6fc + p - 0x3b1);
  // Capital Greek too (MathML Core draws a one-letter <mi>Σ</mi> as 𝛴); U+03A2 has no letter.
  if (p >= 0x391 && p <= 0x3a9 && p !== 0x3a2) return String.fromCodePoint(0x1d6e2 + p - 0x391);
  return '';
}

/** The subset font's bytes (woff2). Deterministic for a given source font and harfbuzz version. */
export async function makeMathFont() {
  const { default: subsetFont } = await import('subset-font');
  const text = MATH_TEXT + [...MATH_TEXT].map(italic).join('');
  // No hinting: Chromium renders these sizes unhinted or autohinted on every platform, and the
  // hinting tables were a third of the file.
  return subsetFont(readFileSync(SOURCE), text, { targetFormat: 'woff2', noHinting: true });
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const bytes = await makeMathFont();
  writeFileSync(FONT_OUT, bytes);
  process.stdout.write(`wrote ${FONT_OUT} (${bytes.length} bytes)\n`);
}
