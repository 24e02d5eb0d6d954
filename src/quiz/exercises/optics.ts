// Shading and ray-tracing self-study: Torrance-Sparrow's F and D, Snell and Fresnel, ray–plane and the slab
// test, supersampling patterns, and a small tree's traversal, from the core functions those widgets use.
import {
  beckmannD,
  f0FromIor,
  planeDetail,
  refract,
  regularGrid,
  rotatedGrid,
  schlick,
  schlickFresnel,
  slabDetail,
  sphereDetail,
  traversalSteps,
  type TreeNode,
  degToRad,
  radToDeg,
} from '../../core';
import { base, num } from '../fields';
import { n, rand } from '../random';
import type { Bi, Exercise, ExerciseType, Field, Level, SolutionStep } from '../types';

export const torranceEx: ExerciseType = {
  id: 'shading-torrance',
  chapter: 'shading',
  title: {
    de: 'Torrance-Sparrow: Fresnel F und Verteilung D',
    en: 'Torrance-Sparrow: Fresnel F and distribution D',
  },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const ior = r.pick([1.33, 1.5, 2, 2.4]);
    const theta = level === 1 ? r.pick([0, 60, 90]) : r.pick([30, 45, 60, 75, 80]);
    const f0 = f0FromIor(ior);
    const F = schlickFresnel(Math.cos(degToRad(theta)), f0);
    const fields: Field[] = [num('f0', 'F0', f0, 0.002, 0), num('F', 'F', F, 0.003, 1)];
    const solution: SolutionStep[] = [
      {
        text: {
          de: `F0 = ((n − 1)/(n + 1))² = ((${ior} − 1)/(${ior} + 1))² = ${n(f0)}.`,
          en: `F0 = ((n − 1)/(n + 1))² = ((${ior} − 1)/(${ior} + 1))² = ${n(f0)}.`,
        },
      },
      {
        text: {
          de: `Schlick: F = F0 + (1 − F0)(1 − cos θ)⁵ mit cos ${theta}° = ${n(Math.cos(degToRad(theta)))}: F = ${n(F)}.`,
          en: `Schlick: F = F0 + (1 − F0)(1 − cos θ)⁵ with cos ${theta}° = ${n(Math.cos(degToRad(theta)))}: F = ${n(F)}.`,
        },
      },
    ];
    let dText: Bi = { de: '', en: '' };
    if (level >= 2) {
      const m = r.pick(level === 2 ? [0.3, 0.5] : [0.2, 0.3, 0.4, 0.6]);
      const alpha = r.pick(level === 2 ? [0, 20, 30] : [10, 15, 25, 35, 40]);
      const c = Math.cos(degToRad(alpha));
      const D = beckmannD(c, m);
      const tan2 = (1 - c * c) / (c * c);
      fields.push(num('D', 'D', D, Math.max(0.01, 0.005 * D), 2));
      solution.push({
        text: {
          de: `Beckmann: tan²α = ${n(tan2)}, D = exp(−tan²α/m²)/(π m² cos⁴α) = ${n(D)}.`,
          en: `Beckmann: tan²α = ${n(tan2)}, D = exp(−tan²α/m²)/(π m² cos⁴α) = ${n(D)}.`,
        },
      });
      dText = {
        de: ` und die Beckmann-Verteilung D = exp(−tan²α/m²)/(π m² cos⁴α) für die Rauheit m = ${m} und den Winkel α = ${alpha}° zwischen n und h`,
        en: ` and the Beckmann distribution D = exp(−tan²α/m²)/(π m² cos⁴α) for roughness m = ${m} and the angle α = ${alpha}° between n and h`,
      };
    }
    return {
      ...base(this, seed, level),
      question: {
        de: `Torrance-Sparrow: berechne F0 und Schlicks Fresnel-Term F für den Brechungsindex n = ${ior} und den Winkel θ = ${theta}° zwischen v und h${dText.de}.`,
        en: `Torrance-Sparrow: compute F0 and Schlick’s Fresnel term F for the index of refraction n = ${ior} and the angle θ = ${theta}° between v and h${dText.en}.`,
      },
      fields,
      layout: { kind: 'list' },
      solution,
    };
  },
};

const MEDIA = [
  { n: 1, de: 'Luft', en: 'air' },
  { n: 1.33, de: 'Wasser', en: 'water' },
  { n: 1.5, de: 'Glas', en: 'glass' },
  { n: 2.42, de: 'Diamant', en: 'diamond' },
];

export const snellEx: ExerciseType = {
  id: 'raytrace-snell',
  chapter: 'raytrace',
  title: { de: 'Brechung: Snell und Fresnel', en: 'Refraction: Snell and Fresnel' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const a = level === 1 ? MEDIA[0]! : r.pick(MEDIA);
    let b = r.pick(MEDIA.filter((m) => m !== a && (level > 1 || m.n > a.n)));
    if (b === undefined) b = MEDIA[2]!;
    const theta1 = r.pick([20, 30, 45, 60, 70]);
    const d: [number, number, number] = [Math.sin(degToRad(theta1)), -Math.cos(degToRad(theta1)), 0];
    const t = refract(d, [0, 1, 0], a.n / b.n);
    const sin2 = (a.n / b.n) * Math.sin(degToRad(theta1));
    const theta2 = t === null ? 0 : radToDeg(Math.acos(Math.min(1, -(t[1] ?? 0))));
    const r0 = schlick(1, a.n, b.n);
    const fields: Field[] = [];
    if (level > 1)
      fields.push({
        id: 'tir',
        label: { de: 'Was passiert?', en: 'What happens?' },
        kind: 'choice',
        options: [
          { de: 'Brechung', en: 'refraction' },
          { de: 'Totalreflexion', en: 'total internal reflection' },
        ],
        expected: t === null ? 1 : 0,
        step: 0,
      });
    if (t !== null) fields.push(num('t2', 'θ2 (°)', theta2, 0.2, 1));
    fields.push(num('r0', 'R0', r0, 0.002, 2));
    return {
      ...base(this, seed, level),
      question: {
        de: `Ein Strahl geht von ${a.de} (n1 = ${a.n}) nach ${b.de} (n2 = ${b.n}), Einfallswinkel θ1 = ${theta1}° zur Normale. ${level > 1 ? 'Wird er gebrochen oder total reflektiert? ' : ''}Gib ${level > 1 ? 'bei Brechung ' : ''}den Brechungswinkel θ2 und die Reflexion R0 bei senkrechtem Einfall (Fresnel) an.`,
        en: `A ray goes from ${a.en} (n1 = ${a.n}) into ${b.en} (n2 = ${b.n}) at θ1 = ${theta1}° to the normal. ${level > 1 ? 'Is it refracted or totally reflected? ' : ''}Give ${level > 1 ? 'when it refracts ' : ''}the refraction angle θ2 and the reflectance R0 at normal incidence (Fresnel).`,
      },
      fields,
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `Snell: sin θ2 = n1/n2 · sin θ1 = ${n(a.n / b.n)} · ${n(Math.sin(degToRad(theta1)))} = ${n(sin2)}${sin2 > 1 ? ' > 1: Totalreflexion (kein gebrochener Strahl).' : ' ≤ 1: Brechung.'}`,
            en: `Snell: sin θ2 = n1/n2 · sin θ1 = ${n(a.n / b.n)} · ${n(Math.sin(degToRad(theta1)))} = ${n(sin2)}${sin2 > 1 ? ' > 1: total internal reflection (no refracted ray).' : ' ≤ 1: refraction.'}`,
          },
        },
        {
          text:
            t === null
              ? {
                  de: `Der Grenzwinkel ist arcsin(n2/n1) = ${n(radToDeg(Math.asin(b.n / a.n)))}° < ${theta1}°.`,
                  en: `The critical angle is arcsin(n2/n1) = ${n(radToDeg(Math.asin(b.n / a.n)))}° < ${theta1}°.`,
                }
              : {
                  de: `θ2 = arcsin(${n(sin2)}) = ${n(theta2)}°.`,
                  en: `θ2 = arcsin(${n(sin2)}) = ${n(theta2)}°.`,
                },
        },
        {
          text: {
            de: `R0 = ((n1 − n2)/(n1 + n2))² = ${n(r0)}: so viel wird bei senkrechtem Einfall reflektiert.`,
            en: `R0 = ((n1 − n2)/(n1 + n2))² = ${n(r0)}: the share reflected at normal incidence.`,
          },
        },
      ],
    };
  },
};

const v = (p: ArrayLike<number>): string => `(${Array.from(p, (x) => n(x)).join(', ')})`;
const nonZero = (r: ReturnType<typeof rand>): number => r.pick([-2, -1, 1, 2, 3]);

export const slabEx: ExerciseType = {
  id: 'raytrace-slab',
  chapter: 'raytrace',
  title: { de: 'Strahl–Ebene und der Slab-Test', en: 'Ray–plane and the slab test' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    if (level === 1) {
      const o: [number, number, number] = [r.int(-2, 2), r.int(3, 6), r.int(-2, 2)];
      // d_y ≤ −2 and |d_x|, |d_z| ≤ 1: d·n < 0 for each normal below, so the ray is never parallel to the plane.
      const d: [number, number, number] = [r.int(-1, 1), -r.int(2, 3), r.int(-1, 1)];
      const normal: [number, number, number] = r.pick([
        [0, 1, 0],
        [0, 1, 1],
        [1, 1, 0],
      ] as Array<[number, number, number]>);
      const point: [number, number, number] = [0, r.int(-1, 1), 0];
      const pd = planeDetail(o, d, point, normal);
      return {
        ...base(this, seed, level),
        question: {
          de: `Strahl o + t·d mit o = ${v(o)}, d = ${v(d)}; Ebene durch p1 = ${v(point)} mit Normale n = ${v(normal)}. Berechne (p1 − o)·n, d·n und t.`,
          en: `Ray o + t·d with o = ${v(o)}, d = ${v(d)}; plane through p1 = ${v(point)} with normal n = ${v(normal)}. Compute (p1 − o)·n, d·n and t.`,
        },
        fields: [
          num('num', '(p1 − o)·n', pd.numerator, 0.005, 0),
          num('den', 'd·n', pd.denominator, 0.005, 0),
          { ...num('t', 't', pd.t ?? 0, 0.005, 1), fraction: true } as Field,
        ],
        layout: { kind: 'list' },
        solution: [
          {
            text: {
              de: `(p1 − o)·n = ${n(pd.numerator)}, d·n = ${n(pd.denominator)} (≠ 0: nicht parallel).`,
              en: `(p1 − o)·n = ${n(pd.numerator)}, d·n = ${n(pd.denominator)} (≠ 0: not parallel).`,
            },
          },
          {
            text: {
              de: `t = ${n(pd.numerator)}/${n(pd.denominator)} = ${n(pd.t ?? 0)}${pd.hit ? `, Treffpunkt ${v(pd.point ?? [])}` : ' ≤ 0: hinter dem Ursprung, kein Treffer'}.`,
              en: `t = ${n(pd.numerator)}/${n(pd.denominator)} = ${n(pd.t ?? 0)}${pd.hit ? `, hit point ${v(pd.point ?? [])}` : ' ≤ 0: behind the origin, no hit'}.`,
            },
          },
        ],
      };
    }
    const dim = level === 2 ? 2 : 3;
    const names = ['x', 'y', 'z'].slice(0, dim);
    const min = names.map(() => r.int(1, 3));
    const max = min.map((m) => m + r.int(2, 4));
    const o = names.map(() => r.int(-2, 0));
    const d = names.map(() => nonZero(r));
    if ((d[0] ?? 0) < 0) d[0] = -(d[0] ?? 0);
    const s = slabDetail(o, d, min, max);
    const fields: Field[] = [];
    s.axes.forEach((ax, i) => {
      fields.push({ ...num(`t0${names[i]}`, `t0 (${names[i]})`, ax.t0, 0.005, i), fraction: true } as Field);
      fields.push({ ...num(`t1${names[i]}`, `t1 (${names[i]})`, ax.t1, 0.005, i), fraction: true } as Field);
    });
    fields.push(
      { ...num('te', 't_enter', s.tEnter, 0.005, dim), fraction: true } as Field,
      { ...num('tx', 't_exit', s.tExit, 0.005, dim), fraction: true } as Field,
      {
        id: 'hit',
        label: { de: 'Treffer?', en: 'Hit?' },
        kind: 'choice',
        options: [
          { de: 'Treffer', en: 'hit' },
          { de: 'verfehlt', en: 'miss' },
        ],
        expected: s.hit ? 0 : 1,
        step: dim + 1,
      },
    );
    return {
      ...base(this, seed, level),
      question: {
        de: `Slab-Test: Strahl o + t·d (t ≥ 0) mit o = ${v(o)}, d = ${v(d)} gegen die achsenparallele Box von ${v(min)} bis ${v(max)}. Gib je Achse t0 ≤ t1, dann t_enter = max(0, t0…), t_exit = min(t1…) an und ob der Strahl trifft (Brüche erlaubt).`,
        en: `Slab test: ray o + t·d (t ≥ 0) with o = ${v(o)}, d = ${v(d)} against the axis-aligned box from ${v(min)} to ${v(max)}. Give per axis t0 ≤ t1, then t_enter = max(0, t0…), t_exit = min(t1…), and whether the ray hits (fractions accepted).`,
      },
      fields,
      layout: { kind: 'list' },
      solution: [
        ...s.axes.map((ax, i) => ({
          text: {
            de: `${names[i]}: t = (${min[i]} − ${o[i]})/${d[i]} und (${max[i]} − ${o[i]})/${d[i]}, geordnet t0 = ${n(ax.t0)}, t1 = ${n(ax.t1)}.`,
            en: `${names[i]}: t = (${min[i]} − ${o[i]})/${d[i]} and (${max[i]} − ${o[i]})/${d[i]}, ordered t0 = ${n(ax.t0)}, t1 = ${n(ax.t1)}.`,
          },
        })),
        {
          text: {
            de: `t_enter = max(0, ${s.axes.map((a) => n(a.t0)).join(', ')}) = ${n(s.tEnter)}, t_exit = min(${s.axes.map((a) => n(a.t1)).join(', ')}) = ${n(s.tExit)}.`,
            en: `t_enter = max(0, ${s.axes.map((a) => n(a.t0)).join(', ')}) = ${n(s.tEnter)}, t_exit = min(${s.axes.map((a) => n(a.t1)).join(', ')}) = ${n(s.tExit)}.`,
          },
        },
        {
          text: s.hit
            ? { de: 't_enter ≤ t_exit: Treffer.', en: 't_enter ≤ t_exit: hit.' }
            : { de: 't_enter > t_exit: verfehlt.', en: 't_enter > t_exit: miss.' },
        },
      ],
    };
  },
};

export const supersamplingEx: ExerciseType = {
  id: 'raytrace-supersampling',
  chapter: 'raytrace',
  title: {
    de: 'Supersampling: Abtastmuster und Abdeckung',
    en: 'Supersampling: sample patterns and coverage',
  },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    if (level < 3) {
      const size = level === 1 ? r.int(2, 4) : r.int(2, 3);
      const pattern = level === 1 ? regularGrid(size) : rotatedGrid(size);
      const i = r.int(0, size - 1);
      const j = r.int(0, size - 1);
      const [x, y] = pattern[j * size + i] ?? [0, 0];
      const name =
        level === 1 ? { de: 'regulären', en: 'regular' } : { de: 'rotierten (RGSS)', en: 'rotated (RGSS)' };
      return {
        ...base(this, seed, level),
        question: {
          de: `Ein Pixel [0, 1)² wird mit einem ${name.de} ${size}×${size}-Gitter abgetastet. Wo liegt das Sample (i, j) = (${i}, ${j})?${level === 2 ? ` Das rotierte Gitter: x = (${size}i + j + 0,5)/${size * size}, y = (${size}(${size} − 1 − j) + i + 0,5)/${size * size}.` : ''}`,
          en: `A pixel [0, 1)² is sampled with a ${name.en} ${size}×${size} grid. Where is sample (i, j) = (${i}, ${j})?${level === 2 ? ` The rotated grid: x = (${size}i + j + 0.5)/${size * size}, y = (${size}(${size} − 1 − j) + i + 0.5)/${size * size}.` : ''}`,
        },
        fields: [
          { ...num('x', 'x', x, 0.005, 0), fraction: true } as Field,
          { ...num('y', 'y', y, 0.005, 0), fraction: true } as Field,
        ],
        layout: { kind: 'list' },
        solution: [
          {
            text:
              level === 1
                ? {
                    de: `Zellmitten: x = (i + 0,5)/${size} = ${n(x)}, y = (j + 0,5)/${size} = ${n(y)}.`,
                    en: `Cell centres: x = (i + 0.5)/${size} = ${n(x)}, y = (j + 0.5)/${size} = ${n(y)}.`,
                  }
                : {
                    de: `x = ${n(x)}, y = ${n(y)}: jede der ${size * size} Spalten und Zeilen enthält genau ein Sample, so bekommen fast waagerechte Kanten ${size * size} Abstufungen.`,
                    en: `x = ${n(x)}, y = ${n(y)}: each of the ${size * size} columns and rows holds exactly one sample, so nearly horizontal edges get ${size * size} levels.`,
                  },
          },
        ],
      };
    }
    // Coverage of the pixel by the half-plane below a line y = m·x + c with the 2×2 regular and rotated grids.
    const m = r.pick([-0.4, -0.25, 0, 0.25, 0.4]);
    const c = r.pick([0.4, 0.5, 0.6]);
    const below = (p: readonly number[]): boolean => (p[1] ?? 0) < m * (p[0] ?? 0) + c;
    const reg = regularGrid(2);
    const rot = rotatedGrid(2);
    const nReg = reg.filter(below).length;
    const nRot = rot.filter(below).length;
    const list = (ps: readonly (readonly number[])[]): string =>
      ps.map((p) => `${v(p)}${below(p) ? ' ✓' : ''}`).join(', ');
    return {
      ...base(this, seed, level),
      question: {
        de: `Das Pixel [0, 1)² wird von der Kante y = ${m}·x + ${c} geteilt; bedeckt ist, was darunter liegt. Wie viele der 4 Samples liegen darunter beim regulären 2×2-Gitter und beim rotierten Gitter (RGSS: (0,375; 0,125), (0,875; 0,375), (0,125; 0,625), (0,625; 0,875)), und welche Abdeckung schätzt das rotierte Gitter?`,
        en: `The pixel [0, 1)² is split by the edge y = ${m}·x + ${c}; what lies below it is covered. How many of the 4 samples lie below it with the regular 2×2 grid and with the rotated grid (RGSS: (0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875)), and what coverage does the rotated grid estimate?`,
      },
      fields: [
        num('reg', 'regulär / regular', nReg, 0, 0),
        num('rot', 'RGSS', nRot, 0, 1),
        { ...num('cov', 'coverage', nRot / 4, 0.005, 2), fraction: true } as Field,
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: { de: `Regulär: ${list(reg)} → ${nReg} von 4.`, en: `Regular: ${list(reg)} → ${nReg} of 4.` },
        },
        {
          text: { de: `Rotiert: ${list(rot)} → ${nRot} von 4.`, en: `Rotated: ${list(rot)} → ${nRot} of 4.` },
        },
        {
          text: {
            de: `Abdeckung ≈ ${nRot}/4 = ${n(nRot / 4)} (die wahre Fläche unter der Kante ist c + m/2 = ${n(c + m / 2)}).`,
            en: `Coverage ≈ ${nRot}/4 = ${n(nRot / 4)} (the true area below the edge is c + m/2 = ${n(c + m / 2)}).`,
          },
        },
      ],
    };
  },
};

/** Names a node as the question does. */
const N = (i: number): string => `N${i}`;

export const bvhEx: ExerciseType = {
  id: 'raytrace-bvh',
  chapter: 'raytrace',
  title: { de: 'BVH: besuchte Knoten und Objekttests', en: 'BVH: visited nodes and object tests' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    // Circles (radius 1) in four columns; each leaf holds one column's circles (two at level 3).
    const perLeaf = level === 3 ? 2 : level === 1 ? 2 : 1;
    const leaves = level === 1 ? 2 : 4;
    const circles: Array<[number, number]> = [];
    for (let l = 0; l < leaves; l++)
      for (let k = 0; k < perLeaf; k++) {
        const x = level === 1 ? 1.5 + 5 * l + 2 * k : 1.5 + 2.5 * l;
        circles.push([x, r.int(1, 7) + (level === 1 ? 0 : 0.5 * k)]);
      }
    const box = (ids: number[]): { min: number[]; max: number[] } => ({
      min: [Math.min(...ids.map((i) => circles[i]![0] - 1)), Math.min(...ids.map((i) => circles[i]![1] - 1))],
      max: [Math.max(...ids.map((i) => circles[i]![0] + 1)), Math.max(...ids.map((i) => circles[i]![1] + 1))],
    });
    const leafObjects = (l: number): number[] => Array.from({ length: perLeaf }, (_, k) => l * perLeaf + k);
    const leaf = (l: number): TreeNode => ({ ...box(leafObjects(l)), objects: leafObjects(l) });
    const all = circles.map((_, i) => i);
    // Depth-first numbering as the BVH widget's: a node's first child is the next index.
    const nodes: TreeNode[] =
      leaves === 2
        ? [{ ...box(all), children: [1, 2] }, leaf(0), leaf(1)]
        : [
            { ...box(all), children: [1, 4] },
            { ...box([...leafObjects(0), ...leafObjects(1)]), children: [2, 3] },
            leaf(0),
            leaf(1),
            { ...box([...leafObjects(2), ...leafObjects(3)]), children: [5, 6] },
            leaf(2),
            leaf(3),
          ];
    const fromRight = r.int(0, 1) === 1;
    // Aimed near a random circle (so the ray mostly gets into the tree), from the left or the right.
    const aim = r.pick(circles);
    const o: [number, number] = [fromRight ? 12 : -1, r.int(1, 7)];
    const d: [number, number] = [aim[0] - o[0], aim[1] + r.pick([-1.5, -0.5, 0, 0.5, 1.5]) - o[1]];
    const hitObject = (i: number): number | null => {
      const c = circles[i]!;
      const s = sphereDetail([o[0], o[1], 0], [d[0], d[1], 0], [c[0], c[1], 0], 1);
      return s.t;
    };
    const visits = [...traversalSteps(nodes, o, d, hitObject)];
    const order = visits.map((s) => N(s.node)).join(', ');
    // Distractors: the same traversal without early exit, and left child first without sorting or early exit.
    const noExit = [...traversalSteps(nodes, o, d, () => null)].map((s) => N(s.node)).join(', ');
    const leftFirst: string[] = [];
    const walk = (i: number): void => {
      const nd = nodes[i]!;
      leftFirst.push(N(i));
      if (nd.children !== undefined && slabDetail(o, d, nd.min, nd.max).hit) nd.children.forEach(walk);
    };
    walk(0);
    const candidates = [
      ...new Set([
        order,
        noExit,
        leftFirst.join(', '),
        visits
          .map((s) => N(s.node))
          .reverse()
          .join(', '),
      ]),
    ];
    // A seeded shuffle so the right order is not always first.
    for (let i = candidates.length - 1; i > 0; i--) {
      const j = r.int(0, i);
      [candidates[i], candidates[j]] = [candidates[j]!, candidates[i]!];
    }
    const objectTests = visits.reduce((s, vv) => s + vv.tests.length, 0);
    const best = visits[visits.length - 1]?.best ?? null;
    const last = visits.length;
    const boxes = nodes
      .map(
        (nd, i) =>
          `${N(i)} [${nd.min.map((x) => n(x)).join(', ')}]–[${nd.max.map((x) => n(x)).join(', ')}]${nd.children !== undefined ? ` → ${nd.children.map(N).join(', ')}` : ` {${(nd.objects ?? []).map((k) => `K${k + 1}`).join(', ')}}`}`,
      )
      .join('; ');
    const circleText = circles.map((c, i) => `K${i + 1} ${v(c)}`).join(', ');
    const act = (vv: (typeof visits)[number]): Bi => {
      const te = n(vv.slab.tEnter);
      switch (vv.action) {
        case 'miss':
          return { de: 'Box verfehlt', en: 'box missed' };
        case 'skipped':
          return {
            de: `t_enter = ${te} liegt hinter dem nächsten Treffer t = ${n(vv.best?.t ?? 0)}: übersprungen`,
            en: `t_enter = ${te} lies behind the nearest hit t = ${n(vv.best?.t ?? 0)}: skipped`,
          };
        case 'inner':
          return {
            de: `getroffen (t_enter = ${te}), die nähere Kindbox zuerst`,
            en: `hit (t_enter = ${te}), the nearer child box first`,
          };
        case 'leaf': {
          const ts = vv.tests
            .map((t) => `K${t.object + 1}: ${t.t === null ? '–' : `t = ${n(t.t)}`}`)
            .join(', ');
          return { de: `Blatt, Objekttests ${ts}`, en: `leaf, object tests ${ts}` };
        }
      }
    };
    const solution: SolutionStep[] = visits.map((vv) => {
      const a = act(vv);
      return { text: { de: `${N(vv.node)}: ${a.de}.`, en: `${N(vv.node)}: ${a.en}.` } };
    });
    solution.push({
      text: {
        de: `Reihenfolge ${order}: ${last} Boxtests, ${objectTests} Objekttests, ${best === null ? 'kein Treffer' : `nächster Treffer K${best.object + 1} bei t = ${n(best.t)}`}.`,
        en: `Order ${order}: ${last} box tests, ${objectTests} object tests, ${best === null ? 'no hit' : `nearest hit K${best.object + 1} at t = ${n(best.t)}`}.`,
      },
    });
    return {
      ...base(this, seed, level),
      question: {
        de: `Kreise (Radius 1) ${circleText}; BVH (Boxen min–max): ${boxes}. Strahl o = ${v(o)}, d = ${v(d)}. Die Traversierung testet die Box jedes Knotens, besucht die nähere Kindbox zuerst und überspringt Boxen hinter dem nächsten Treffer. In welcher Reihenfolge werden Knoten getestet, wie viele Box- und Objekttests gibt es, welcher Kreis wird getroffen (0: keiner)?`,
        en: `Circles (radius 1) ${circleText}; BVH (boxes min–max): ${boxes}. Ray o = ${v(o)}, d = ${v(d)}. The traversal tests each node’s box, visits the nearer child box first and skips boxes behind the nearest hit. In which order are nodes tested, how many box and object tests are there, which circle is hit (0: none)?`,
      },
      fields: [
        {
          id: 'order',
          label: { de: 'Reihenfolge', en: 'Order' },
          kind: 'choice',
          options: candidates.map((c) => ({ de: c, en: c })),
          expected: candidates.indexOf(order),
          step: 0,
        },
        num('boxes', 'Boxtests / box tests', last, 0, last),
        num('objects', 'Objekttests / object tests', objectTests, 0, last),
        num('hit', 'K', best === null ? 0 : best.object + 1, 0, last),
      ],
      layout: { kind: 'list' },
      solution,
    };
  },
};
