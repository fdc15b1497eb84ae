// One visit, every audit: a demo opened once in one language and one frame (a 390 px phone, or a 640 px
// embed) is checked by axe-core (WCAG 2.1 A and AA), read for English words and decimal points where it is
// Polish, searched for the slides' formulas as MathML, checked for its formulas' font, its controls' size
// (24 px touch targets) and its layout (no sideways scrolling with the machine's fonts and with a much wider
// stand-in font); an embed is then resized to the README's 900×560 and its view and first controls must be
// in the frame. Before this, five test files opened each demo again for each of these checks.
//
// The default tier (tests/e2e/audit.test.mjs) audits every demo twice — in Polish on a phone, and embedded
// in one language (alternating) — and the soak tier (tests/soak/audit.test.mjs) the rest of the matrix, so
// the two together audit every (demo, language, frame).
import assert from 'node:assert/strict';
import { AxeBuilder } from '@axe-core/playwright';
import { englishWords } from '../../lib/polish-words.mjs';
import { MATH_TEXT } from '../../../scripts/lib/math-font.mjs';
import { ready, settled } from './app.mjs';
import { screenshotPath } from './browser.mjs';
import { DEMOS } from './demos.mjs';

const TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];

export const FRAMES = {
  phone: { width: 390, height: 844, embed: false },
  embed: { width: 640, height: 480, embed: true },
};

/** Every (demo, language, frame). */
export const FULL_MATRIX = Object.keys(DEMOS).flatMap((demo) =>
  ['pl', 'en'].flatMap((lang) => Object.keys(FRAMES).map((frame) => ({ demo, lang, frame }))),
);

/** The default tier's: each demo in Polish on a phone, and embedded in Polish or English by turns. */
export const FAST_MATRIX = Object.keys(DEMOS).flatMap((demo, i) => [
  { demo, lang: 'pl', frame: 'phone' },
  { demo, lang: i % 2 ? 'pl' : 'en', frame: 'embed' },
]);

const key = (c) => `${c.demo}/${c.lang}/${c.frame}`;
/** The soak tier's: the rest of the full matrix. */
export const SOAK_MATRIX = FULL_MATRIX.filter((c) => !FAST_MATRIX.some((f) => key(f) === key(c)));

/** The parts of the demos that show one part at a time (a `part` select), each read for Polish words. */
const PARTS = { orientation: ['up', 'avg'], 'euler-troubles': ['wrap', 'twins', 'lock'] };

/** Each slide's formulas, as the Polish page's MathML text reads without spaces, that the demo must typeset. */
export const FORMULAS = {
  hermite: ['H0=(1+2u)(1−u)2', 'H1=u(1−u)2', 'H2=−u2(1−u)', 'H3=u2(3−2u)', 'q(u)=x0H0(u)+v0H1(u)+v1H2(u)+x1H3(u)', 'q(u)=p0H0+3(p1−p0)H1+3(p3−p2)H2+p3H3'],
  quaternions: ['‖q‖²=q02+q12+q22+q32', 'θ=2arccosq0', 'u=(q1;q2;q3)/sin(θ/2)', 'q*=q0−q1i−q2j−q3k', 'q−1=q*/‖q‖²', 'ℝ3⊂ℚ'],
  'quat-matrix': ['MR=', 'm2,1+m1,2', 'm3,2−m2,3', 'TrM', 'i↦qiq−1'],
  convert: ['q=(cos(θ/2),sin(θ/2)·u)', 'R=Ry(θy)·Rx(θp)·Rz(θr)'],
  'quaternion-sphere': ['σ(q)=v/(1+w)', 'lerp=(1−α)q1+αq2', 'cosφ=q1·q2'],
  slerp: ['slerp(q1,q2,α)=sin((1−α)φ)sinφ·q1+sin(αφ)sinφ·q2', 'cosφ=q1·q2'],
  follow: ['ci+1=(1−α)ci+αTi+1', 'vi=(ci−ci−1)/Δt', 'c′i+1=ci+viΔt=2ci−ci−1', 'ci+1=(1−α)(2ci−ci−1)+αTi+1', 'α=1−e−Δt/τ'],
  keyframes: ['u=(t−t', 'Δt=t', 'H0=', 'q(t)=slerp(slerp(q'],
  'euler-troubles': ['(θy,θp,θr)~(θy±180°,−θp±180°,θr±180°)', '(0°,0°,0°)→(90°,−90°,−90°)'],
};

/**
 * A font wider than any a student's machine will pick: DejaVu Sans Mono (on every machine that has
 * DejaVu, monospace elsewhere) with extra letter spacing, on every element, MathML included.
 */
const WIDE_FONT_CSS = `*, *::before, *::after { font-family: 'DejaVu Sans Mono', monospace !important; letter-spacing: 0.08em !important; }`;

/** The violations axe finds on `page`, as readable lines (empty when there are none). */
export async function axeViolations(page) {
  const result = await new AxeBuilder({ page }).withTags(TAGS).analyze();
  return result.violations.map((v) => `${v.id} (${v.impact}): ${v.help} — ${v.nodes.map((n) => n.target.join(' ')).slice(0, 5).join('; ')}`);
}

/** Every text a student can see or hear: the visible text, option labels, accessible names, placeholders, titles. */
export function pageText(page) {
  return page.evaluate(() => {
    const attrs = [...document.querySelectorAll('[aria-label], [placeholder], [title], option')].map((e) =>
      [e.getAttribute('aria-label'), e.getAttribute('placeholder'), e.getAttribute('title'), e.tagName === 'OPTION' ? e.textContent : null].filter(Boolean).join(' | '),
    );
    // Code to paste (the converter's snippets) is in its language's syntax, decimal points and all: left out.
    const codes = [...document.querySelectorAll('code')].map((c) => [c, c.style.display]);
    for (const [c] of codes) c.style.display = 'none';
    // biome-ignore lint/performance/useDomNodeTextContent: innerText is the text shown (hidden parts left out), which is the point
    const shown = document.body.innerText;
    for (const [c, display] of codes) c.style.display = display;
    return `${shown}\n${attrs.join('\n')}`;
  });
}

/** English words, decimal points, ambiguous lists and TeX underscores in a Polish page's text `text`. */
export function polishFaults(text, where) {
  assert.deepEqual(englishWords(text), [], `English in the Polish page ${where}`);
  // A version name keeps its point in Polish too (glTF 2.0).
  const points = [...text.replace(/glTF 2\.0/g, 'glTF').matchAll(/\d\.\d+/g)].map((m) => m[0]);
  assert.deepEqual(points, [], `${where}: numbers with a decimal point in Polish`);
  // A list of decimal-comma numbers separated by commas cannot be read: Polish lists use semicolons.
  const ambiguous = [...text.matchAll(/\d,\d+°?, -?\d+,\d/g)].map((m) => m[0]);
  assert.deepEqual(ambiguous, [], `${where}: decimal-comma numbers in a comma-separated list`);
  assert.match(text, /\d,\d/, `${where}: no number with a decimal comma at all`);
  assert.doesNotMatch(text, /\p{L}_/u, `${where}: a TeX-style underscore in the visible text`);
}

/** How far the page is wider than its viewport, and the widest elements that stick out (for the message). */
function overflow(page) {
  return page.evaluate(() => {
    const width = document.documentElement.clientWidth;
    const over = document.documentElement.scrollWidth - width;
    const culprits = [];
    if (over > 1) {
      for (const el of document.body.querySelectorAll('*')) {
        const r = el.getBoundingClientRect();
        if (r.right > width + 1 && r.width > 0) {
          // Report the innermost element that sticks out, not each of its ancestors.
          const inner = [...el.children].some((c) => c.getBoundingClientRect().right > width + 1);
          if (!inner) culprits.push(`<${el.tagName.toLowerCase()} class="${el.getAttribute('class') ?? ''}">${(el.textContent ?? '').trim().slice(0, 40)} (${Math.round(r.right - width)} px)`);
        }
      }
    }
    return { over, culprits: culprits.slice(0, 5) };
  });
}

/** The formulas' text, the math font's state and the family the first formula is set in. */
function formulaFont(page) {
  return page.evaluate(async () => {
    await document.fonts.ready;
    const face = [...document.fonts].find((f) => f.family.replaceAll('"', '') === 'Playground Math');
    const m = document.querySelector('math');
    return {
      text: [...document.querySelectorAll('math')].map((e) => e.textContent).join(''),
      compact: [...document.querySelectorAll('math')].map((e) => e.textContent.replace(/\s+/g, '')).join(' '),
      loaded: face?.status,
      family: m ? getComputedStyle(m).fontFamily : '',
    };
  });
}

/** Controls smaller than 24 × 24 CSS px (WCAG 2.2's target size, which axe's 2.1 rules do not check). */
function smallTargets(page) {
  return page.$$eval('button, input, select, summary, textarea, [tabindex], header a', (els) =>
    els
      .filter((e) => e.offsetParent !== null)
      .map((e) => {
        const r = e.getBoundingClientRect();
        return { what: `${e.tagName.toLowerCase()}${e.getAttribute('name') ? `[name=${e.getAttribute('name')}]` : ''}`, w: Math.round(r.width), h: Math.round(r.height) };
      })
      .filter((x) => x.w < 24 || x.h < 24),
  );
}

/** Where the demo's main view and its first controls are, in the viewport. */
function embedBoxes(page) {
  return page.evaluate(() => {
    // The demo's main view: the first canvas of the right-hand column (the 3D view, or hermite's curve).
    const view = document.querySelector('.main canvas')?.getBoundingClientRect();
    const controls = document.querySelector('.controls fieldset')?.getBoundingClientRect();
    return { view: view && { top: view.top, bottom: view.bottom, left: view.left, right: view.right }, controls: controls && { top: controls.top } };
  });
}

/** Every audit of one (demo, language, frame), on one page of `app` (tests/e2e/lib/app.mjs). */
export async function audit(app, { demo, lang, frame }) {
  const f = FRAMES[frame];
  const where = `${demo} (${lang}, ${frame} ${f.width} px)`;
  const { page } = await app.page();
  await page.setViewportSize({ width: f.width, height: f.height });
  await page.goto(`${app.url}?demo=${demo}&lang=${lang}&backend=webgl2${f.embed ? '&embed=1' : ''}`);
  await ready(page);

  // The math font first: axe's colour contrast and the layout are judged with the page's own fonts in.
  const math = await formulaFont(page);
  assert.ok(math.text.length > 0, `${where} shows no formula`);
  assert.match(math.family, /^"?Playground Math"?,/, `${where}: formulas are set in ${math.family}`);
  assert.equal(math.loaded, 'loaded', `${where}: the math font is ${math.loaded ?? 'not declared'}`);
  const missing = [...new Set(math.text)].filter((c) => !MATH_TEXT.includes(c));
  assert.deepEqual(missing, [], `${where}: characters missing from the math font: add them to MATH_TEXT in scripts/lib/math-font.mjs and run npm run font`);
  // As the Polish page writes them (a vector's components split by semicolons there, commas in English).
  if (lang === 'pl') for (const formula of FORMULAS[demo] ?? []) assert.ok(math.compact.includes(formula), `${where}: the formula ${formula} is not on the page`);

  assert.deepEqual(await axeViolations(page), [], `${where}: axe-core's WCAG 2.1 A/AA violations`);
  assert.deepEqual(await smallTargets(page), [], `${where}: controls smaller than 24 × 24 px`);

  if (lang === 'pl') {
    polishFaults(await pageText(page), where);
    // The other parts of a demo that shows one at a time, chosen in the page (no reload); then back.
    const parts = PARTS[demo] ?? [];
    if (parts.length) {
      const first = await page.inputValue('select[name="part"]');
      for (const part of parts.filter((p) => p !== first)) {
        await page.selectOption('select[name="part"]', part);
        await settled(page);
        polishFaults(await pageText(page), `${where}, part ${part}`);
      }
      await page.selectOption('select[name="part"]', first);
      await settled(page);
    }
  }

  const plain = await overflow(page);
  await page.screenshot({ path: screenshotPath(`${frame}-${demo}-${lang}`), fullPage: true });
  assert.ok(plain.over <= 1, `${where}: ${plain.over} px wider than ${f.width} px: ${plain.culprits.join('; ')}`);

  if (f.embed) {
    // The README's iframe: 900×560, the same page resized as a course page's frame would be.
    await page.setViewportSize({ width: 900, height: 560 });
    await settled(page);
    const box = await embedBoxes(page);
    await page.screenshot({ path: screenshotPath(`embed-900-${demo}-${lang}`) });
    assert.ok(box.view, `${where}: no view`);
    assert.ok(box.view.top >= 0 && box.view.bottom <= 560 + 1, `${where} at 900×560: the view spans ${box.view.top}–${box.view.bottom} px of a 560 px frame`);
    assert.ok(box.view.right <= 900 + 1, `${where} at 900×560: the view is cut at the right (${box.view.right} px)`);
    assert.ok(box.controls.top < 560 / 2, `${where} at 900×560: the controls start at ${box.controls.top} px`);
    await page.setViewportSize({ width: f.width, height: f.height });
  }

  // Last, as it changes every element's font: a constructed style sheet (the page's Content-Security-Policy
  // refuses inline <style>, which addStyleTag would add, and the test must not switch the policy off).
  await page.evaluate((css) => {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(css);
    document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
  }, WIDE_FONT_CSS);
  assert.match(await page.evaluate(() => getComputedStyle(document.body).fontFamily), /DejaVu Sans Mono/, 'the wide font was not applied');
  await settled(page);
  const wide = await overflow(page);
  if (wide.over > 1) await page.screenshot({ path: screenshotPath(`${frame}-${demo}-${lang}-wide-font`), fullPage: true });
  assert.ok(wide.over <= 1, `${where}, wide font: ${wide.over} px wider than ${f.width} px: ${wide.culprits.join('; ')}`);
}

/** The index page in `lang`: axe, and in Polish its words. */
export async function auditIndex(app, lang) {
  const { page } = await app.page();
  await page.goto(`${app.url}?lang=${lang}`);
  await page.waitForSelector('.cards a[data-demo]');
  assert.deepEqual(await axeViolations(page), [], `the index (${lang}): axe-core's violations`);
  if (lang === 'pl') assert.deepEqual(englishWords(await pageText(page)), [], 'English in the Polish index');
}
