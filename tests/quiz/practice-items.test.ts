// Issue 21 items 6, 8, 12, 13, 14 and issue 18 items 17–19 in the exercises: ordinals, one step numbering,
// the order mistake named only when it is one, one naming of polygon edges, the viewer's drawn side, German
// labels, real subscripts (also in the Moodle export).
import { describe, expect, it } from 'vitest';
import { checkExercise, exerciseType, stepNumber, type Exercise } from '../../src/quiz';
import { toMoodleXml } from '../../src/quiz/moodle';
import { plainText, richHtml, richText } from '../../src/quiz/subscripts';
import { ordinal } from '../../src/services/ordinal';

const gen = (id: string, seed: number, level: 1 | 2 | 3): Exercise => exerciseType(id)!.generate(seed, level);
const seeds = Array.from({ length: 60 }, (_, i) => i + 1);

describe('ordinals', () => {
  it('English suffixes by the ordinal rule, German with a full stop', () => {
    const en = [1, 2, 3, 4, 11, 12, 13, 21, 22, 23, 101, 111, 112].map((n) => ordinal(n, 'en'));
    expect(en).toEqual([
      '1st',
      '2nd',
      '3rd',
      '4th',
      '11th',
      '12th',
      '13th',
      '21st',
      '22nd',
      '23rd',
      '101st',
      '111th',
      '112th',
    ]);
    expect(ordinal(3, 'de')).toBe('3.');
  });

  it('the Bresenham D exercise says "after 1 step … 1st pixel", "after 3 steps … 3rd pixel"', () => {
    const seen = new Set<number>();
    for (const seed of seeds) {
      const ex = gen('bresenham-d', seed, 2);
      const k = Number(/after (\d+) step/.exec(ex.question.en)?.[1]);
      seen.add(k);
      expect(ex.question.en).toContain(
        `after ${k} ${k === 1 ? 'step' : 'steps'}, i.e. after the decision at the ${ordinal(k, 'en')} pixel`,
      );
      expect(ex.question.de).toContain(
        `nach ${k} ${k === 1 ? 'Schritt' : 'Schritten'}, also nach der Entscheidung beim ${k}. gesetzten`,
      );
      expect(ex.question.en).not.toMatch(/\(s\)|\b(1|2|3)th\b/);
    }
    expect([...seen].some((k) => k === 1) && [...seen].some((k) => k === 3)).toBe(true);
  });
});

describe('one numbering for the trace and the solution list', () => {
  it('bresenham-d: the wrong D points at step k, and the step quoted is headed "Step k"', () => {
    for (const seed of seeds.slice(0, 20)) {
      const ex = gen('bresenham-d', seed, 3);
      const k = Number(/after (\d+) step/.exec(ex.question.en)?.[1]);
      const res = checkExercise(ex, { D: '999' });
      const shown = stepNumber(ex, res.firstWrongStep!);
      expect(shown).toBe(k);
      expect(ex.solution[res.firstWrongStep!]?.text.en).toMatch(new RegExp(`^Step ${k}: pixel`));
      expect(ex.solution[0]?.text.en).toMatch(/^Step 0: octant/);
    }
  });

  it('bresenham-pixels: every solution step n is shown as number n; a missing pixel names its own step', () => {
    for (const seed of seeds.slice(0, 20)) {
      const ex = gen('bresenham-pixels', seed, 3);
      ex.solution.forEach((s, i) => expect(s.text.en.startsWith(`Step ${stepNumber(ex, i)}: `)).toBe(true));
      const f = ex.fields[0]!;
      if (f.kind !== 'pixels') throw new Error('pixels field');
      // Leave out the third pixel: the step named is the one that sets it.
      const given = f.expected
        .filter((_, i) => i !== 2)
        .map(([x, y]) => `(${x},${y})`)
        .join(' ');
      const res = checkExercise(ex, { pixels: given });
      const [x, y] = f.expected[2]!;
      expect(stepNumber(ex, res.firstWrongStep!)).toBe(3);
      expect(ex.solution[res.firstWrongStep!]?.text.en).toContain(`Step 3: pixel (${x}, ${y})`);
    }
  });
});

describe('transform-compose', () => {
  const answer = (ex: Exercise, value: (id: string) => number): Record<string, string> =>
    Object.fromEntries(ex.fields.map((f) => [f.id, String(value(f.id))]));
  const orderStep = (ex: Exercise): number =>
    ex.solution.findIndex((s) => s.text.en.startsWith('The factor applied first'));

  it('names the order step only for the product in the other order', () => {
    let slips = 0;
    for (const seed of seeds) {
      const ex = gen('transform-compose', seed, 2);
      const identity = checkExercise(
        ex,
        answer(ex, (id) => (id[1] === id[2] ? 1 : 0)),
      );
      if (!identity.correct) {
        expect(identity.firstWrongStep).not.toBe(orderStep(ex));
        expect(ex.solution[identity.firstWrongStep!]?.text.en).toMatch(/^Multiplied out/);
      }
      for (const m of ex.mistakes ?? []) {
        slips++;
        const res = checkExercise(
          ex,
          answer(ex, (id) => m.values[id] ?? NaN),
        );
        expect(res.correct).toBe(false);
        expect(res.firstWrongStep).toBe(orderStep(ex));
      }
    }
    expect(slips).toBeGreaterThan(20);
  });

  it('the product in the other order is the reversed product, checked by hand for two scalings that commute', () => {
    // Find two scalings: they commute, so no order mistake can be named.
    let found = false;
    for (let seed = 1; seed < 2000 && !found; seed++) {
      const ex = gen('transform-compose', seed, 1);
      if ((ex.question.en.match(/scaling by/g) ?? []).length === 2) {
        found = true;
        expect(ex.mistakes).toEqual([]);
      }
    }
    expect(found).toBe(true);
  });

  it('uses no negative scaling factors (reflections stay their own operation)', () => {
    for (const seed of seeds)
      for (const m of gen('transform-compose', seed, 3).question.en.matchAll(
        /scaling by \(([^,]+), ([^)]+)\)/g,
      )) {
        expect(Number(m[1])).toBeGreaterThan(0);
        expect(Number(m[2])).toBeGreaterThan(0);
      }
  });
});

describe('scanline exercises name vertices and edges alike', () => {
  for (const id of ['scanline-aet', 'scanline-et']) {
    it(`${id}: vertices A, B, …, edges AB, …, visible row labels, entering edges by name`, () => {
      for (const seed of seeds.slice(0, 20)) {
        const ex = gen(id, seed, 3);
        expect(ex.question.en).not.toMatch(/P\d/);
        expect(ex.question.en).toMatch(/^Polygon A = \(/);
        if (ex.layout.kind !== 'table') throw new Error('table layout');
        const labels = ex.layout.rowLabels ?? [];
        expect(labels).toHaveLength(ex.layout.rows.length);
        ex.layout.rows.forEach((row, i) => {
          const f = ex.fields.find((x) => x.id === row[0]);
          expect(f?.label.en.startsWith(`${labels[i]}:`)).toBe(true);
          expect(labels[i]).toMatch(/^[A-E]{2}$/);
        });
        for (const s of ex.solution) expect(s.text.en).not.toMatch(/entered: \d/);
      }
      if (id === 'scanline-aet')
        expect(gen(id, 1, 3).solution.some((s) => /entered: [A-E]{2}/.test(s.text.en))).toBe(true);
    });
  }
});

describe('shading-phong', () => {
  it('describes the side the viewer is drawn on: r·v follows from the described angles', () => {
    const D = Math.PI / 180;
    const sides = new Set<string>();
    for (const seed of seeds) {
      const ex = gen('shading-phong', seed, 2);
      const q = ex.question.en;
      const d = Number(/at (\d+)° to the normal \(direction/.exec(q)?.[1]);
      const m =
        /viewer stands at (\d+)° to the normal on (the other side \(−x\)|the same side as the light \(\+x\))/.exec(
          q,
        );
      const above = q.includes('viewer is straight above');
      expect(m !== null || above).toBe(true);
      const phi = above ? 0 : Number(m?.[1]);
      const same = m?.[2]?.startsWith('the same') ?? false;
      sides.add(above ? 'above' : same ? 'same' : 'other');
      // The reflected light leaves at d° on the −x side: r·v = cos(d − φ) opposite the light, cos(d + φ) beside it.
      const rv = Math.cos((same ? d + phi : d - phi) * D);
      const shown = Number(/r·v = (-?[\d.]+)/.exec(ex.solution[2]!.text.en)?.[1]);
      expect(shown).toBeCloseTo(rv, 3);
    }
    expect(sides.has('same') && sides.has('other')).toBe(true);
  });

  it('labels its fields in German in the German texts', () => {
    const ex = gen('shading-phong', 4, 1);
    expect(ex.fields.map((f) => f.label.de)).toEqual(['ambient', 'diffus', 'spekular', 'Summe']);
    expect(ex.fields.map((f) => f.label.en)).toEqual(['ambient', 'diffuse', 'specular', 'sum']);
  });
});

describe('sub- and superscripts in exercise texts', () => {
  it('splits "k_a = 0.1, n_s = 8", "M_x", "x_{inters}" and "max(0, r·v)^n_s" into scripts', () => {
    expect(richText('k_a = 0.1, n_s = 8')).toEqual([
      'k',
      { sub: ['a'] },
      ' = 0.1, n',
      { sub: ['s'] },
      ' = 8',
    ]);
    expect(richText('= M_x.')).toEqual(['= M', { sub: ['x'] }, '.']);
    expect(richText('x_{inters} = 3')).toEqual(['x', { sub: ['inters'] }, ' = 3']);
    expect(richText('max(0, r·v)^n_s')).toEqual(['max(0, r·v)', { sup: ['n', { sub: ['s'] }] }]);
    expect(richText('10^-3')).toEqual(['10', { sup: ['-3'] }]);
    expect(richText('Answer: ____ and a _b')).toEqual(['Answer: ____ and a _b']);
    expect(plainText('at y_scan = 1, k_a·I_a')).toBe('at y scan = 1, k a·I a');
  });

  it('no raw "_" or "^" between letters in any exercise text once split', () => {
    const raw = /[\p{L}\p{N})]\s*[_^]\s*[\p{L}\p{N}{]/u;
    for (const id of ['shading-phong', 'transform-compose', 'scanline-aet', 'scanline-et', 'raster-wu']) {
      const ex = gen(id, 5, 3);
      const texts = [ex.question, ...ex.fields.map((f) => f.label), ...ex.solution.map((s) => s.text)];
      for (const t of texts) {
        const flat = (parts: ReturnType<typeof richText>): string =>
          parts
            .map((p) => (typeof p === 'string' ? p : 'sub' in p ? `‹${flat(p.sub)}›` : `«${flat(p.sup)}»`))
            .join('');
        expect(flat(richText(t.en))).not.toMatch(raw);
      }
    }
  });

  it('the Moodle export writes them as <sub>/<sup> and numbers the steps as the app does', () => {
    const xml = toMoodleXml([gen('shading-phong', 4, 2), gen('bresenham-pixels', 3, 1)], 'en', 'x');
    expect(xml).toContain('k<sub>a</sub> = ');
    expect(xml).not.toMatch(/\bk_a\b/);
    expect(xml).toContain('<ol start="0"><li>Step 0: octant');
    expect(richHtml('a<b_c', (s) => s.replace(/</g, '&lt;'))).toBe('a&lt;b<sub>c</sub>');
  });
});
