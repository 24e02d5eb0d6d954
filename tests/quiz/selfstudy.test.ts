// The self-study exercise types against independent references (closed forms, brute force, the lecture's
// formulas written out here), read back from the question a student sees; and every field perturbed alone.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { checkExercise, expectedText, exerciseType, type Exercise, type Level } from '../../src/quiz';

const NEW_TYPES = [
  'raster-wu',
  'raster-gouraud',
  'raster-edge',
  'transform-hierarchy',
  'transform-quaternion',
  'transform-euler',
  'viewing-clip',
  'viewing-camera',
  'shading-torrance',
  'raytrace-snell',
  'raytrace-slab',
  'raytrace-supersampling',
  'raytrace-bvh',
];
const DEG = Math.PI / 180;
const NUM = String.raw`(-?\d+(?:\.\d+)?)`;

function gen(id: string, seed: number, level: Level): Exercise {
  const t = exerciseType(id);
  if (t === undefined) throw new Error(`no type ${id}`);
  return t.generate(seed, level);
}
function expected(ex: Exercise): Record<string, number> {
  return Object.fromEntries(ex.fields.map((f) => [f.id, f.kind === 'pixels' ? NaN : f.expected]));
}
function nums(re: RegExp, s: string): number[] {
  const m = re.exec(s);
  if (m === null) throw new Error(`${re} not in: ${s}`);
  return m.slice(1).map(Number);
}
function points(s: string): Array<[number, number]> {
  return [...s.matchAll(/\((-?\d+(?:\.\d+)?), (-?\d+(?:\.\d+)?)\)/g)].map((m) => [
    Number(m[1]),
    Number(m[2]),
  ]);
}
/** Runs `check` for many seeds at each level. */
function forSeeds(levels: Level[], check: (seed: number, level: Level) => void, numRuns = 40): void {
  fc.assert(
    fc.property(fc.integer({ min: 0, max: 2 ** 31 - 1 }), fc.constantFrom(...levels), (seed, level) => {
      check(seed, level);
    }),
    { seed: 23, numRuns },
  );
}
const close = (a: number | undefined, b: number, digits = 6): void => expect(a).toBeCloseTo(b, digits);

describe('every field perturbed alone is flagged at that field and its step', () => {
  it.each(NEW_TYPES)('%s', (id) => {
    forSeeds(
      [1, 2, 3],
      (seed, level) => {
        const ex = gen(id, seed, level);
        const right = Object.fromEntries(ex.fields.map((f) => [f.id, expectedText(f)]));
        for (const f of ex.fields) {
          const wrong = { ...right };
          wrong[f.id] =
            f.kind === 'number'
              ? String(f.expected + f.tol + 0.5)
              : f.kind === 'choice'
                ? String((f.expected + 1) % f.options.length)
                : '';
          const res = checkExercise(ex, wrong);
          expect(res.fields.filter((r) => !r.correct).map((r) => r.id)).toEqual([f.id]);
          expect(res.firstWrongStep).toBe(f.kind === 'pixels' ? f.steps[0] : f.step);
          expect(res.firstWrongStep).toBeLessThan(ex.solution.length);
        }
      },
      15,
    );
  });
});

describe('independent references', () => {
  it('raster-wu: the ideal line’s fractional part splits the column', () => {
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('raster-wu', seed, level);
      const [ax, ay, bx, by] = nums(
        new RegExp(`from \\(${NUM}, ${NUM}\\) to \\(${NUM}, ${NUM}\\)`),
        ex.question.en,
      );
      const [c] = nums(/(?:column x|row y) = (-?\d+)/, ex.question.en);
      const steep = Math.abs(by! - ay!) > Math.abs(bx! - ax!);
      const ideal = steep
        ? ax! + ((c! - ay!) * (bx! - ax!)) / (by! - ay!)
        : ay! + ((c! - ax!) * (by! - ay!)) / (bx! - ax!);
      const e = expected(ex);
      expect(e.low).toBe(Math.floor(ideal));
      close(e.i0, 1 - (ideal - Math.floor(ideal)));
      close(e.i1, ideal - Math.floor(ideal));
    });
  });

  it('raster-gouraud: edge intersections, their intensities and the span blend', () => {
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('raster-gouraud', seed, level);
      const verts = [...ex.question.en.matchAll(/P\d = \((-?\d+), (-?\d+)\) with I = (\d+(?:\.\d+)?)/g)].map(
        (m): [number, number, number] => [Number(m[1]), Number(m[2]), Number(m[3])],
      );
      const [px, py] = nums(/pixel \((-?\d+), (-?\d+)\)/, ex.question.en);
      // Crossings of the row with each edge, half-open in y (lower end in, upper end out).
      const hits: Array<{ x: number; i: number }> = [];
      verts.forEach((a, k) => {
        const b = verts[(k + 1) % verts.length]!;
        const [lo, hi] = a[1] < b[1] ? [a, b] : [b, a];
        if (lo[1] === hi[1] || py! < lo[1] || py! >= hi[1]) return;
        const s = (py! - lo[1]) / (hi[1] - lo[1]);
        hits.push({ x: lo[0] + s * (hi[0] - lo[0]), i: lo[2] + s * (hi[2] - lo[2]) });
      });
      hits.sort((p, q) => p.x - q.x);
      const k = hits.findIndex((h, j) => j % 2 === 0 && h.x <= px! && px! < (hits[j + 1]?.x ?? -Infinity));
      const L = hits[k]!;
      const R = hits[k + 1]!;
      const e = expected(ex);
      close(e.xl, L.x);
      close(e.xr, R.x);
      close(e.il, L.i);
      close(e.ir, R.i);
      close(e.i, L.i + ((px! - L.x) / (R.x - L.x)) * (R.i - L.i));
    });
  });

  it('raster-edge: the fill rule gives the shared pixel to exactly one triangle; Cramer’s rule for the weights', () => {
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('raster-edge', seed, level);
      const pts = points(ex.question.en);
      const [A, B, C, , , R2, M, Pb] = pts;
      // Owned when the interior (the third vertex) lies towards +x of the edge, or above a horizontal edge.
      const owns = (p: [number, number], q: [number, number], third: [number, number]): boolean => {
        if (p[1] === q[1]) return third[1] > p[1];
        const xOnEdge = p[0] + ((third[1] - p[1]) * (q[0] - p[0])) / (q[1] - p[1]);
        return third[0] > xOnEdge;
      };
      const o1 = owns(A!, B!, C!);
      const o2 = owns(A!, B!, R2!);
      expect(o1).not.toBe(o2);
      expect(expected(ex).owner).toBe(o1 ? 0 : 1);
      // The asked-for point: p = αA + βB + γC, α + β + γ = 1, solved by Cramer's rule.
      const det = (B![0] - A![0]) * (C![1] - A![1]) - (C![0] - A![0]) * (B![1] - A![1]);
      const beta = ((Pb![0] - A![0]) * (C![1] - A![1]) - (C![0] - A![0]) * (Pb![1] - A![1])) / det;
      const gamma = ((B![0] - A![0]) * (Pb![1] - A![1]) - (Pb![0] - A![0]) * (B![1] - A![1])) / det;
      const e = expected(ex);
      close(e.a, 1 - beta - gamma);
      close(e.b, beta);
      close(e.g, gamma);
      expect(M).toEqual([(A![0] + B![0]) / 2, (A![1] + B![1]) / 2]);
    });
  });

  it('transform-hierarchy: the point through the written-out chain, child first', () => {
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('transform-hierarchy', seed, level);
      const mats = [
        ...ex.question.en.matchAll(/M_\w+ = T\((-?\d+), (-?\d+)\)·R\((-?\d+)°\)(?:·S\(([\d.]+)\))?/g),
      ].map((m) => ({
        tx: Number(m[1]),
        ty: Number(m[2]),
        phi: Number(m[3]) * DEG,
        s: m[4] === undefined ? 1 : Number(m[4]),
      }));
      let [x, y] = nums(/the point \((-?\d+), (-?\d+)\)/, ex.question.en) as [number, number];
      const e = expected(ex);
      mats.reverse().forEach((m, k) => {
        const sx = m.s * x;
        const sy = m.s * y;
        [x, y] = [
          Math.cos(m.phi) * sx - Math.sin(m.phi) * sy + m.tx,
          Math.sin(m.phi) * sx + Math.cos(m.phi) * sy + m.ty,
        ];
        close(e[`x${k}`], x);
        close(e[`y${k}`], y);
      });
    });
  });

  it('transform-quaternion: half angles, Rodrigues’ rotation, slerp at constant speed', () => {
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('transform-quaternion', seed, level);
      const e = expected(ex);
      const axis = /about the ([xyz]) axis/.exec(ex.question.en)?.[1] ?? '';
      if (level === 3) {
        const [a, b, t] = nums(
          /q_a turns by (-?\d+)°, q_b by (-?\d+)°.*slerp\(q_a, q_b, ([\d.]+)\)/,
          ex.question.en,
        );
        close(e.omega, (b! - a!) / 2, 4);
        close(e.w, Math.cos(((a! + t! * (b! - a!)) / 2) * DEG));
        close(e.angle, a! + t! * (b! - a!), 4);
        return;
      }
      const [deg] = nums(/rotation by (-?\d+)°/, ex.question.en);
      const n = [axis === 'x' ? 1 : 0, axis === 'y' ? 1 : 0, axis === 'z' ? 1 : 0];
      const h = (deg! / 2) * DEG;
      close(e.w, Math.cos(h));
      close(e.x, Math.sin(h) * n[0]!);
      close(e.y, Math.sin(h) * n[1]!);
      close(e.z, Math.sin(h) * n[2]!);
      if (level === 2) {
        const p = nums(/p = \((-?\d+), (-?\d+), (-?\d+)\)/, ex.question.en);
        // Rodrigues: p cos α + (n × p) sin α + n (n·p)(1 − cos α).
        const al = deg! * DEG;
        const cross = [
          n[1]! * p[2]! - n[2]! * p[1]!,
          n[2]! * p[0]! - n[0]! * p[2]!,
          n[0]! * p[1]! - n[1]! * p[0]!,
        ];
        const dot = n[0]! * p[0]! + n[1]! * p[1]! + n[2]! * p[2]!;
        const r = p.map(
          (v, i) => v * Math.cos(al) + cross[i]! * Math.sin(al) + n[i]! * dot * (1 - Math.cos(al)),
        );
        close(e.px, r[0]!);
        close(e.py, r[1]!);
        close(e.pz, r[2]!);
      }
    });
  });

  it('transform-euler: the entry of the written-out product, gimbal lock exactly at β = ±90°', () => {
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('transform-euler', seed, level);
      const [a, b, g] = nums(/α = (-?\d+)°, β = (-?\d+)°, γ = (-?\d+)°/, ex.question.en).map((v) => v * DEG);
      const [i, j] = nums(/row (\d), column (\d)/, ex.question.en);
      const Rx = [
        [1, 0, 0],
        [0, Math.cos(a!), -Math.sin(a!)],
        [0, Math.sin(a!), Math.cos(a!)],
      ];
      const Ry = [
        [Math.cos(b!), 0, Math.sin(b!)],
        [0, 1, 0],
        [-Math.sin(b!), 0, Math.cos(b!)],
      ];
      const Rz = [
        [Math.cos(g!), -Math.sin(g!), 0],
        [Math.sin(g!), Math.cos(g!), 0],
        [0, 0, 1],
      ];
      const mul = (A: number[][], B: number[][]): number[][] =>
        A.map((row) => [0, 1, 2].map((c) => row.reduce((s, v, k) => s + v * B[k]![c]!, 0)));
      const R = mul(mul(Rx, Ry), Rz);
      close(expected(ex).r, R[i! - 1]![j! - 1]!);
      const beta = Math.round(b! / DEG);
      expect(expected(ex).lock).toBe(Math.abs(beta) === 90 ? 1 : 0);
    });
  });

  it('viewing-clip: outcodes by hand, the verdict, Liang-Barsky for the cut segment; one Sutherland-Hodgman pass', () => {
    const rect = { xmin: 0, xmax: 8, ymin: 0, ymax: 6 };
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('viewing-clip', seed, level);
      const e = expected(ex);
      if (level === 3) {
        const poly = [...ex.question.en.matchAll(/P\d = \((-?\d+), (-?\d+)\)/g)].map((m) => [
          Number(m[1]),
          Number(m[2]),
        ]);
        const out: number[][] = [];
        poly.forEach((p, k) => {
          const s = poly[(k + poly.length - 1) % poly.length]!;
          const cut = (): number[] => [0, s[1]! + ((0 - s[0]!) * (p[1]! - s[1]!)) / (p[0]! - s[0]!)];
          if (s[0]! >= 0 && p[0]! >= 0) out.push(p);
          else if (s[0]! >= 0) out.push(cut());
          else if (p[0]! >= 0) out.push(cut(), p);
        });
        expect(ex.fields.length).toBe(2 * out.length);
        out.forEach((q, k) => {
          close(e[`x${k}`], q[0]!);
          close(e[`y${k}`], q[1]!);
        });
        return;
      }
      const [x0, y0, x1, y1] = nums(/P0 = \((-?\d+), (-?\d+)\) to P1 = \((-?\d+), (-?\d+)\)/, ex.question.en);
      const code = (x: number, y: number): string =>
        `${y > rect.ymax ? 1 : 0}${y < rect.ymin ? 1 : 0}${x > rect.xmax ? 1 : 0}${x < rect.xmin ? 1 : 0}`;
      const c0 = code(x0!, y0!);
      const c1 = code(x1!, y1!);
      expect(e.c0).toBe(Number(c0));
      expect(e.c1).toBe(Number(c1));
      const and = [0, 1, 2, 3].some((k) => c0[k] === '1' && c1[k] === '1');
      expect(e.verdict).toBe(c0 === '0000' && c1 === '0000' ? 0 : and ? 1 : 2);
      if (e.x0 !== undefined) {
        // Liang-Barsky: the visible parameter interval of the segment.
        const dx = x1! - x0!;
        const dy = y1! - y0!;
        let t0 = 0;
        let t1 = 1;
        for (const [p, q] of [
          [-dx, x0! - rect.xmin],
          [dx, rect.xmax - x0!],
          [-dy, y0! - rect.ymin],
          [dy, rect.ymax - y0!],
        ] as Array<[number, number]>) {
          if (p === 0) continue;
          const t = q / p;
          if (p < 0) t0 = Math.max(t0, t);
          else t1 = Math.min(t1, t);
        }
        close(e.x0, x0! + t0 * dx);
        close(e.y0, y0! + t0 * dy);
        close(e.x1, x0! + t1 * dx);
        close(e.y1, y0! + t1 * dy);
      }
    });
  });

  it('viewing-camera: u, v, w from the lecture’s definitions; the perspective matrix’s closed form', () => {
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('viewing-camera', seed, level);
      const e = expected(ex);
      if (level === 3) {
        const [fov, aspect, n, f] = nums(
          /fovy = (\d+)°, aspect = ([\d.]+), n = ([\d.]+), f = (\d+)/,
          ex.question.en,
        );
        const cot = 1 / Math.tan((fov! / 2) * DEG);
        close(e.p11, cot / aspect!);
        close(e.p22, cot);
        close(e.p33, -(f! + n!) / (f! - n!));
        close(e.p34, (-2 * f! * n!) / (f! - n!));
        return;
      }
      const [ex_, ey, ez, tx, ty, tz] = nums(
        /e = \((-?\d+), (-?\d+), (-?\d+)\), looking at \((-?\d+), (-?\d+), (-?\d+)\)/,
        ex.question.en,
      );
      const p = nums(/world point \((-?\d+), (-?\d+), (-?\d+)\)/, ex.question.en);
      const eye = [ex_!, ey!, ez!];
      const g = [tx! - ex_!, ty! - ey!, tz! - ez!];
      const len = Math.hypot(...g);
      const w = g.map((v) => -v / len);
      const up = [0, 1, 0];
      const cr = (a: number[], b: number[]): number[] => [
        a[1]! * b[2]! - a[2]! * b[1]!,
        a[2]! * b[0]! - a[0]! * b[2]!,
        a[0]! * b[1]! - a[1]! * b[0]!,
      ];
      const ux = cr(up, w);
      const u = ux.map((v) => v / Math.hypot(...ux));
      const v = cr(w, u);
      const d = p.map((x, i) => x - eye[i]!);
      const dot = (a: number[], b: number[]): number => a.reduce((s, x, i) => s + x * b[i]!, 0);
      close(e.xc, dot(u, d));
      close(e.yc, dot(v, d));
      close(e.zc, dot(w, d));
      if (level === 2) {
        close(e.w0, w[0]!);
        close(e.w2, w[2]!);
      }
    });
  });

  it('shading-torrance: F0, Schlick and Beckmann written out', () => {
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('shading-torrance', seed, level);
      const [n, th] = nums(/n = ([\d.]+) and the angle θ = (\d+)°/, ex.question.en);
      const f0 = ((n! - 1) / (n! + 1)) ** 2;
      const e = expected(ex);
      close(e.f0, f0);
      close(e.F, f0 + (1 - f0) * (1 - Math.cos(th! * DEG)) ** 5);
      if (level >= 2) {
        const [m, al] = nums(/roughness m = ([\d.]+) and the angle α = (\d+)°/, ex.question.en);
        const t = Math.tan(al! * DEG);
        close(e.D, Math.exp(-(t * t) / (m! * m!)) / (Math.PI * m! * m! * Math.cos(al! * DEG) ** 4), 5);
      }
    });
  });

  it('raytrace-snell: arcsin of Snell’s law, total reflection beyond the critical angle, R0', () => {
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('raytrace-snell', seed, level);
      const [n1, n2, t1] = nums(/\(n1 = ([\d.]+)\).*\(n2 = ([\d.]+)\) at θ1 = (\d+)°/, ex.question.en);
      const s = (n1! / n2!) * Math.sin(t1! * DEG);
      const e = expected(ex);
      if (level > 1) expect(e.tir).toBe(s > 1 ? 1 : 0);
      if (s <= 1) close(e.t2, Math.asin(s) / DEG, 5);
      else expect(e.t2).toBeUndefined();
      close(e.r0, ((n1! - n2!) / (n1! + n2!)) ** 2);
    });
  });

  it('raytrace-slab: the plane parameter; per-axis slab intervals and their overlap', () => {
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('raytrace-slab', seed, level);
      const e = expected(ex);
      const vecs = [...ex.question.en.matchAll(/\(((?:-?\d+(?:\.\d+)?(?:, )?)+)\)/g)].map((m) =>
        m[1]!.split(', ').map(Number),
      );
      if (level === 1) {
        const [o, d, p1, n] = vecs;
        const dot = (a: number[], b: number[]): number => a.reduce((s, x, i) => s + x * b[i]!, 0);
        const num = dot(
          p1!.map((x, i) => x - o![i]!),
          n!,
        );
        close(e.num, num);
        close(e.den, dot(d!, n!));
        close(e.t, num / dot(d!, n!));
        return;
      }
      const [o, d, lo, hi] = vecs;
      let enter = 0;
      let exit = Infinity;
      ['x', 'y', 'z'].slice(0, o!.length).forEach((ax, i) => {
        const ta = (lo![i]! - o![i]!) / d![i]!;
        const tb = (hi![i]! - o![i]!) / d![i]!;
        close(e[`t0${ax}`], Math.min(ta, tb));
        close(e[`t1${ax}`], Math.max(ta, tb));
        enter = Math.max(enter, Math.min(ta, tb));
        exit = Math.min(exit, Math.max(ta, tb));
      });
      close(e.te, enter);
      close(e.tx, exit);
      // Brute force: does any point of the ray (fine steps) lie in the box? Agrees with the overlap.
      let inside = false;
      for (let t = 0; t <= 20 && !inside; t += 1 / 512)
        inside = o!.every((x, i) => x + t * d![i]! >= lo![i]! - 1e-9 && x + t * d![i]! <= hi![i]! + 1e-9);
      expect(e.hit).toBe(inside ? 0 : 1);
    });
  });

  it('raytrace-supersampling: cell centres, the RGSS construction, coverage counts', () => {
    // The 2 × 2 rotated grid is the well-known RGSS pattern.
    const rgss = [
      [0.375, 0.125],
      [0.875, 0.375],
      [0.125, 0.625],
      [0.625, 0.875],
    ];
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('raytrace-supersampling', seed, level);
      const e = expected(ex);
      if (level === 3) {
        const [m, c] = nums(/y = (-?[\d.]+)·x \+ ([\d.]+)/, ex.question.en);
        const below = (p: number[]): boolean => p[1]! < m! * p[0]! + c!;
        const reg = [
          [0.25, 0.25],
          [0.75, 0.25],
          [0.25, 0.75],
          [0.75, 0.75],
        ];
        expect(e.reg).toBe(reg.filter(below).length);
        expect(e.rot).toBe(rgss.filter(below).length);
        close(e.cov, rgss.filter(below).length / 4);
        return;
      }
      const [size] = nums(/(\d)×\d grid/, ex.question.en);
      const [i, j] = nums(/\(i, j\) = \((\d), (\d)\)/, ex.question.en);
      if (level === 1) {
        close(e.x, (i! + 0.5) / size!);
        close(e.y, (j! + 0.5) / size!);
      } else {
        // Rotated: one sample in each of the n² columns and rows; for n = 2 exactly RGSS.
        const nn = size! * size!;
        expect(e.x! * nn - 0.5).toBeCloseTo(Math.round(e.x! * nn - 0.5), 9);
        expect(e.y! * nn - 0.5).toBeCloseTo(Math.round(e.y! * nn - 0.5), 9);
        if (size === 2)
          expect(rgss.some((p) => Math.abs(p[0]! - e.x!) < 1e-12 && Math.abs(p[1]! - e.y!) < 1e-12)).toBe(
            true,
          );
      }
    });
  });

  it('raytrace-bvh: the nearest circle by brute force; box and object tests by a recursive traversal', () => {
    forSeeds([1, 2, 3], (seed, level) => {
      const ex = gen('raytrace-bvh', seed, level);
      const q = ex.question.en;
      const circles = [...q.matchAll(/K\d+ \((-?[\d.]+), (-?[\d.]+)\)/g)].map((m) => [
        Number(m[1]),
        Number(m[2]),
      ]);
      const nodes = [
        ...q.matchAll(
          /N(\d) \[(-?[\d.]+), (-?[\d.]+)\]–\[(-?[\d.]+), (-?[\d.]+)\](?: → N(\d), N(\d)| \{([^}]*)\})/g,
        ),
      ].map((m) => ({
        min: [Number(m[2]), Number(m[3])],
        max: [Number(m[4]), Number(m[5])],
        kids: m[6] === undefined ? null : [Number(m[6]), Number(m[7])],
        objs: m[8] === undefined ? [] : m[8].split(', ').map((k) => Number(k.slice(1)) - 1),
      }));
      const [ox, oy, dx, dy] = nums(/Ray o = \((-?[\d.]+), (-?[\d.]+)\), d = \((-?[\d.]+), (-?[\d.]+)\)/, q);
      const hitCircle = (c: number[]): number | null => {
        const fx = ox! - c[0]!;
        const fy = oy! - c[1]!;
        const a = dx! * dx! + dy! * dy!;
        const b = 2 * (fx * dx! + fy * dy!);
        const cc = fx * fx + fy * fy - 1;
        const disc = b * b - 4 * a * cc;
        if (disc < 0) return null;
        const roots = [(-b - Math.sqrt(disc)) / (2 * a), (-b + Math.sqrt(disc)) / (2 * a)].filter(
          (t) => t > 0,
        );
        return roots.length === 0 ? null : Math.min(...roots);
      };
      let bestT = Infinity;
      let best = 0;
      circles.forEach((c, k) => {
        const t = hitCircle(c);
        if (t !== null && t < bestT) [bestT, best] = [t, k + 1];
      });
      const e = expected(ex);
      expect(e.hit).toBe(best);
      const slab = (nd: (typeof nodes)[number]): [number, number] => {
        let t0 = 0;
        let t1 = Infinity;
        [dx!, dy!].forEach((d, i) => {
          const o = i === 0 ? ox! : oy!;
          if (d === 0) {
            if (o < nd.min[i]! || o > nd.max[i]!) t0 = Infinity;
            return;
          }
          const a = (nd.min[i]! - o) / d;
          const b = (nd.max[i]! - o) / d;
          t0 = Math.max(t0, Math.min(a, b));
          t1 = Math.min(t1, Math.max(a, b));
        });
        return [t0, t1];
      };
      let boxes = 0;
      let tests = 0;
      let near = Infinity;
      const visit = (i: number): void => {
        const nd = nodes[i]!;
        boxes++;
        const [t0, t1] = slab(nd);
        if (t0 > t1 || t0 > near) return;
        if (nd.kids === null) {
          for (const k of nd.objs) {
            tests++;
            const t = hitCircle(circles[k]!);
            if (t !== null) near = Math.min(near, t);
          }
          return;
        }
        const key = (k: number): number => {
          const [a, b] = slab(nodes[k]!);
          return a <= b ? a : Infinity;
        };
        const [a, b] = nd.kids;
        const order = key(a!) <= key(b!) ? [a!, b!] : [b!, a!];
        order.forEach(visit);
      };
      visit(0);
      expect(e.boxes).toBe(boxes);
      expect(e.objects).toBe(tests);
    });
  });
});
