// The demos the e2e tests visit, each with one control to move: a range input's (or select's) name and
// the value to set.
export const DEMOS = {
  hermite: ['u', '3.6'],
  follow: ['alpha', '0.3'],
  orientation: ['part', 'up'],
  ypr: ['ypr-yaw', '120'],
  'euler-troubles': ['t', '0.9'],
  quaternions: ['angle', '160'],
  'quat-matrix': ['angle', '120'],
  slerp: ['t', '1'],
  'quaternion-sphere': ['t', '0.9'],
  convert: ['text', '10, 80, -40'],
  keyframes: ['time', '4.5'],
  kinematics: ['t1-x', '-2.5'],
  mocap: ['t', '2.3'],
  'rigid-body': ['t', '3'],
  dynamics: ['t', '2.5'],
  elastic: ['body', 'jelly'],
  particles: ['preset', 'fluid'],
  sky: ['hour', '18'],
};

/** Sets the control `name` to `value` (a select's option or an input's value), firing its events. */
export async function move(page, name, value) {
  const el = page.locator(`[name="${name}"]`).first();
  if ((await el.evaluate((e) => e.tagName)) === 'SELECT') await el.selectOption(value);
  else await el.fill(value);
}

/** The text of every readout on the page, joined. */
export const readouts = (page) => page.$$eval('.readout', (els) => els.map((e) => e.textContent).join('|'));

const SUPERSCRIPT = { '⁻': '-', '⁰': '0', '¹': '1', '²': '2', '³': '3', '⁴': '4', '⁵': '5', '⁶': '6', '⁷': '7', '⁸': '8', '⁹': '9' };

/**
 * A number as the page writes it (ui/numbers.ts): a decimal comma in Polish, a real minus, `a · 10ⁿ`, and a
 * trailing unit of J, s or ° dropped.
 */
export function shownNumber(text) {
  const t = text.replace(/\u2212/g, '-').replace(',', '.').replace(/\s/g, '').replace(/(J|s|°)$/, '');
  const m = t.match(/^(-?[\d.]+)·10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)$/);
  return m ? Number(m[1]) * 10 ** Number([...m[2]].map((c) => SUPERSCRIPT[c]).join('')) : Number.parseFloat(t);
}
