// The rest of the audit matrix (tests/e2e/lib/audit.mjs): every (demo, language, frame) that the default
// tier's tests/e2e/audit.test.mjs does not visit, so that the two tiers together audit all of them.
import { describe, test } from 'node:test';
import { usePlayground } from '../e2e/lib/app.mjs';
import { SOAK_MATRIX, audit } from '../e2e/lib/audit.mjs';

const app = usePlayground();

describe('every demo in every language and frame, audited in one visit', () => {
  for (const c of SOAK_MATRIX) test(`${c.demo} (${c.lang}, ${c.frame})`, () => audit(app, c));
});
