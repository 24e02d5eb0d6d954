// Rasterisation exercises: Bresenham's pixels and D, and the scanline AET, from the core traces.
import { bresenhamSetup, bresenhamSteps, scanlineEdgeTable, scanlineSteps } from '../../core';
import { ordinal } from '../../services/ordinal';
import { n, rand } from '../random';
import { base, vertexLetter } from '../fields';
import type { Exercise, ExerciseType, Field, Level, SolutionStep } from '../types';

function lineFor(seed: number, level: Level): [number, number, number, number] {
  const r = rand(seed);
  const x0 = r.int(0, 3);
  const y0 = r.int(0, 3);
  const len = level === 1 ? r.int(4, 6) : level === 2 ? r.int(5, 7) : r.int(6, 9);
  const minor = r.int(0, len);
  // Level 1: first octant only; level 2: shallow lines in any direction; level 3: any octant.
  let dx = len;
  let dy = minor;
  if (level >= 2 && r.int(0, 1) === 1) dy = -dy;
  if (level >= 2 && r.int(0, 1) === 1) dx = -dx;
  if (level === 3 && r.int(0, 1) === 1) [dx, dy] = [dy, dx];
  if (level === 1 && dy === dx) dy -= 1;
  return [
    x0 + Math.max(0, -dx),
    y0 + Math.max(0, -dy),
    x0 + Math.max(0, -dx) + dx,
    y0 + Math.max(0, -dy) + dy,
  ];
}

function setupSteps(x0: number, y0: number, x1: number, y1: number): SolutionStep[] {
  const s = bresenhamSetup(x0, y0, x1, y1);
  const norm: string[] = [];
  if (s.swappedXY) norm.push('|m| > 1: x ↔ y');
  if (s.swappedEnds) norm.push('x0 > x1: P0 ↔ P1');
  if (s.yStep < 0) norm.push('m < 0: y −= 1');
  const normText = norm.length === 0 ? '—' : norm.join(', ');
  return [
    {
      text: {
        de: `Schritt 0: Oktant ${s.octant}. Normalisierung: ${normText}. Dann dx = ${s.dx}, dy = ${s.dy}, D = dx − 2·dy = ${s.D0}, dDE = −2·dy = ${s.dDE}, dDNE = 2·(dx − dy) = ${s.dDNE}.`,
        en: `Step 0: octant ${s.octant}. Normalisation: ${normText}. Then dx = ${s.dx}, dy = ${s.dy}, D = dx − 2·dy = ${s.D0}, dDE = −2·dy = ${s.dDE}, dDNE = 2·(dx − dy) = ${s.dDNE}.`,
      },
    },
  ];
}

/** Trace step k (1, 2, …) sets the k-th pixel: the same number as in the solution list (the set-up is step 0). */
function traceSteps(x0: number, y0: number, x1: number, y1: number): SolutionStep[] {
  return [...bresenhamSteps(x0, y0, x1, y1)].map((st) => ({
    text: {
      de: `Schritt ${st.index + 1}: Pixel (${st.x}, ${st.y}), D = ${st.D} → ${st.move === 'NE' ? 'D < 0: Neben- und Hauptachse (NE)' : 'D ≥ 0: nur Hauptachse (E)'}, D = ${st.DNext}.`,
      en: `Step ${st.index + 1}: pixel (${st.x}, ${st.y}), D = ${st.D} → ${st.move === 'NE' ? 'D < 0: minor and major axis (NE)' : 'D ≥ 0: major axis only (E)'}, D = ${st.DNext}.`,
    },
  }));
}

export const bresenhamPixels: ExerciseType = {
  id: 'bresenham-pixels',
  chapter: 'raster',
  title: { de: 'Bresenham: Pixel einer Linie', en: 'Bresenham: the pixels of a line' },
  generate(seed, level): Exercise {
    const [x0, y0, x1, y1] = lineFor(seed, level);
    const steps = [...bresenhamSteps(x0, y0, x1, y1)];
    const solution = [...setupSteps(x0, y0, x1, y1), ...traceSteps(x0, y0, x1, y1)];
    const field: Field = {
      id: 'pixels',
      label: { de: 'Pixel (x, y)', en: 'Pixels (x, y)' },
      kind: 'pixels',
      expected: steps.map((s) => [s.x, s.y]),
      // Solution step 0 is the set-up; trace step i is solution step i + 1.
      steps: steps.map((s) => s.index + 1),
    };
    return {
      ...base(this, seed, level),
      question: {
        de: `Welche Pixel setzt der Bresenham-Algorithmus der Vorlesung für die Linie von (${x0}, ${y0}) nach (${x1}, ${y1})? Liste sie auf, z. B. (0,0) (1,1).`,
        en: `Which pixels does the lecture's Bresenham algorithm set for the line from (${x0}, ${y0}) to (${x1}, ${y1})? List them, e.g. (0,0) (1,1).`,
      },
      fields: [field],
      layout: { kind: 'list' },
      solution,
      firstStep: 0,
    };
  },
};

export const bresenhamD: ExerciseType = {
  id: 'bresenham-d',
  chapter: 'raster',
  title: { de: 'Bresenham: die Entscheidungsvariable D', en: 'Bresenham: the decision variable D' },
  generate(seed, level): Exercise {
    const [x0, y0, x1, y1] = lineFor(seed, level);
    const steps = [...bresenhamSteps(x0, y0, x1, y1)];
    const k = rand(seed + 1).int(1, Math.max(1, steps.length - 1));
    const st = steps[k - 1];
    const expected = st?.DNext ?? 0;
    return {
      ...base(this, seed, level),
      question: {
        de: `Linie von (${x0}, ${y0}) nach (${x1}, ${y1}) mit dem Bresenham-Algorithmus der Vorlesung (D = dx − 2·dy zu Beginn, D < 0: Schritt in beiden Achsen). Welchen Wert hat D nach ${k} ${k === 1 ? 'Schritt' : 'Schritten'}, also nach der Entscheidung beim ${ordinal(k, 'de')} gesetzten Pixel?`,
        en: `Line from (${x0}, ${y0}) to (${x1}, ${y1}) with the lecture's Bresenham algorithm (D = dx − 2·dy at the start, D < 0: step on both axes). What is D after ${k} ${k === 1 ? 'step' : 'steps'}, i.e. after the decision at the ${ordinal(k, 'en')} pixel set?`,
      },
      fields: [{ id: 'D', label: { de: 'D', en: 'D' }, kind: 'number', expected, tol: 0, step: k }],
      layout: { kind: 'list' },
      solution: [...setupSteps(x0, y0, x1, y1), ...traceSteps(x0, y0, x1, y1).slice(0, k)],
      firstStep: 0,
    };
  },
};

function polygonFor(seed: number, level: Level): Array<[number, number]> {
  const r = rand(seed);
  // Level 1: a triangle; 2: a convex quadrilateral; 3: a concave pentagon (the lecture's kind of example).
  if (level === 1)
    return [
      [r.int(0, 2), r.int(0, 1)],
      [r.int(7, 9), r.int(1, 3)],
      [r.int(3, 6), r.int(6, 8)],
    ];
  if (level === 2)
    return [
      [r.int(0, 2), r.int(0, 2)],
      [r.int(6, 8), r.int(0, 1)],
      [r.int(7, 9), r.int(5, 7)],
      [r.int(1, 3), r.int(6, 8)],
    ];
  return [
    [r.int(0, 1), r.int(0, 1)],
    [r.int(8, 9), r.int(0, 2)],
    [r.int(7, 9), r.int(7, 8)],
    [r.int(4, 5), r.int(3, 4)],
    [r.int(0, 2), r.int(6, 8)],
  ];
}

export const scanlineAet: ExerciseType = {
  id: 'scanline-aet',
  chapter: 'raster',
  title: { de: 'Scanline: die aktive Kantentabelle', en: 'Scanline: the active edge table' },
  generate(seed, level): Exercise {
    const poly = polygonFor(seed, level);
    const et = scanlineEdgeTable(poly);
    const steps = [...scanlineSteps(poly)];
    const pickable = steps.filter((s) => s.aet.length > 0);
    const st = pickable[rand(seed + 7).int(0, Math.max(0, pickable.length - 1))] ?? steps[0];
    const y = st?.y ?? 0;
    const rows = st?.aet ?? [];
    const stepIndex = st?.index ?? 0;
    const fields: Field[] = [];
    const layoutRows: string[][] = [];
    rows.forEach((row, i) => {
      fields.push({
        id: `x${i}`,
        label: { de: `${row.name}: x_inters`, en: `${row.name}: x_inters` },
        kind: 'number',
        expected: row.x,
        tol: 0.01,
        step: 1 + stepIndex,
        fraction: true,
      });
      fields.push({
        id: `u${i}`,
        label: { de: `${row.name}: y_upper`, en: `${row.name}: y_upper` },
        kind: 'number',
        expected: row.y_upper,
        tol: 0,
        step: 0,
      });
      fields.push({
        id: `m${i}`,
        label: { de: `${row.name}: 1/m`, en: `${row.name}: 1/m` },
        kind: 'number',
        expected: row.invM,
        tol: 0.01,
        step: 0,
        fraction: true,
      });
      layoutRows.push([`x${i}`, `u${i}`, `m${i}`]);
    });
    // One naming throughout: vertices A, B, C, … and edges AB, BC, … as the core's edge table names them.
    const vs = poly.map(([x, yy], i) => `${vertexLetter(i)} = (${x}, ${yy})`).join(', ');
    const nameOf = (id: number): string => et.edges.find((e) => e.id === id)?.name ?? String(id);
    const etText = et.edges
      .map(
        (e) =>
          `${e.name}: y_lower = ${e.y_lower}, x_lower = ${n(e.x_lower)}, y_upper = ${e.y_upper}, 1/m = ${n(e.invM)}`,
      )
      .join('; ');
    const solution: SolutionStep[] = [
      {
        text: {
          de: `Kantentabelle (nach y_lower sortiert, waagerechte Kanten entfallen): ${etText}.`,
          en: `Edge table (sorted by y_lower, horizontal edges dropped): ${etText}.`,
        },
      },
      ...steps.slice(0, stepIndex + 1).map((s) => ({
        text: {
          de: `y = ${s.y}: AET = ${s.aet.map((a) => `${a.name} (x_inters = ${n(a.x)}, y_upper = ${a.y_upper})`).join(', ') || '∅'}${s.entered.length > 0 ? `; neu: ${s.entered.map(nameOf).join(', ')}` : ''}.`,
          en: `y = ${s.y}: AET = ${s.aet.map((a) => `${a.name} (x_inters = ${n(a.x)}, y_upper = ${a.y_upper})`).join(', ') || '∅'}${s.entered.length > 0 ? `; entered: ${s.entered.map(nameOf).join(', ')}` : ''}.`,
        },
      })),
    ];
    return {
      ...base(this, seed, level),
      question: {
        de: `Polygon ${vs} (Kanten AB, BC, … zurück zu A). Gib die aktive Kantentabelle bei y_scan = ${y} an, sortiert nach x_inters (Brüche wie −1/2 sind erlaubt).`,
        en: `Polygon ${vs} (edges AB, BC, … back to A). Give the active edge table at y_scan = ${y}, sorted by x_inters (fractions such as −1/2 are accepted).`,
      },
      fields,
      layout: {
        kind: 'table',
        columns: [
          { de: 'x_inters', en: 'x_inters' },
          { de: 'y_upper', en: 'y_upper' },
          { de: '1/m', en: '1/m' },
        ],
        rows: layoutRows,
        rowLabels: rows.map((row) => row.name),
        rowHead: { de: 'Kante', en: 'Edge' },
      },
      solution,
    };
  },
};
