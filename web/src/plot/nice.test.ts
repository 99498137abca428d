import { describe, expect, it } from 'vitest';
import { formatFactor, formatLength, niceFloor, twoDigits } from './nice';

describe('niceFloor', () => {
  it('gives the largest 1, 2 or 5 × 10ⁿ not above x', () => {
    expect(niceFloor(7)).toBe(5);
    expect(niceFloor(5)).toBe(5);
    expect(niceFloor(4.99)).toBe(2);
    expect(niceFloor(2)).toBe(2);
    expect(niceFloor(1.99)).toBe(1);
    expect(niceFloor(199.99)).toBe(100);
    expect(niceFloor(0.0123)).toBeCloseTo(0.01, 15);
    expect(niceFloor(6432.1)).toBe(5000);
  });
  it('never exceeds x over many magnitudes', () => {
    for (let e = -9; e <= 9; e += 0.37) {
      const x = 10 ** e;
      const n = niceFloor(x);
      expect(n).toBeLessThanOrEqual(x * (1 + 1e-12));
      expect(n).toBeGreaterThan(x / 2.5 - 1e-300);
    }
  });
});

describe('twoDigits', () => {
  it('rounds to two significant digits without binary noise', () => {
    expect(twoDigits(18734)).toBe(19000);
    expect(twoDigits(78_912)).toBe(79000);
    expect(twoDigits(0.0012345)).toBe(0.0012);
    expect(twoDigits(1.25)).toBe(1.3);
    expect(String(twoDigits(0.12345))).toBe('0.12');
  });
});

describe('formatLength', () => {
  it('picks km, m, mm or µm so the number stays short, with a true minus', () => {
    expect(formatLength(5000)).toBe('5 km');
    expect(formatLength(12.3456)).toBe('12.3 m');
    expect(formatLength(0.0249)).toBe('24.9 mm');
    expect(formatLength(-0.00895)).toBe('\u22128.95 mm');
    expect(formatLength(3e-7)).toBe('0.3 µm');
    expect(formatLength(0)).toBe('0 m');
  });
});

describe('formatFactor', () => {
  it('groups thousands with thin spaces', () => {
    expect(formatFactor(79000)).toBe('79\u2009000');
    expect(formatFactor(1)).toBe('1');
    expect(formatFactor(2.5)).toBe('2.5');
    expect(formatFactor(1234567)).toBe('1\u2009234\u2009567');
  });
});
