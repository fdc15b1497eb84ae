import { describe, expect, test } from 'vitest';
import { formatParam, readNumbers, readPageParams } from './params';
import { browserLang } from './i18n';

describe('page parameters', () => {
  test('language follows the browser, lang= overrides it', () => {
    expect(readPageParams('', ['pl-PL', 'en']).lang).toBe('pl');
    expect(readPageParams('', ['de', 'en-GB']).lang).toBe('en');
    expect(readPageParams('?lang=en', ['pl']).lang).toBe('en');
    expect(browserLang([])).toBe('en');
  });

  test('malformed values fall back to defaults and are reported', () => {
    const p = readPageParams('?lang=xx&backend=<script>&embed=yes&demo=%3Cimg%20src%3Dx%3E', ['pl']);
    expect(p.lang).toBe('pl');
    expect(p.backend).toBe('auto');
    expect(p.embed).toBe(false);
    expect(p.demo).toBeNull();
    expect(p.invalid.sort()).toEqual(['backend', 'demo', 'embed', 'lang']);
  });

  test('numbers: wrong count, non-numbers and infinities are refused; values are clamped', () => {
    const invalid: string[] = [];
    const p = new URLSearchParams('a=1,2&b=1,x,3&c=1,Infinity,3&d=500,-500,7&e=1,,3');
    expect(readNumbers(p, 'a', [0, 0, 0], -180, 180, invalid)).toEqual([0, 0, 0]);
    expect(readNumbers(p, 'b', [0, 0, 0], -180, 180, invalid)).toEqual([0, 0, 0]);
    expect(readNumbers(p, 'c', [0, 0, 0], -180, 180, invalid)).toEqual([0, 0, 0]);
    expect(readNumbers(p, 'd', [0, 0, 0], -180, 180, invalid)).toEqual([180, -180, 7]);
    expect(readNumbers(p, 'e', [0, 0, 0], -180, 180, invalid)).toEqual([0, 0, 0]);
    expect(invalid).toEqual(['a', 'b', 'c', 'e']);
  });

  test('formatParam drops trailing zeros', () => {
    expect(formatParam(0.5)).toBe('0.5');
    expect(formatParam(120)).toBe('120');
    expect(formatParam(-0.33333333, 4)).toBe('-0.3333');
  });

  test('formatParam of a tiny negative is "0", not "-0" (which would read back as −0 and change the link)', () => {
    expect(formatParam(-5e-324, 2)).toBe('0');
    expect(formatParam(-0.004, 2)).toBe('0');
    expect(formatParam(-0)).toBe('0');
  });
});
