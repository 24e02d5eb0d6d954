// Rasterisation self-study: Wu's antialiased intensities, Gouraud along the scanline, and the edge functions'
// fill rule with barycentric weights, each from the core function the widget draws.
import { barycentric, edgeFunctions, gouraudSteps, triangleSamples, wuLine } from '../../core';
import { base, num } from '../fields';
import { n, rand } from '../random';
import type { Exercise, ExerciseType, Field, Level } from '../types';

export const wuEx: ExerciseType = {
  id: 'raster-wu',
  chapter: 'raster',
  title: { de: 'Antialiasing: Wus Intensitäten', en: 'Antialiasing: Wu’s intensities' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const len = r.int(4, 8);
    let dy = r.int(1, len - 1);
    if (level >= 2 && r.int(0, 1) === 1) dy = -dy;
    const x0 = r.int(0, 3);
    const y0 = r.int(2, 5);
    const steep = level === 3;
    const [ax, ay, bx, by] = steep ? [y0, x0, y0 + dy, x0 + len] : [x0, y0, x0 + len, y0 + dy];
    const pixels = wuLine(ax, ay, bx, by);
    // A column (row when steep) strictly inside where the ideal line is not on a pixel centre, if there is one.
    const cols = [...new Set(pixels.map((p) => (steep ? p.y : p.x)))];
    const split = cols.filter((c) => pixels.filter((p) => (steep ? p.y : p.x) === c).length === 2);
    const c = split.length > 0 ? r.pick(split) : (cols[1] ?? 0);
    const inCol = pixels.filter((p) => (steep ? p.y : p.x) === c);
    const lower = inCol[0] ?? { x: 0, y: 0, intensity: 1 };
    const upper = inCol[1];
    const m = steep ? (bx - ax) / (by - ay) : (by - ay) / (bx - ax);
    const ideal = steep ? ax + (c - ay) * m : ay + (c - ax) * m;
    const minorName = steep ? 'x' : 'y';
    const majorName = steep ? 'y' : 'x';
    const lowMinor = steep ? lower.x : lower.y;
    return {
      ...base(this, seed, level),
      question: {
        de: `Antialiasing nach Wu für die Linie von (${ax}, ${ay}) nach (${bx}, ${by}). In der ${steep ? 'Zeile' : 'Spalte'} ${majorName} = ${c}: welches ist das untere der beiden Pixel (${minorName}-Koordinate) und welche Intensitäten bekommen das untere und das obere Pixel?`,
        en: `Wu’s antialiasing for the line from (${ax}, ${ay}) to (${bx}, ${by}). In the ${steep ? 'row' : 'column'} ${majorName} = ${c}: which is the lower of the two pixels (its ${minorName} coordinate), and what intensities do the lower and the upper pixel get?`,
      },
      fields: [
        num('low', `${minorName}_low`, lowMinor, 0, 1),
        num('i0', `I(${minorName}_low)`, lower.intensity, 0.01, 2),
        num('i1', `I(${minorName}_low + 1)`, upper?.intensity ?? 0, 0.01, 2),
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `Hauptachse ${majorName} (|Δ${majorName}| ist größer); Steigung Δ${minorName}/Δ${majorName} = ${n(m)}.`,
            en: `Major axis ${majorName} (|Δ${majorName}| is larger); slope Δ${minorName}/Δ${majorName} = ${n(m)}.`,
          },
        },
        {
          text: {
            de: `Ideale Koordinate bei ${majorName} = ${c}: ${minorName} = ${n(ideal)}; das untere Pixel ist ⌊${n(ideal)}⌋ = ${lowMinor}.`,
            en: `Ideal coordinate at ${majorName} = ${c}: ${minorName} = ${n(ideal)}; the lower pixel is ⌊${n(ideal)}⌋ = ${lowMinor}.`,
          },
        },
        {
          text: {
            de: `Nachkommaanteil f = ${n(ideal - lowMinor)}: unten 1 − f = ${n(lower.intensity)}, oben f = ${n(upper?.intensity ?? 0)} (zusammen 1).`,
            en: `Fractional part f = ${n(ideal - lowMinor)}: lower 1 − f = ${n(lower.intensity)}, upper f = ${n(upper?.intensity ?? 0)} (summing to 1).`,
          },
        },
      ],
    };
  },
};

export const gouraudEx: ExerciseType = {
  id: 'raster-gouraud',
  chapter: 'raster',
  title: { de: 'Gouraud entlang der Scanline', en: 'Gouraud along the scanline' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const poly: Array<[number, number]> =
      level === 3
        ? [
            [r.int(0, 2), r.int(0, 1)],
            [r.int(8, 10), r.int(0, 2)],
            [r.int(7, 10), r.int(8, 10)],
            [r.int(0, 3), r.int(7, 10)],
          ]
        : [
            [r.int(0, 2), r.int(0, 1)],
            [r.int(8, 10), r.int(1, 3)],
            [r.int(3, 6), r.int(8, 10)],
          ];
    // Grey levels in [0, 1]: level 1 with tenths that give simple sums, higher levels any hundredths.
    const vals = poly.map(() => (level === 1 ? r.int(0, 10) / 10 : r.int(0, 100) / 100));
    const pixels = [
      ...gouraudSteps(
        poly,
        vals.map((v) => [v, v, v] as const),
      ),
    ];
    const inner = pixels.filter((p) => p.u > 0 && p.u < 1);
    const px = (inner.length > 0 ? r.pick(inner) : pixels[0])!;
    const vs = poly.map(([x, y], i) => `P${i} = (${x}, ${y}) mit I = ${vals[i]}`).join(', ');
    const vsEn = poly.map(([x, y], i) => `P${i} = (${x}, ${y}) with I = ${vals[i]}`).join(', ');
    const e = (k: number): string => `P${k}P${(k + 1) % poly.length}`;
    const L = px.left;
    const R = px.right;
    return {
      ...base(this, seed, level),
      question: {
        de: `Polygon ${vs}. Gouraud-Shading entlang der Scanline: welche Intensität bekommt das Pixel (${px.x}, ${px.y})? Gib zuerst die Kantenschnittpunkte x_left, x_right der Zeile y = ${px.y} und die Intensitäten dort an.`,
        en: `Polygon ${vsEn}. Gouraud shading along the scanline: what intensity does pixel (${px.x}, ${px.y}) get? First give the edge intersections x_left, x_right of row y = ${px.y} and the intensities there.`,
      },
      fields: [
        { ...num('xl', 'x_left', L.x, 0.01, 0), fraction: true } as Field,
        num('il', 'I_left', L.rgb[0], 0.01, 0),
        { ...num('xr', 'x_right', R.x, 0.01, 1), fraction: true } as Field,
        num('ir', 'I_right', R.rgb[0], 0.01, 1),
        num('i', `I(${px.x}, ${px.y})`, px.rgb[0], 0.01, 2),
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `Linke Kante ${e(L.edge)}: s = ${n(L.s)}, x_left = ${n(L.x)}, I_left = ${n(L.rgb[0])} (lineare Mischung der Eckwerte).`,
            en: `Left edge ${e(L.edge)}: s = ${n(L.s)}, x_left = ${n(L.x)}, I_left = ${n(L.rgb[0])} (linear blend of the vertex values).`,
          },
        },
        {
          text: {
            de: `Rechte Kante ${e(R.edge)}: s = ${n(R.s)}, x_right = ${n(R.x)}, I_right = ${n(R.rgb[0])}.`,
            en: `Right edge ${e(R.edge)}: s = ${n(R.s)}, x_right = ${n(R.x)}, I_right = ${n(R.rgb[0])}.`,
          },
        },
        {
          text: {
            de: `Über die Spanne: u = (${px.x} − x_left)/(x_right − x_left) = ${n(px.u)}, I = I_left + u·(I_right − I_left) = ${n(px.rgb[0])}.`,
            en: `Across the span: u = (${px.x} − x_left)/(x_right − x_left) = ${n(px.u)}, I = I_left + u·(I_right − I_left) = ${n(px.rgb[0])}.`,
          },
        },
      ],
    };
  },
};

export const edgeFnEx: ExerciseType = {
  id: 'raster-edge',
  chapter: 'raster',
  title: {
    de: 'Kantenfunktionen: Füllregel und baryzentrische Koordinaten',
    en: 'Edge functions: fill rule and barycentric coordinates',
  },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    // A shared edge P→Q through an integer midpoint; level 1 axis-parallel, higher levels diagonal.
    const P: [number, number] = [r.int(2, 4), r.int(2, 4)];
    const dir: [number, number] =
      level === 1
        ? r.pick([
            [0, 2],
            [2, 0],
            [0, 3],
            [3, 0],
          ] as Array<[number, number]>)
        : r.pick([
            [2, 2],
            [2, 4],
            [4, 2],
            [-2, 4],
            [4, -2],
          ] as Array<[number, number]>);
    const Q: [number, number] = [P[0] + 2 * dir[0], P[1] + 2 * dir[1]];
    const M: [number, number] = [(P[0] + Q[0]) / 2, (P[1] + Q[1]) / 2];
    // The two third vertices on opposite sides of the edge: along ±(−sign dy, sign dx), which has a positive dot
    // product with the edge's left normal (−dy, dx), so a jitter of one pixel cannot bring them onto the edge.
    const nx = -Math.sign(dir[1]);
    const ny = Math.sign(dir[0]);
    const k1 = r.int(2, 3);
    const k2 = r.int(2, 3);
    const R1: [number, number] = [M[0] + nx * k1 + r.int(-1, 1), M[1] + ny * k1 + r.int(-1, 1)];
    const R2: [number, number] = [M[0] - nx * k2 + r.int(-1, 1), M[1] - ny * k2 + r.int(-1, 1)];
    const t1 = [P, Q, R1] as const;
    const t2 = [Q, P, R2] as const;
    const sample = (tri: typeof t1) => triangleSamples(...tri).find((s) => s.x === M[0] && s.y === M[1]);
    const s1 = sample(t1);
    const owner = s1?.inside === true ? 0 : 1;
    const e1 = edgeFunctions(...t1).edges[0];
    const e2 = edgeFunctions(...t2).edges[0];
    // A pixel strictly inside triangle 1 for the barycentric part (the centroid's neighbourhood).
    const inside = triangleSamples(...t1).filter((s) => s.reason === 'interior');
    const B = inside.length > 0 ? r.pick(inside) : { x: M[0], y: M[1] };
    const [al, be, ga] = barycentric(...t1, [B.x, B.y]);
    const area2 = edgeFunctions(...t1).area2;
    const tri = (t: typeof t1): string => t.map(([x, y]) => `(${x}, ${y})`).join(', ');
    const kind = (k: string, de: boolean): string =>
      de
        ? (({ left: 'linke', right: 'rechte', bottom: 'untere', top: 'obere' } as Record<string, string>)[
            k
          ] ?? k)
        : k;
    return {
      ...base(this, seed, level),
      question: {
        de: `Dreieck 1: A, B, C = ${tri(t1)}; Dreieck 2: ${tri(t2)}. Sie teilen die Kante A→B von Dreieck 1. Das Pixel (${M[0]}, ${M[1]}) liegt genau auf ihr: welchem Dreieck gehört es nach der Füllregel (linke und untere Kanten gehören dazu)? Und die baryzentrischen Koordinaten (α, β, γ) von (${B.x}, ${B.y}) in Dreieck 1 (Brüche erlaubt)?`,
        en: `Triangle 1: A, B, C = ${tri(t1)}; triangle 2: ${tri(t2)}. They share triangle 1’s edge A→B. Pixel (${M[0]}, ${M[1]}) lies exactly on it: which triangle owns it by the fill rule (left and bottom edges are owned)? And the barycentric coordinates (α, β, γ) of (${B.x}, ${B.y}) in triangle 1 (fractions accepted)?`,
      },
      fields: [
        {
          id: 'owner',
          label: { de: 'Besitzer', en: 'Owner' },
          kind: 'choice',
          options: [
            { de: 'Dreieck 1', en: 'triangle 1' },
            { de: 'Dreieck 2', en: 'triangle 2' },
          ],
          expected: owner,
          step: 0,
        },
        { ...num('a', 'α', al, 0.01, 2), fraction: true } as Field,
        { ...num('b', 'β', be, 0.01, 2), fraction: true } as Field,
        { ...num('g', 'γ', ga, 0.01, 2), fraction: true } as Field,
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `E = 0 auf der gemeinsamen Kante. In Dreieck 1 ist sie eine ${kind(e1.kind, true)} Kante (${e1.owned ? 'gehört dazu' : 'gehört nicht dazu'}), in Dreieck 2 eine ${kind(e2.kind, true)} (${e2.owned ? 'gehört dazu' : 'gehört nicht dazu'}): das Pixel gehört Dreieck ${owner + 1} – genau einem, keine Lücke, kein doppeltes Pixel.`,
            en: `E = 0 on the shared edge. In triangle 1 it is a ${e1.kind} edge (${e1.owned ? 'owned' : 'not owned'}), in triangle 2 a ${e2.kind} edge (${e2.owned ? 'owned' : 'not owned'}): the pixel belongs to triangle ${owner + 1} – exactly one, no gap, no pixel drawn twice.`,
          },
        },
        {
          text: {
            de: `Doppelte Fläche von Dreieck 1: (B − A) × (C − A) = ${n(area2)}.`,
            en: `Twice the area of triangle 1: (B − A) × (C − A) = ${n(area2)}.`,
          },
        },
        {
          text: {
            de: `α = Fläche(P, B, C)/Fläche = ${n(al)}, β = Fläche(A, P, C)/Fläche = ${n(be)}, γ = 1 − α − β = ${n(ga)}.`,
            en: `α = area(P, B, C)/area = ${n(al)}, β = area(A, P, C)/area = ${n(be)}, γ = 1 − α − β = ${n(ga)}.`,
          },
        },
      ],
    };
  },
};
