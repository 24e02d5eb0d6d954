// Visibility exercises: a z-buffer trace (which pixels the second triangle changes, a final depth), the
// back-face test's signs for given vectors, and the colour after blending layers in a given order, from the
// core functions the chapter's widgets use.
import {
  backFaceTest,
  blendSteps,
  depthClearValue,
  viewDirectionDot,
  zBufferAfter,
  zBufferSteps,
  type DepthConvention,
  type DepthTriangle,
} from '../../core';
import { base, num } from '../fields';
import { n, rand } from '../random';
import type { Exercise, ExerciseType, Field, Level, SolutionStep } from '../types';

const GW = 7;
const GH = 6;
const RANGE = { near: 0, far: 10 };
const pt = (p: readonly number[]): string => `(${p.map((v) => n(v)).join(', ')})`;
const val = (v: number): string => (v === Number.NEGATIVE_INFINITY ? '−∞' : n(v, 3));

export const zbufferEx: ExerciseType = {
  id: 'visibility-zbuffer',
  chapter: 'visibility',
  title: { de: 'Z-Buffer: Schritt für Schritt', en: 'Z-buffer: a trace' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const conv: DepthConvention = level === 1 ? 'summary' : r.int(0, 1) === 0 ? 'opengl' : 'summary';
    // Two right triangles on a 7 × 6 grid; the second overlaps the first. Retry (seeded) until the second
    // changes at least one pixel and fails at least one test where both overlap.
    for (let attempt = 0; ; attempt++) {
      const d1 = r.int(3, 7);
      const x1 = r.int(0, 1);
      const y1 = r.int(0, 1);
      const s1 = r.int(4, 5);
      const t1: DepthTriangle = { a: [x1, y1, d1], b: [x1 + s1, y1, d1], c: [x1, y1 + s1, d1] };
      const x2 = r.int(2, 3);
      const y2 = r.int(1, 2);
      const s2 = r.int(3, 4);
      // Level 3: the second triangle is tilted (its distance changes along x).
      const dA = r.int(2, 8);
      const dB = level === 3 ? r.int(2, 8) : dA;
      const t2: DepthTriangle = { a: [x2, y2, dA], b: [x2 + s2, y2, dB], c: [x2 + s2, y2 + s2, dB] };
      const steps = [...zBufferSteps([t1, t2], GW, GH, conv, RANGE)];
      const second = steps.filter((s) => s.tri === 1);
      const changed = second.filter((s) => s.pass);
      const failed = second.filter((s) => !s.pass);
      if ((changed.length === 0 || failed.length === 0) && attempt < 40) continue;
      const final = zBufferAfter(steps, GW, GH, conv);
      const probe = second[r.int(0, second.length - 1)] ?? steps[0];
      if (probe === undefined) continue;
      const depthAt = final.depth[probe.y * GW + probe.x] ?? 0;
      const first = steps.filter((s) => s.tri === 0);
      const rule =
        conv === 'summary'
          ? {
              de: 'z = −Abstand, Start −∞, bestanden bei z > z_buf',
              en: 'z = −distance, start −∞, pass when z > z_buf',
            }
          : {
              de: 'd = (Abstand − 0)/(10 − 0), Start 1, bestanden bei d < d_buf',
              en: 'd = (distance − 0)/(10 − 0), start 1, pass when d < d_buf',
            };
      const solution: SolutionStep[] = [
        {
          text: {
            de: `Konvention: ${rule.de}. Der Puffer startet überall bei ${val(depthClearValue(conv))}.`,
            en: `Convention: ${rule.en}. The buffer starts at ${val(depthClearValue(conv))} everywhere.`,
          },
        },
        {
          text: {
            de: `Dreieck 1 (Abstand ${d1}) trifft auf einen leeren Puffer: alle ${first.length} Fragmente bestehen und speichern ${val(first[0]?.incoming ?? 0)}.`,
            en: `Triangle 1 (distance ${d1}) meets an empty buffer: all ${first.length} fragments pass and store ${val(first[0]?.incoming ?? 0)}.`,
          },
        },
        ...second.map((s) => ({
          text: {
            de: `Dreieck 2, Pixel (${s.x}, ${s.y}): neu ${val(s.incoming)} gegen ${val(s.stored)} → ${s.pass ? 'bestanden, geschrieben' : 'nicht bestanden'}.`,
            en: `Triangle 2, pixel (${s.x}, ${s.y}): incoming ${val(s.incoming)} against ${val(s.stored)} → ${s.pass ? 'passed, written' : 'failed'}.`,
          },
        })),
      ];
      const stepOf = (x: number, y: number): number => 2 + second.findIndex((s) => s.x === x && s.y === y);
      const fields: Field[] = [
        {
          id: 'changed',
          label: { de: 'Pixel, die Dreieck 2 ändert', en: 'Pixels triangle 2 changes' },
          kind: 'pixels',
          expected: changed.map((s) => [s.x, s.y]),
          steps: changed.map((s) => stepOf(s.x, s.y)),
        },
        num('depth', `z_buf${pt([probe.x, probe.y])}`, depthAt, 0.005, stepOf(probe.x, probe.y)),
      ];
      const tri = (t: DepthTriangle): string => `${pt(t.a)}, ${pt(t.b)}, ${pt(t.c)}`;
      return {
        ...base(this, seed, level),
        question: {
          de: `Ein ${GW} × ${GH}-Raster (Pixel (x, y) ist die Zelle um den ganzzahligen Punkt, Füllregel der App). Gezeichnet wird erst Dreieck 1 mit den Ecken (x, y, Abstand) ${tri(t1)}, dann Dreieck 2 mit ${tri(t2)} (Abstände linear interpoliert). Konvention: ${rule.de}. Welche Pixel ändert Dreieck 2 (z. B. (3,2) (4,2)), und welcher Wert steht am Ende bei ${pt([probe.x, probe.y])} im Tiefenpuffer?`,
          en: `A ${GW} × ${GH} grid (pixel (x, y) is the cell around the integer point, the app's fill rule). First triangle 1 with corners (x, y, distance) ${tri(t1)} is drawn, then triangle 2 with ${tri(t2)} (distances interpolated linearly). Convention: ${rule.en}. Which pixels does triangle 2 change (e.g. (3,2) (4,2)), and which value does the depth buffer hold at ${pt([probe.x, probe.y])} at the end?`,
        },
        fields,
        layout: { kind: 'list' },
        solution: [
          ...solution,
          {
            text: {
              de: `Am Ende steht bei ${pt([probe.x, probe.y])} der Wert ${val(depthAt)}.`,
              en: `At the end ${pt([probe.x, probe.y])} holds ${val(depthAt)}.`,
            },
          },
        ],
      };
    }
  },
};

const VERDICT = [
  { de: 'sichtbar (Vorderseite)', en: 'visible (front face)' },
  { de: 'Rückseite (wird verworfen)', en: 'back face (culled)' },
];
const YESNO = [
  { de: 'ja', en: 'yes' },
  { de: 'nein', en: 'no' },
];

export const backfaceEx: ExerciseType = {
  id: 'visibility-backface',
  chapter: 'visibility',
  title: { de: 'Back-Face-Culling: das Vorzeichen', en: 'Back-face culling: the sign' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const v3 = (lo: number, hi: number): [number, number, number] => [
      r.int(lo, hi),
      r.int(lo, hi),
      r.int(lo, hi),
    ];
    let a = v3(-2, 2);
    let b = v3(-2, 2);
    let c = v3(-2, 2);
    let eye = v3(-5, 5);
    let t = backFaceTest(a, b, c, eye);
    // Seeded retries until the triangle has an area and the eye is off its plane.
    for (let k = 0; k < 50 && (t.towardsEye === 0 || t.normal.every((x) => x === 0)); k++) {
      a = v3(-2, 2);
      b = v3(-2, 2);
      c = v3(-2, 2);
      eye = v3(-5, 5);
      t = backFaceTest(a, b, c, eye);
    }
    const d: [number, number, number] = [a[0] - eye[0], a[1] - eye[1], a[2] - eye[2]];
    const dn = viewDirectionDot(a, b, c, d);
    const g: [number, number, number] = [0, 0, -1];
    const gn = viewDirectionDot(a, b, c, g);
    const fields: Field[] = [
      num('nx', 'n_x', t.normal[0] + 0, 0, 0),
      num('ny', 'n_y', t.normal[1] + 0, 0, 0),
      num('nz', 'n_z', t.normal[2] + 0, 0, 0),
      num('nv', 'n · v', t.towardsEye + 0, 0, 1),
      {
        id: 'verdict',
        label: { de: 'Ergebnis', en: 'Result' },
        kind: 'choice',
        options: VERDICT,
        expected: t.backFace ? 1 : 0,
        step: 2,
      },
    ];
    if (level >= 2) fields.push(num('nd', 'n · d', dn + 0, 0, 3));
    if (level === 3) {
      fields.push(num('ng', 'n · g', gn + 0, 0, 4));
      fields.push({
        id: 'agree',
        label: { de: 'Gibt g dasselbe Ergebnis?', en: 'Does g give the same result?' },
        kind: 'choice',
        options: YESNO,
        expected: gn < 0 === !t.backFace ? 0 : 1,
        step: 4,
      });
    }
    const solution: SolutionStep[] = [
      {
        text: {
          de: `n = (b − a) × (c − a) = ${pt(t.normal.map((x) => x + 0))}.`,
          en: `n = (b − a) × (c − a) = ${pt(t.normal.map((x) => x + 0))}.`,
        },
      },
      {
        text: {
          de: `v = e − a = ${pt([eye[0] - a[0], eye[1] - a[1], eye[2] - a[2]])}, n · v = ${n(t.towardsEye)}.`,
          en: `v = e − a = ${pt([eye[0] - a[0], eye[1] - a[1], eye[2] - a[2]])}, n · v = ${n(t.towardsEye)}.`,
        },
      },
      {
        text: {
          de: `n · v ${t.towardsEye > 0 ? '> 0: sichtbar' : '≤ 0: Rückseite'} (die Regel „> 0 ist sichtbar“ gilt mit v zum Betrachter).`,
          en: `n · v ${t.towardsEye > 0 ? '> 0: visible' : '≤ 0: back face'} (the rule “> 0 is visible” holds with v towards the viewer).`,
        },
      },
      {
        text: {
          de: `Mit der Blickrichtung d = a − e = ${pt(d)}: n · d = ${n(dn)} = −(n · v); sichtbar wäre n · d < 0.`,
          en: `With the viewing direction d = a − e = ${pt(d)}: n · d = ${n(dn)} = −(n · v); visible would be n · d < 0.`,
        },
      },
      {
        text: {
          de: `Mit der festen Blickrichtung g = (0, 0, −1): n · g = ${n(gn)}, also ${gn < 0 ? '„sichtbar“' : '„Rückseite“'}: ${gn < 0 === !t.backFace ? 'dasselbe' : 'falsch, denn in der Perspektive hat jedes Dreieck seine eigene Blickrichtung'}.`,
          en: `With the fixed viewing direction g = (0, 0, −1): n · g = ${n(gn)}, so ${gn < 0 ? '“visible”' : '“back face”'}: ${gn < 0 === !t.backFace ? 'the same' : 'wrong, since in perspective every triangle has its own viewing direction'}.`,
        },
      },
    ];
    return {
      ...base(this, seed, level),
      question: {
        de: `Dreieck a = ${pt(a)}, b = ${pt(b)}, c = ${pt(c)} (Vorderseite: a, b, c gegen den Uhrzeigersinn), Auge e = ${pt(eye)}. Berechne n = (b − a) × (c − a) und n · v mit v = e − a; ist das Dreieck sichtbar?${level >= 2 ? ' Dann n · d mit der Blickrichtung d = a − e.' : ''}${level === 3 ? ' Schließlich n · g mit der festen Blickrichtung g = (0, 0, −1) der Kamera: gibt g dasselbe Ergebnis?' : ''}`,
        en: `Triangle a = ${pt(a)}, b = ${pt(b)}, c = ${pt(c)} (front: a, b, c counter-clockwise), eye e = ${pt(eye)}. Compute n = (b − a) × (c − a) and n · v with v = e − a; is the triangle visible?${level >= 2 ? ' Then n · d with the viewing direction d = a − e.' : ''}${level === 3 ? ' Finally n · g with the camera’s fixed viewing direction g = (0, 0, −1): does g give the same result?' : ''}`,
      },
      fields,
      layout: { kind: 'list' },
      solution: level === 1 ? solution.slice(0, 3) : level === 2 ? solution.slice(0, 4) : solution,
    };
  },
};

export const blendingEx: ExerciseType = {
  id: 'visibility-blending',
  chapter: 'visibility',
  title: { de: 'Alpha-Blending in einer Reihenfolge', en: 'Alpha blending in an order' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const colour = (): { r: number; g: number; b: number } => ({
      r: r.int(0, 10) / 10,
      g: r.int(0, 10) / 10,
      b: r.int(0, 10) / 10,
    });
    const bg = colour();
    const count = level === 1 ? 2 : 3;
    const alphas = [0.2, 0.25, 0.4, 0.5, 0.6, 0.75, 0.8];
    const layers = Array.from({ length: count }, () => ({ color: colour(), alpha: r.pick(alphas) }));
    const steps = [...blendSteps(bg, layers)];
    const last = steps[steps.length - 1];
    const result = last?.after ?? bg;
    const fields: Field[] = [
      num('r', 'r', result.r, 0.005, count - 1),
      num('g', 'g', result.g, 0.005, count - 1),
      num('b', 'b', result.b, 0.005, count - 1),
    ];
    const reversed = [...blendSteps(bg, [...layers].reverse())];
    const rev = reversed[reversed.length - 1]?.after ?? bg;
    if (level === 3) fields.push(num('rr', 'r (umgekehrt / reversed)', rev.r, 0.005, count));
    const c3 = (c: { r: number; g: number; b: number }): string => pt([c.r, c.g, c.b]);
    const solution: SolutionStep[] = steps.map((s, i) => ({
      text: {
        de: `Schicht ${i + 1} (α = ${n(s.alpha)}): P = (1 − ${n(s.alpha)})·${c3(s.before)} + ${n(s.alpha)}·${c3(layers[i]?.color ?? bg)} = ${c3(s.after)}.`,
        en: `Layer ${i + 1} (α = ${n(s.alpha)}): P = (1 − ${n(s.alpha)})·${c3(s.before)} + ${n(s.alpha)}·${c3(layers[i]?.color ?? bg)} = ${c3(s.after)}.`,
      },
    }));
    if (level === 3)
      solution.push({
        text: {
          de: `Umgekehrt (Schicht ${count} zuerst): ${c3(rev)}; r = ${n(rev.r)} statt ${n(result.r)}: die Reihenfolge zählt.`,
          en: `Reversed (layer ${count} first): ${c3(rev)}; r = ${n(rev.r)} instead of ${n(result.r)}: the order matters.`,
        },
      });
    const list = layers.map((l, i) => `${i + 1}: O = ${c3(l.color)}, α = ${n(l.alpha)}`).join('; ');
    return {
      ...base(this, seed, level),
      question: {
        de: `Hintergrund B = ${c3(bg)} (deckend). Die Schichten werden von hinten nach vorn in dieser Reihenfolge gezeichnet, jede mit P = (1 − α)·B + α·O: ${list}. Welche Farbe (r, g, b) ergibt sich?${level === 3 ? ' Und welches r, wenn man sie in umgekehrter Reihenfolge zeichnet?' : ''}`,
        en: `Background B = ${c3(bg)} (opaque). The layers are drawn back to front in this order, each with P = (1 − α)·B + α·O: ${list}. Which colour (r, g, b) results?${level === 3 ? ' And which r when they are drawn in reverse order?' : ''}`,
      },
      fields,
      layout: { kind: 'list' },
      solution,
    };
  },
};
