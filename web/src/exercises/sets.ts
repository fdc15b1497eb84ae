// Problem sets in a link: the set itself (a lecturer's list of exercises), the student's answers so far and the
// student's seed all travel in the URL, base64url-encoded JSON. Nothing is stored or sent anywhere else.

/** One exercise of a set: which one, its variant (a seed; 0 for the slide's own numbers; none: the student's own), a note. */
export interface SetItem {
  demo: string;
  exercise: string;
  seed?: number;
  /** Replaces the exercise's tolerance. */
  tolerance?: number;
  /** Narrows the ranges the numbers are drawn from: `[min, max]` per parameter, within the exercise's own. */
  ranges?: Record<string, [number, number]>;
  note?: string;
}

export interface ProblemSet {
  /** The format's version. */
  v: 1;
  title?: string;
  items: SetItem[];
}

/** A student's answer to one item: numbers or a choice's id, and the milliseconds from opening to checking. */
export interface Answered {
  a: number[] | string;
  ms: number;
}

const MAX_ITEMS = 50;

function toBase64Url(text: string): string {
  const bytes = new TextEncoder().encode(text);
  let bin = '';
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): string {
  const bin = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  return new TextDecoder().decode(Uint8Array.from(bin, (c) => c.charCodeAt(0)));
}

export const encodeSet = (set: ProblemSet): string => toBase64Url(JSON.stringify(set));

const isId = (v: unknown): v is string => typeof v === 'string' && /^[a-z][a-z0-9-]{0,31}$/.test(v);
const optionalNumber = (v: unknown) => v === undefined || (typeof v === 'number' && Number.isFinite(v));

/** The set in `text`, or null when it is not one: checked field by field, as anything from a URL. */
export function decodeSet(text: string): ProblemSet | null {
  let raw: unknown;
  try { raw = JSON.parse(fromBase64Url(text)); } catch { return null; }
  return validSet(raw);
}

/** `raw` (a parsed JSON file or link) as a set, or null. */
export function validSet(raw: unknown): ProblemSet | null {
  if (typeof raw !== 'object' || raw === null) return null;
  const r = raw as { v?: unknown; title?: unknown; items?: unknown };
  if (r.v !== 1 || !Array.isArray(r.items) || r.items.length === 0 || r.items.length > MAX_ITEMS) return null;
  if (r.title !== undefined && (typeof r.title !== 'string' || r.title.length > 200)) return null;
  const items: SetItem[] = [];
  for (const it of r.items as unknown[]) {
    if (typeof it !== 'object' || it === null) return null;
    const i = it as Record<string, unknown>;
    if (!isId(i.demo) || !isId(i.exercise) || !optionalNumber(i.seed) || !optionalNumber(i.tolerance)) return null;
    if (i.note !== undefined && (typeof i.note !== 'string' || i.note.length > 500)) return null;
    if (i.seed !== undefined && (!Number.isInteger(i.seed) || (i.seed as number) < 0 || (i.seed as number) > 2147483647)) return null;
    if (i.tolerance !== undefined && !((i.tolerance as number) > 0)) return null;
    const ranges = validRanges(i.ranges);
    if (ranges === null) return null;
    items.push({ demo: i.demo, exercise: i.exercise, ...(i.seed === undefined ? {} : { seed: i.seed as number }),
      ...(i.tolerance === undefined ? {} : { tolerance: i.tolerance as number }), ...(i.note === undefined ? {} : { note: i.note as string }),
      ...(ranges === undefined ? {} : { ranges }) });
  }
  return { v: 1, ...(r.title === undefined ? {} : { title: r.title as string }), items };
}

/** An item's `ranges` (absent, or up to 12 parameters each `[min, max]` with min ≤ max), or null when malformed. */
function validRanges(v: unknown): Record<string, [number, number]> | undefined | null {
  if (v === undefined) return undefined;
  if (typeof v !== 'object' || v === null || Array.isArray(v)) return null;
  const entries = Object.entries(v as Record<string, unknown>);
  if (entries.length > 12) return null;
  const out: Record<string, [number, number]> = {};
  for (const [k, r] of entries) {
    if (!/^\w{1,16}$/.test(k) || !Array.isArray(r) || r.length !== 2) return null;
    const [lo, hi] = r as unknown[];
    if (typeof lo !== 'number' || typeof hi !== 'number' || !Number.isFinite(lo) || !Number.isFinite(hi) || lo > hi) return null;
    out[k] = [lo, hi];
  }
  return out;
}

export const encodeAnswers = (a: readonly (Answered | null)[]): string => toBase64Url(JSON.stringify(a));

/** The answers in `text` (one per item so far), or none when there are none or they cannot be read. */
export function decodeAnswers(text: string | null): (Answered | null)[] {
  if (!text) return [];
  try {
    const raw = JSON.parse(fromBase64Url(text)) as unknown;
    if (!Array.isArray(raw) || raw.length > MAX_ITEMS) return [];
    return raw.map((x: unknown) => {
      if (typeof x !== 'object' || x === null) return null;
      const { a, ms } = x as { a?: unknown; ms?: unknown };
      const ok = (typeof a === 'string' && a.length < 64) || (Array.isArray(a) && a.length <= 16 && a.every((v) => typeof v === 'number' && Number.isFinite(v)));
      return ok && typeof ms === 'number' && Number.isFinite(ms) ? { a: a as number[] | string, ms } : null;
    });
  } catch {
    return [];
  }
}
