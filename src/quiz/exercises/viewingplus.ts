// Viewing self-study: Cohen-Sutherland outcodes and verdict, one Sutherland-Hodgman pass, a point in camera
// coordinates and the projection matrix's entries, from the core functions the clipping and camera widgets use.
import {
  degToRad,
  cohenSutherlandSteps,
  lookAt,
  outcodeBits,
  perspective,
  sutherlandHodgmanSteps,
  transformPoint4,
} from '../../core';
import { base, num } from '../fields';
import { n, rand } from '../random';
import type { Exercise, ExerciseType, Field, Level, SolutionStep } from '../types';

const RECT = { xmin: 0, xmax: 8, ymin: 0, ymax: 6 };
const RECT_TEXT = 'x ∈ [0, 8], y ∈ [0, 6]';

const VERDICTS = [
  { de: 'trivial angenommen', en: 'trivially accepted' },
  { de: 'trivial verworfen', en: 'trivially rejected' },
  { de: 'muss geschnitten werden', en: 'must be cut' },
];

const pt = (p: readonly number[]): string => `(${p.map((v) => n(v)).join(', ')})`;

export const clipEx: ExerciseType = {
  id: 'viewing-clip',
  chapter: 'viewing',
  title: {
    de: 'Clipping: Cohen-Sutherland und Sutherland-Hodgman',
    en: 'Clipping: Cohen-Sutherland and Sutherland-Hodgman',
  },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const coord = (): [number, number] => [r.int(-3, 11), r.int(-3, 9)];
    if (level < 3) {
      const a = coord();
      const b = coord();
      const steps = [...cohenSutherlandSteps(a, b, RECT)];
      const first = steps[0]!;
      const verdict = first.action === 'accept' ? 0 : first.action === 'reject' ? 1 : 2;
      const fields: Field[] = [
        num('c0', 'Outcode P0', Number(outcodeBits(first.code0)), 0, 0),
        num('c1', 'Outcode P1', Number(outcodeBits(first.code1)), 0, 0),
        {
          id: 'verdict',
          label: { de: 'Entscheidung', en: 'Verdict' },
          kind: 'choice',
          options: VERDICTS,
          expected: verdict,
          step: 1,
        },
      ];
      const last = steps[steps.length - 1]!;
      if (level === 2 && last.action === 'accept' && verdict === 2) {
        fields.push(
          num('x0', "x0'", last.p0[0], 0.01, steps.length),
          num('y0', "y0'", last.p0[1], 0.01, steps.length),
          num('x1', "x1'", last.p1[0], 0.01, steps.length),
          num('y1', "y1'", last.p1[1], 0.01, steps.length),
        );
      }
      const solution: SolutionStep[] = [
        {
          text: {
            de: `Bits oben, unten, rechts, links: P0 ${pt(a)} → ${outcodeBits(first.code0)}, P1 ${pt(b)} → ${outcodeBits(first.code1)}.`,
            en: `Bits top, bottom, right, left: P0 ${pt(a)} → ${outcodeBits(first.code0)}, P1 ${pt(b)} → ${outcodeBits(first.code1)}.`,
          },
        },
        {
          text: {
            de: `c0 OR c1 = ${outcodeBits(first.code0 | first.code1)}, c0 AND c1 = ${outcodeBits(first.code0 & first.code1)}: ${VERDICTS[verdict]!.de}.`,
            en: `c0 OR c1 = ${outcodeBits(first.code0 | first.code1)}, c0 AND c1 = ${outcodeBits(first.code0 & first.code1)}: ${VERDICTS[verdict]!.en}.`,
          },
        },
        ...steps.slice(1).map((s) => ({
          text: {
            de: `Strecke ${pt(s.p0)}–${pt(s.p1)}, Codes ${outcodeBits(s.code0)} / ${outcodeBits(s.code1)}: ${s.action === 'accept' ? 'angenommen' : s.action === 'reject' ? 'verworfen' : `P${s.which} wird auf die Kante geschoben → ${pt(s.which === 0 ? s.next0! : s.next1!)}`}.`,
            en: `Segment ${pt(s.p0)}–${pt(s.p1)}, codes ${outcodeBits(s.code0)} / ${outcodeBits(s.code1)}: ${s.action === 'accept' ? 'accepted' : s.action === 'reject' ? 'rejected' : `P${s.which} moves onto the edge → ${pt(s.which === 0 ? s.next0! : s.next1!)}`}.`,
          },
        })),
      ];
      if (steps.length > 1 && first.action === 'clip')
        solution[1] = {
          text: {
            de: `${solution[1]!.text.de} P${first.which} liegt außerhalb und wird auf die Kante geschoben → ${pt(first.which === 0 ? first.next0! : first.next1!)}.`,
            en: `${solution[1]!.text.en} P${first.which} is outside and moves onto the edge → ${pt(first.which === 0 ? first.next0! : first.next1!)}.`,
          },
        };
      return {
        ...base(this, seed, level),
        question: {
          de: `Fenster ${RECT_TEXT}. Strecke von P0 = ${pt(a)} nach P1 = ${pt(b)}. Gib die Outcodes (4 Bits oben, unten, rechts, links, z. B. 1001) an und ob die Strecke trivial angenommen, trivial verworfen oder geschnitten wird${fields.length > 3 ? '; dann die geclippte Strecke' : ''}.`,
          en: `Window ${RECT_TEXT}. Segment from P0 = ${pt(a)} to P1 = ${pt(b)}. Give the outcodes (4 bits top, bottom, right, left, e.g. 1001) and whether the segment is trivially accepted, trivially rejected or cut${fields.length > 3 ? '; then the clipped segment' : ''}.`,
        },
        fields,
        layout: { kind: 'list' },
        solution,
      };
    }
    // Sutherland-Hodgman, the first pass (the left edge x = 0): a triangle poking out to the left.
    const poly: Array<[number, number]> = [
      [r.int(-4, -1), r.int(1, 5)],
      [r.int(2, 6), r.int(0, 2)],
      [r.int(2, 6), r.int(4, 6)],
    ];
    if (r.int(0, 1) === 1) poly.push([r.int(-3, -1), r.int(5, 6)]);
    const pass = [...sutherlandHodgmanSteps(poly, RECT)][0]!;
    const fields: Field[] = [];
    const rows: string[][] = [];
    pass.output.forEach((p, i) => {
      const step = pass.cases.findIndex((c) => c.emitted.some((e) => e[0] === p[0] && e[1] === p[1]));
      fields.push({ ...num(`x${i}`, `Q${i}: x`, p[0], 0.01, Math.max(0, step)), fraction: true } as Field);
      fields.push({ ...num(`y${i}`, `Q${i}: y`, p[1], 0.01, Math.max(0, step)), fraction: true } as Field);
      rows.push([`x${i}`, `y${i}`]);
    });
    const kinds = {
      'in-in': { de: 'innen → innen: p ausgeben', en: 'inside → inside: emit p' },
      'in-out': { de: 'innen → außen: Schnittpunkt ausgeben', en: 'inside → outside: emit the intersection' },
      'out-out': { de: 'außen → außen: nichts', en: 'outside → outside: nothing' },
      'out-in': {
        de: 'außen → innen: Schnittpunkt und p ausgeben',
        en: 'outside → inside: emit the intersection and p',
      },
    };
    return {
      ...base(this, seed, level),
      question: {
        de: `Sutherland-Hodgman: das Polygon ${poly.map((p, i) => `P${i} = ${pt(p)}`).join(', ')} wird an der linken Fensterkante x = 0 geclippt (innen: x ≥ 0). Die Kanten werden als P${poly.length - 1}→P0, P0→P1, … durchlaufen. Gib die Ausgabe-Ecken in der Reihenfolge an, in der der Algorithmus sie ausgibt.`,
        en: `Sutherland-Hodgman: the polygon ${poly.map((p, i) => `P${i} = ${pt(p)}`).join(', ')} is clipped against the window’s left edge x = 0 (inside: x ≥ 0). The edges are taken as P${poly.length - 1}→P0, P0→P1, …. Give the output vertices in the order the algorithm emits them.`,
      },
      fields,
      layout: {
        kind: 'table',
        columns: [
          { de: 'x', en: 'x' },
          { de: 'y', en: 'y' },
        ],
        rows,
      },
      solution: pass.cases.map((c) => ({
        text: {
          de: `${pt(c.s)} → ${pt(c.p)}: ${kinds[c.kind].de}${c.emitted.length > 0 ? ` ${c.emitted.map(pt).join(', ')}` : ''}.`,
          en: `${pt(c.s)} → ${pt(c.p)}: ${kinds[c.kind].en}${c.emitted.length > 0 ? ` ${c.emitted.map(pt).join(', ')}` : ''}.`,
        },
      })),
    };
  },
};

export const cameraEx: ExerciseType = {
  id: 'viewing-camera',
  chapter: 'viewing',
  title: { de: 'Kamera und Projektion: Matrixeinträge', en: 'Camera and projection: matrix entries' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    if (level < 3) {
      // Level 1: the eye on an axis looking at the origin; level 2: any integer eye and target.
      const eye: [number, number, number] =
        level === 1
          ? r.pick([
              [0, 0, 5],
              [5, 0, 0],
              [0, 0, -4],
              [-3, 0, 0],
            ] as Array<[number, number, number]>)
          : [r.int(-3, 3), r.int(0, 3), r.int(3, 6)];
      const target: [number, number, number] = level === 1 ? [0, 0, 0] : [r.int(-1, 1), 0, r.int(-1, 1)];
      const up: [number, number, number] = [0, 1, 0];
      const la = lookAt(eye, target, up);
      const p: [number, number, number] = [r.int(-2, 2), r.int(-2, 2), r.int(-2, 2)];
      const pc = transformPoint4(la.view, p);
      const v3 = (v: ArrayLike<number>): string =>
        `(${Array.from(v)
          .slice(0, 3)
          .map((x) => n(x))
          .join(', ')})`;
      const fields: Field[] = [
        num('xc', 'x_c', pc[0] ?? 0, 0.01, 2),
        num('yc', 'y_c', pc[1] ?? 0, 0.01, 2),
        num('zc', 'z_c', pc[2] ?? 0, 0.01, 2),
      ];
      if (level === 2)
        fields.unshift(num('w0', 'w_x', la.w[0] ?? 0, 0.005, 0), num('w2', 'w_z', la.w[2] ?? 0, 0.005, 0));
      return {
        ...base(this, seed, level),
        question: {
          de: `Kamera bei e = ${v3(eye)}, Blick auf ${v3(target)}, up = (0, 1, 0). ${level === 2 ? 'Gib die x- und z-Komponente von w an. ' : ''}Welche Kamerakoordinaten hat der Weltpunkt ${v3(p)}?`,
          en: `Camera at e = ${v3(eye)}, looking at ${v3(target)}, up = (0, 1, 0). ${level === 2 ? 'Give the x and z components of w. ' : ''}What are the camera coordinates of the world point ${v3(p)}?`,
        },
        fields,
        layout: { kind: 'list' },
        solution: [
          {
            text: {
              de: `g = Ziel − e, w = −g/|g| = ${v3(la.w)}.`,
              en: `g = target − e, w = −g/|g| = ${v3(la.w)}.`,
            },
          },
          {
            text: {
              de: `u = (up × w)/|up × w| = ${v3(la.u)}, v = w × u = ${v3(la.v)}.`,
              en: `u = (up × w)/|up × w| = ${v3(la.u)}, v = w × u = ${v3(la.v)}.`,
            },
          },
          {
            text: {
              de: `p_c = (u·(p − e), v·(p − e), w·(p − e)) = ${v3(pc)}.`,
              en: `p_c = (u·(p − e), v·(p − e), w·(p − e)) = ${v3(pc)}.`,
            },
          },
        ],
      };
    }
    const fov = r.pick([60, 90, 120]);
    const aspect = r.pick([1, 1.5, 2]);
    const near = r.pick([0.5, 1, 2]);
    const far = r.pick([10, 50, 100]);
    const P = perspective(degToRad(fov), aspect, near, far);
    // gl-matrix is column-major: entry (row i, column j) is P[4 j + i].
    const at = (i: number, j: number): number => P[4 * j + i] ?? 0;
    const f = 1 / Math.tan((fov * Math.PI) / 360);
    return {
      ...base(this, seed, level),
      question: {
        de: `Perspektivische Projektionsmatrix (OpenGL) mit fovy = ${fov}°, aspect = ${aspect}, n = ${near}, f = ${far}. Gib die Einträge p11, p22, p33 und p34 (Zeile, Spalte) an.`,
        en: `Perspective projection matrix (OpenGL) with fovy = ${fov}°, aspect = ${aspect}, n = ${near}, f = ${far}. Give the entries p11, p22, p33 and p34 (row, column).`,
      },
      fields: [
        num('p11', 'p11', at(0, 0), 0.005, 0),
        num('p22', 'p22', at(1, 1), 0.005, 0),
        num('p33', 'p33', at(2, 2), 0.005, 1),
        num('p34', 'p34', at(2, 3), 0.005, 1),
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `cot(fovy/2) = ${n(f)}: p22 = ${n(f)}, p11 = cot(fovy/2)/aspect = ${n(at(0, 0))}.`,
            en: `cot(fovy/2) = ${n(f)}: p22 = ${n(f)}, p11 = cot(fovy/2)/aspect = ${n(at(0, 0))}.`,
          },
        },
        {
          text: {
            de: `p33 = (f + n)/(n − f) = ${n(at(2, 2))}, p34 = 2fn/(n − f) = ${n(at(2, 3))}; die letzte Zeile (0, 0, −1, 0) macht w_clip = −z.`,
            en: `p33 = (f + n)/(n − f) = ${n(at(2, 2))}, p34 = 2fn/(n − f) = ${n(at(2, 3))}; the last row (0, 0, −1, 0) makes w_clip = −z.`,
          },
        },
      ],
    };
  },
};
