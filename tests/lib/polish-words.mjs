// The English-word check for Polish text, shared by the unit test of every Polish string table
// (web/src/app/strings.test.ts, npm test) and the browser audit of every Polish page (tests/e2e/lib/audit.mjs).

/**
 * What the lecture itself writes in English (slide headings, "Ease In", "Gimbal lock", „Up”, the slide-10
 * caption's yaw/pitch/roll, given in parentheses after the Polish noun), and names: removed before checking.
 */
export const ALLOWED = [
  /Yaw, pitch, roll/g, /\((?:yaw|pitch|roll|keyframing|rigid body|articulated rigid body|camera viewpoint)\)/g, /Motion capture/g, /gimbal lock/gi, /ease[- ]in(?:\/out|-out)?/gi, /„[Uu]p”/g,
  /\b(?:slerp|lerp|nlerp|squad|Hermite(?:’a)?|Bézier(?:a)?|Catmull-Rom|JSON|WebGPU|WebGL2|Horn|Shepperd|fps)\b/g,
  /\b[a-z]+[A-Z][A-Za-z0-9]*\b/g, // API names such as mat3ToYpr
  /\b(?:three\.js|gl-matrix|glTF(?:ast)?|Unity)\b/g, /\b[\w.]*[A-Z][\w.]*\(/g, /„rotation”/g, // tools and the code they take
  /\b(?:LINEAR|STEP|CUBICSPLINE)\b/g, /\((?:translation, rotation)\)/g, // the glTF spec's own names
];

/** English words that have no business in a Polish page (none of them is also a Polish word). */
export const ENGLISH = [
  'the', 'and', 'of', 'with', 'from', 'for', 'is', 'are', 'this', 'that', 'forward', 'up', 'camera', 'linear', 'naive',
  'robust', 'details', 'step', 'time', 'speed', 'angle', 'axis', 'target', 'filter', 'play', 'pause', 'reset', 'view',
  'branch', 'way', 'key', 'keys', 'mode', 'yaw', 'pitch', 'roll', 'lock', 'drawn', 'circle', 'eight', 'stop', 'short',
  'long', 'euler', 'error', 'mean', 'distance', 'rotation', 'matrix', 'quaternion', 'ship', 'ghost', 'ghosts', 'nose',
  'wing', 'left', 'right', 'down', 'export', 'loading', 'retry', 'copy', 'no', 'yes', 'not', 'frames', 'second',
];
const ENGLISH_RE = new RegExp(`(?<![\\p{L}])(${ENGLISH.join('|')})(?![\\p{L}])`, 'giu');

/** The English words (each once) in a Polish `text`, after the allowed terms are taken out. */
export function englishWords(text) {
  let t = text;
  for (const re of ALLOWED) t = t.replace(re, ' ');
  return [...new Set([...t.matchAll(ENGLISH_RE)].map((m) => m[1]))];
}
