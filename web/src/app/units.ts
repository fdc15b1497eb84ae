// The one conversion of units the pages make: degrees, as the sliders and readouts show angles, to the
// radians the math API takes. Pure (no DOM), so that the models and their tests import it too.

/** One degree in radians: multiply degrees by it, divide radians by it. */
export const DEG = Math.PI / 180;
