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
  keyframes: ['time', '4.5'],
  kinematics: ['t1-x', '-2.5'],
  mocap: ['t', '2.3'],
  'rigid-body': ['t', '3'],
  dynamics: ['t', '2.5'],
  elastic: ['body', 'jelly'],
};

/** Sets the control `name` to `value` (a select's option or an input's value), firing its events. */
export async function move(page, name, value) {
  const el = page.locator(`[name="${name}"]`).first();
  if ((await el.evaluate((e) => e.tagName)) === 'SELECT') await el.selectOption(value);
  else await el.fill(value);
}

/** The text of every readout on the page, joined. */
export const readouts = (page) => page.$$eval('.readout', (els) => els.map((e) => e.textContent).join('|'));
