// Polish first: every demo's Polish page (each of its parts) shows no English word outside the lecture's own
// English terms, and writes its numbers with a decimal comma; the index too.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { ready, usePlayground } from './lib/app.mjs';
import { DEMOS } from './lib/demos.mjs';

const app = usePlayground();

/** The pages to read: every demo, and each part of the demos that show one part at a time. */
const PAGES = Object.keys(DEMOS).flatMap((d) =>
  d === 'orientation' ? [`${d}&part=up`, `${d}&part=avg`] : d === 'euler-troubles' ? [`${d}&part=wrap`, `${d}&part=twins`, `${d}&part=lock`] : [d],
);

/**
 * What the lecture itself writes in English (slide headings, "Ease In", "Gimbal lock", „Up”, the slide-10
 * caption's yaw/pitch/roll, given in parentheses after the Polish noun), and names: removed before checking.
 */
const ALLOWED = [
  /Yaw, pitch, roll/g, /\((?:yaw|pitch|roll|keyframing|rigid body|articulated rigid body|camera viewpoint)\)/g, /Motion capture/g, /gimbal lock/gi, /ease[- ]in(?:\/out|-out)?/gi, /„[Uu]p”/g,
  /\b(?:slerp|lerp|nlerp|squad|Hermite(?:’a)?|Bézier(?:a)?|Catmull-Rom|JSON|WebGPU|WebGL2|Horn|Shepperd|fps)\b/g,
  /\b[a-z]+[A-Z][A-Za-z0-9]*\b/g, // API names such as mat3ToYpr
  /\b(?:LINEAR|STEP|CUBICSPLINE)\b/g, /\((?:translation, rotation)\)/g, // the glTF spec's own names
];

/** English words that have no business in a Polish page (none of them is also a Polish word). */
const ENGLISH = [
  'the', 'and', 'of', 'with', 'from', 'for', 'is', 'are', 'this', 'that', 'forward', 'up', 'camera', 'linear', 'naive',
  'robust', 'details', 'step', 'time', 'speed', 'angle', 'axis', 'target', 'filter', 'play', 'pause', 'reset', 'view',
  'branch', 'way', 'key', 'keys', 'mode', 'yaw', 'pitch', 'roll', 'lock', 'drawn', 'circle', 'eight', 'stop', 'short',
  'long', 'euler', 'error', 'mean', 'distance', 'rotation', 'matrix', 'quaternion', 'ship', 'ghost', 'ghosts', 'nose',
  'wing', 'left', 'right', 'down', 'export', 'loading', 'retry', 'copy', 'no', 'yes', 'not', 'frames', 'second',
];
const ENGLISH_RE = new RegExp(`(?<![\\p{L}])(${ENGLISH.join('|')})(?![\\p{L}])`, 'giu');

/** Every text a student can see or hear: the visible text, option labels, accessible names, placeholders, titles. */
function pageText(page) {
  return page.evaluate(() => {
    const attrs = [...document.querySelectorAll('[aria-label], [placeholder], [title], option')].map((e) =>
      [e.getAttribute('aria-label'), e.getAttribute('placeholder'), e.getAttribute('title'), e.tagName === 'OPTION' ? e.textContent : null].filter(Boolean).join(' | '),
    );
    // biome-ignore lint/performance/useDomNodeTextContent: innerText is the text shown (hidden parts left out), which is the point
    return `${document.body.innerText}\n${attrs.join('\n')}`;
  });
}

function englishWords(text) {
  let t = text;
  for (const re of ALLOWED) t = t.replace(re, ' ');
  return [...new Set([...t.matchAll(ENGLISH_RE)].map((m) => m[1]))];
}

describe('Polish pages', () => {
  test('the index', async () => {
    const { page } = await app.page();
    await page.goto(`${app.url}?lang=pl`);
    await page.waitForSelector('main.index');
    assert.deepEqual(englishWords(await pageText(page)), []);
  });

  for (const p of PAGES) {
    test(`${p}: no English words, decimal commas`, async () => {
      const { page } = await app.page();
      await page.goto(`${app.url}?demo=${p}&lang=pl&backend=webgl2`);
      await ready(page);
      const text = await pageText(page);
      assert.deepEqual(englishWords(text), [], `English in the Polish page ${p}`);
      // A version name keeps its point in Polish too (glTF 2.0).
      const points = [...text.replace(/glTF 2\.0/g, 'glTF').matchAll(/\d\.\d+/g)].map((m) => m[0]);
      assert.deepEqual(points, [], `${p}: numbers with a decimal point in Polish`);
      // A list of decimal-comma numbers separated by commas cannot be read: Polish lists use semicolons.
      const ambiguous = [...text.matchAll(/\d,\d+°?, -?\d+,\d/g)].map((m) => m[0]);
      assert.deepEqual(ambiguous, [], `${p}: decimal-comma numbers in a comma-separated list`);
      assert.match(text, /\d,\d/, `${p}: no number with a decimal comma at all`);
      assert.doesNotMatch(text, /\p{L}_/u, `${p}: a TeX-style underscore in the visible text`);
    });
  }
});

test('the word check catches English and lets the lecture\'s terms through', () => {
  assert.deepEqual(englishWords('forward i up oraz q (camera)'), ['forward', 'up', 'camera']);
  assert.deepEqual(englishWords('odchylenie (yaw), gimbal lock, kierunek „Up”, slerp i mat3ToYpr'), []);
});

/** Each slide's formulas, as the MathML's text reads without spaces, that the demo must typeset. */
const FORMULAS = {
  hermite: ['H0=(1+2u)(1−u)2', 'H1=u(1−u)2', 'H2=−u2(1−u)', 'H3=u2(3−2u)', 'q(u)=x0H0(u)+v0H1(u)+v1H2(u)+x1H3(u)', 'q(u)=p0H0+3(p1−p0)H1+3(p3−p2)H2+p3H3'],
  quaternions: ['‖q‖²=q02+q12+q22+q32', 'θ=2arccosq0', 'u=(q1;q2;q3)/sin(θ/2)', 'q*=q0−q1i−q2j−q3k', 'q−1=q*/‖q‖²', 'ℝ3⊂ℚ'],
  'quat-matrix': ['MR=', 'm2,1+m1,2', 'm3,2−m2,3', 'TrM', 'i↦qiq−1'],
  slerp: ['slerp(q1,q2,α)=sin((1−α)φ)sinφ·q1+sin(αφ)sinφ·q2', 'cosφ=q1·q2'],
  follow: ['ci+1=(1−α)ci+αTi+1', 'vi=(ci−ci−1)/Δt', 'c′i+1=ci+viΔt=2ci−ci−1', 'ci+1=(1−α)(2ci−ci−1)+αTi+1', 'α=1−e−Δt/τ'],
  keyframes: ['u=(t−t', 'Δt=t', 'H0=', 'q(t)=slerp(slerp(q'],
  'euler-troubles': ['(θy,θp,θr)~(θy±180°,−θp±180°,θr±180°)', '(0°,0°,0°)→(90°,−90°,−90°)'],
};

describe('the slides\' formulas, typeset', () => {
  for (const [demo, wanted] of Object.entries(FORMULAS)) {
    test(`${demo}: ${wanted.length} formulas as MathML`, async () => {
      const { page } = await app.page();
      await page.goto(`${app.url}?demo=${demo}&lang=pl&backend=webgl2`);
      await ready(page);
      const text = await page.$$eval('math', (ms) => ms.map((m) => m.textContent.replace(/\s+/g, '')).join(' '));
      for (const f of wanted) assert.ok(text.includes(f), `${demo}: ${f} is not on the page`);
    });
  }
});
