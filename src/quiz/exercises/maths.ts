// Exercises on colour, transformations, viewing, shading, ray tracing and perspective-correct interpolation,
// each computed by the same core functions the widgets use.
import {
  cmyToCmyk,
  compose2,
  degToRad,
  hsvToRgb,
  lookAt,
  perspectiveCorrectSteps,
  phongTerms,
  reflect2,
  rgbToHsvSteps,
  rotate2,
  scale2,
  sphereDetail,
  translate2,
  triangleDetail,
} from '../../core';
import { base, num } from '../fields';
import { n, rand } from '../random';
import type { Bi, ExerciseType, Field } from '../types';

export const rgbToHsvEx: ExerciseType = {
  id: 'colour-rgb-hsv',
  chapter: 'colour',
  title: { de: 'Farbe: RGB → HSV', en: 'Colour: RGB → HSV' },
  generate(seed, level) {
    const r = rand(seed);
    // Level 1 uses the lecture's pure colours and greys; higher levels any 8-bit colour.
    const pure: Array<[number, number, number]> = [
      [255, 0, 0],
      [0, 255, 0],
      [0, 0, 255],
      [255, 255, 0],
      [0, 255, 255],
      [255, 0, 255],
      [128, 128, 128],
      [0, 0, 0],
      [255, 255, 255],
    ];
    const [R, G, B] = level === 1 ? r.pick(pure) : [r.int(0, 255), r.int(0, 255), r.int(0, 255)];
    const st = rgbToHsvSteps({ r: R / 255, g: G / 255, b: B / 255 });
    return {
      ...base(this, seed, level),
      question: {
        de: `Rechne (R, G, B) = (${R}, ${G}, ${B}) (0–255) in HSV um: H in Grad, S und V in [0, 1]. Für Grautöne ist H = 0.`,
        en: `Convert (R, G, B) = (${R}, ${G}, ${B}) (0–255) to HSV: H in degrees, S and V in [0, 1]. For greys H = 0.`,
      },
      fields: [num('h', 'H (°)', st.h, 0.6, 1), num('s', 'S', st.s, 0.005, 2), num('v', 'V', st.v, 0.005, 0)],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `max = ${n(st.max)}, min = ${n(st.min)}, Δ = max − min = ${n(st.delta)}; V = max = ${n(st.v)}.`,
            en: `max = ${n(st.max)}, min = ${n(st.min)}, Δ = max − min = ${n(st.delta)}; V = max = ${n(st.v)}.`,
          },
        },
        {
          text: {
            de: `Fall ${st.sector}: ${st.formula} ⇒ H = ${n(st.h, 2)}°.`,
            en: `Case ${st.sector}: ${st.formula} ⇒ H = ${n(st.h, 2)}°.`,
          },
        },
        {
          text: {
            de: `S = Δ / max = ${n(st.s)} (0, wenn max = 0).`,
            en: `S = Δ / max = ${n(st.s)} (0 when max = 0).`,
          },
        },
      ],
    };
  },
};

export const hsvToRgbEx: ExerciseType = {
  id: 'colour-hsv-rgb',
  chapter: 'colour',
  title: { de: 'Farbe: HSV → RGB', en: 'Colour: HSV → RGB' },
  generate(seed, level) {
    const r = rand(seed);
    const h = level === 1 ? r.pick([0, 60, 120, 180, 240, 300]) : r.int(0, 359);
    const s = level === 1 ? 1 : r.dec(0.2, 1, 2);
    const v = level === 1 ? r.pick([0.5, 1]) : r.dec(0.2, 1, 2);
    const c = hsvToRgb({ h, s, v });
    const sector = Math.floor(h / 60);
    return {
      ...base(this, seed, level),
      question: {
        de: `Rechne (H, S, V) = (${h}°, ${s}, ${v}) in RGB mit Werten in [0, 1] um.`,
        en: `Convert (H, S, V) = (${h}°, ${s}, ${v}) to RGB with values in [0, 1].`,
      },
      fields: [num('r', 'R', c.r, 0.005, 1), num('g', 'G', c.g, 0.005, 1), num('b', 'B', c.b, 0.005, 1)],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `Sektor ⌊H/60°⌋ = ${sector}, f = H/60° − ${sector} = ${n(h / 60 - sector)}; p = V(1 − S) = ${n(v * (1 - s))}, q = V(1 − S·f) = ${n(v * (1 - s * (h / 60 - sector)))}, t = V(1 − S(1 − f)) = ${n(v * (1 - s * (1 - (h / 60 - sector))))}.`,
            en: `Sector ⌊H/60°⌋ = ${sector}, f = H/60° − ${sector} = ${n(h / 60 - sector)}; p = V(1 − S) = ${n(v * (1 - s))}, q = V(1 − S·f) = ${n(v * (1 - s * (h / 60 - sector)))}, t = V(1 − S(1 − f)) = ${n(v * (1 - s * (1 - (h / 60 - sector))))}.`,
          },
        },
        {
          text: {
            de: `(R, G, B) = (${n(c.r)}, ${n(c.g)}, ${n(c.b)}).`,
            en: `(R, G, B) = (${n(c.r)}, ${n(c.g)}, ${n(c.b)}).`,
          },
        },
      ],
    };
  },
};

export const cmyToCmykEx: ExerciseType = {
  id: 'colour-cmy-cmyk',
  chapter: 'colour',
  title: { de: 'Farbe: CMY → CMYK', en: 'Colour: CMY → CMYK' },
  generate(seed, level) {
    const r = rand(seed);
    const d = level === 1 ? 1 : 2;
    const c = { c: r.dec(0, 1, d), m: r.dec(0, 1, d), y: r.dec(0, 1, d) };
    const k = cmyToCmyk(c);
    return {
      ...base(this, seed, level),
      question: {
        de: `Rechne (C, M, Y) = (${c.c}, ${c.m}, ${c.y}) in CMYK um, in der Form der Vorlesung (K = min(C, M, Y), dann C − K, M − K, Y − K).`,
        en: `Convert (C, M, Y) = (${c.c}, ${c.m}, ${c.y}) to CMYK in the lecture's form (K = min(C, M, Y), then C − K, M − K, Y − K).`,
      },
      fields: [
        num('k', 'K', k.k, 0.005, 0),
        num('c', 'C', k.c, 0.005, 1),
        num('m', 'M', k.m, 0.005, 1),
        num('y', 'Y', k.y, 0.005, 1),
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `K = min(${c.c}, ${c.m}, ${c.y}) = ${n(k.k)}.`,
            en: `K = min(${c.c}, ${c.m}, ${c.y}) = ${n(k.k)}.`,
          },
        },
        {
          text: {
            de: `C = ${n(k.c)}, M = ${n(k.m)}, Y = ${n(k.y)} (jeweils minus K). Druckprogramme normieren oft zusätzlich: C' = (C − K)/(1 − K).`,
            en: `C = ${n(k.c)}, M = ${n(k.m)}, Y = ${n(k.y)} (each minus K). Print tools often normalise as well: C' = (C − K)/(1 − K).`,
          },
        },
      ],
    };
  },
};

type Op = { name: Bi; tex: string; m: ReturnType<typeof translate2> };

function randomOp(r: ReturnType<typeof rand>): Op {
  switch (r.int(0, 3)) {
    case 0: {
      const tx = r.int(-3, 3);
      const ty = r.int(-3, 3);
      return {
        name: { de: `Verschiebung um (${tx}, ${ty})`, en: `translation by (${tx}, ${ty})` },
        tex: `T(${tx},${ty})`,
        m: translate2(tx, ty),
      };
    }
    case 1: {
      const deg = r.pick([90, 180, 270, -90]);
      return {
        name: {
          de: `Drehung um ${deg}° (gegen den Uhrzeigersinn)`,
          en: `rotation by ${deg}° (counter-clockwise)`,
        },
        tex: `R(${deg}^\\circ)`,
        m: rotate2(degToRad(deg)),
      };
    }
    case 2: {
      const sx = r.pick([2, 3, 0.5]);
      // No negative factors: the lecture keeps reflections as their own operation (case 3 below).
      const sy = r.pick([1, 2, 0.5]);
      return {
        name: { de: `Skalierung mit (${sx}, ${sy})`, en: `scaling by (${sx}, ${sy})` },
        tex: `S(${sx},${sy})`,
        m: scale2(sx, sy),
      };
    }
    default: {
      const axis = r.pick(['x', 'y'] as const);
      return {
        name: { de: `Spiegelung an der ${axis}-Achse`, en: `reflection across the ${axis}-axis` },
        tex: `M_${axis}`,
        m: reflect2(axis),
      };
    }
  }
}

export const composeMatrixEx: ExerciseType = {
  id: 'transform-compose',
  chapter: 'transform',
  title: { de: 'Transformationen: Matrix einer Folge', en: 'Transformations: the matrix of a sequence' },
  generate(seed, level) {
    const r = rand(seed);
    const ops = Array.from({ length: level + 1 }, () => randomOp(r));
    // "First A, then B" is the product B·A: the last factor acts first (column vectors).
    const product = compose2(...[...ops].reverse().map((o) => o.m));
    // The slip the order step is about: the factors multiplied in the order they are applied.
    const swapped = compose2(...ops.map((o) => o.m));
    const at = (m: ArrayLike<number>, i: number, j: number): number => m[j * 3 + i] ?? 0;
    const fields: Field[] = [];
    const slip: Record<string, number> = {};
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        // Each entry comes from multiplying out (the last step); the order step is named only for the slip.
        fields.push(num(`m${i}${j}`, `M[${i + 1},${j + 1}]`, at(product, i, j), 1e-6, ops.length + 1));
        slip[`m${i}${j}`] = at(swapped, i, j);
      }
    }
    const differs = fields.some(
      (f) => f.kind === 'number' && Math.abs(f.expected - (slip[f.id] ?? 0)) > 1e-6,
    );
    const order = ops.map((o) => o.name);
    // The solution is plain text (its M_x gets a real subscript): a degree sign instead of the TeX one.
    const plain = (o: Op): string => o.tex.replace(/\^\\circ/g, '°');
    const factors = [...ops].reverse().map(plain).join(' · ');
    const rows = [0, 1, 2].map((i) => [0, 1, 2].map((j) => n(at(product, i, j))).join('  ')).join('; ');
    return {
      ...base(this, seed, level),
      question: {
        de: `Gib die homogene 3×3-Matrix an, die einen Punkt zuerst ${order.map((o) => o.de).join(', dann ')} unterzieht (Spaltenvektoren, p' = M·p).`,
        en: `Give the homogeneous 3×3 matrix that applies first ${order.map((o) => o.en).join(', then ')} to a point (column vectors, p' = M·p).`,
      },
      fields,
      layout: { kind: 'matrix', rows: 3, cols: 3 },
      solution: [
        ...ops.map((o, i) => ({
          text: {
            de: `Schritt ${i + 1}: ${o.name.de} = ${plain(o)}.`,
            en: `Step ${i + 1}: ${o.name.en} = ${plain(o)}.`,
          },
        })),
        {
          text: {
            de: `Der zuerst angewandte Faktor steht rechts: M = ${factors}.`,
            en: `The factor applied first stands on the right: M = ${factors}.`,
          },
        },
        {
          text: {
            de: `Ausmultipliziert (Zeile für Zeile): M = (${rows}).`,
            en: `Multiplied out (row by row): M = (${rows}).`,
          },
        },
      ],
      // Only an answer that is the product in the other order is an order mistake.
      mistakes: differs ? [{ values: slip, step: ops.length }] : [],
    };
  },
};

export const cameraBasisEx: ExerciseType = {
  id: 'viewing-uvw',
  chapter: 'viewing',
  title: { de: 'Kamera: u, v, w aus e, g, t', en: 'Camera: u, v, w from e, g, t' },
  generate(seed, level) {
    const r = rand(seed);
    for (;;) {
      const e = [r.int(-3, 3), r.int(-1, 3), r.int(1, 5)];
      const g = level === 1 ? [0, 0, -1] : [r.int(-2, 2), r.int(-2, 1), r.int(-3, -1)];
      const t = level === 3 ? [r.int(-1, 1), 1, r.int(-1, 1)] : [0, 1, 0];
      const target = [e[0]! + g[0]!, e[1]! + g[1]!, e[2]! + g[2]!];
      let cam: ReturnType<typeof lookAt>;
      try {
        cam = lookAt(new Float64Array(e), new Float64Array(target), new Float64Array(t));
      } catch {
        continue; // t parallel to g: draw again
      }
      const vec = (v: ArrayLike<number>): string => `(${Array.from(v, (x) => n(x, 3)).join(', ')})`;
      const fields: Field[] = [];
      (['u', 'v', 'w'] as const).forEach((name, k) => {
        const vv = cam[name];
        for (let i = 0; i < 3; i++)
          fields.push(
            num(`${name}${i}`, `${name}${'xyz'[i]}`, vv[i] ?? 0, 0.005, k === 0 ? 1 : k === 1 ? 2 : 0),
          );
      });
      return {
        ...base(this, seed, level),
        question: {
          de: `Kamera mit e = ${vec(e)}, Blickrichtung g = ${vec(g)} und Oben-Vektor t = ${vec(t)}. Berechne w = −g/‖g‖, u = (t × w)/‖t × w‖ und v = w × u (3 Nachkommastellen).`,
          en: `Camera with e = ${vec(e)}, gaze g = ${vec(g)} and up vector t = ${vec(t)}. Compute w = −g/‖g‖, u = (t × w)/‖t × w‖ and v = w × u (3 decimals).`,
        },
        fields,
        layout: {
          kind: 'table',
          columns: [
            { de: 'x', en: 'x' },
            { de: 'y', en: 'y' },
            { de: 'z', en: 'z' },
          ],
          rows: [
            ['u0', 'u1', 'u2'],
            ['v0', 'v1', 'v2'],
            ['w0', 'w1', 'w2'],
          ],
        },
        solution: [
          { text: { de: `w = −g/‖g‖ = ${vec(cam.w)}.`, en: `w = −g/‖g‖ = ${vec(cam.w)}.` } },
          {
            text: { de: `u = (t × w)/‖t × w‖ = ${vec(cam.u)}.`, en: `u = (t × w)/‖t × w‖ = ${vec(cam.u)}.` },
          },
          { text: { de: `v = w × u = ${vec(cam.v)}.`, en: `v = w × u = ${vec(cam.v)}.` } },
        ],
      };
    }
  },
};

export const phongEx: ExerciseType = {
  id: 'shading-phong',
  chapter: 'shading',
  title: { de: 'Phong: Helligkeit an einem Punkt', en: 'Phong: the brightness at a point' },
  generate(seed, level) {
    const r = rand(seed);
    const deg = level === 1 ? r.pick([0, 60]) : r.int(0, 80);
    const a = degToRad(deg);
    const viewDeg = level === 1 ? deg : r.int(-60, 60);
    const b = degToRad(viewDeg);
    const ka = r.dec(0.1, 0.3, 1);
    const kd = r.dec(0.4, 0.8, 1);
    const ks = r.dec(0.2, 0.6, 1);
    const ns = r.pick([1, 2, 4, 8]);
    const grey = (x: number) => ({ r: x, g: x, b: x });
    const p = phongTerms({
      normal: new Float64Array([0, 1, 0]),
      toLight: new Float64Array([Math.sin(a), Math.cos(a), 0]),
      toViewer: new Float64Array([-Math.sin(b), Math.cos(b), 0]),
      ka: grey(ka),
      kd: grey(kd),
      ks: grey(ks),
      shininess: ns,
      ambient: grey(1),
      light: grey(1),
    });
    // The viewer's side as drawn by toViewer = (−sin b, cos b, 0): b > 0 is the −x side, b < 0 the light's side.
    const viewer =
      viewDeg === 0
        ? {
            de: 'der Betrachter steht senkrecht über dem Punkt (in Richtung der Normalen)',
            en: 'the viewer is straight above the point (along the normal)',
          }
        : viewDeg > 0
          ? {
              de: `der Betrachter steht unter ${viewDeg}° zur Normalen auf der anderen Seite (−x)`,
              en: `the viewer stands at ${viewDeg}° to the normal on the other side (−x)`,
            }
          : {
              de: `der Betrachter steht unter ${-viewDeg}° zur Normalen auf derselben Seite wie das Licht (+x)`,
              en: `the viewer stands at ${-viewDeg}° to the normal on the same side as the light (+x)`,
            };
    return {
      ...base(this, seed, level),
      question: {
        de: `Normale n = (0, 1, 0). Das Licht fällt unter ${deg}° zur Normalen ein (Richtung zum Licht in der xy-Ebene, +x-Seite), ${viewer.de}. k_a = ${ka}, k_d = ${kd}, k_s = ${ks}, n_s = ${ns}, I_a = I = 1. Berechne die drei Phong-Terme und die Summe.`,
        en: `Normal n = (0, 1, 0). The light comes in at ${deg}° to the normal (direction to the light in the xy plane, +x side), ${viewer.en}. k_a = ${ka}, k_d = ${kd}, k_s = ${ks}, n_s = ${ns}, I_a = I = 1. Compute the three Phong terms and their sum.`,
      },
      fields: [
        { ...num('a', 'ambient', p.ambient.r, 0.005, 0), label: { de: 'ambient', en: 'ambient' } },
        { ...num('d', 'diffuse', p.diffuse.r, 0.005, 1), label: { de: 'diffus', en: 'diffuse' } },
        { ...num('s', 'specular', p.specular.r, 0.005, 2), label: { de: 'spekular', en: 'specular' } },
        { ...num('sum', 'sum', p.color.r, 0.01, 3), label: { de: 'Summe', en: 'sum' } },
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `ambient = k_a · I_a = ${n(p.ambient.r)} (ein Produkt, nicht k_a + I_a wie in der Zusammenfassung).`,
            en: `ambient = k_a · I_a = ${n(p.ambient.r)} (a product, not k_a + I_a as in the summary).`,
          },
        },
        {
          text: {
            de: `n·l = cos ${deg}° = ${n(p.nDotL)}; diffus = k_d · I · max(0, n·l) = ${n(p.diffuse.r)}.`,
            en: `n·l = cos ${deg}° = ${n(p.nDotL)}; diffuse = k_d · I · max(0, n·l) = ${n(p.diffuse.r)}.`,
          },
        },
        {
          text: {
            de: `r = 2(n·l)n − l, r·v = ${n(p.rDotV)}; spekular = k_s · I · max(0, r·v)^${ns} = ${n(p.specular.r)}.`,
            en: `r = 2(n·l)n − l, r·v = ${n(p.rDotV)}; specular = k_s · I · max(0, r·v)^${ns} = ${n(p.specular.r)}.`,
          },
        },
        { text: { de: `Summe = ${n(p.color.r)}.`, en: `Sum = ${n(p.color.r)}.` } },
      ],
    };
  },
};

export const raySphereEx: ExerciseType = {
  id: 'raytrace-sphere',
  chapter: 'raytrace',
  title: { de: 'Strahl–Kugel: der Parameter t', en: 'Ray–sphere: the parameter t' },
  generate(seed, level) {
    const r = rand(seed);
    for (;;) {
      const e = [0, 0, 0];
      const d = level === 1 ? [0, 0, -1] : [r.int(-1, 1), r.int(-1, 1), -r.int(1, 3)];
      const c = [r.int(-2, 2), r.int(-2, 2), -r.int(5, 9)];
      const rad = r.int(1, 3);
      const s = sphereDetail(new Float64Array(e), new Float64Array(d), new Float64Array(c), rad);
      if (s.t === null && level < 3) continue;
      const hit = s.t !== null;
      return {
        ...base(this, seed, level),
        question: {
          de: `Strahl p(t) = e + t·d mit e = (0, 0, 0), d = (${d.join(', ')}); Kugel mit Mittelpunkt (${c.join(', ')}) und Radius ${rad}. Gib a, b, c der quadratischen Gleichung, die Diskriminante und das t des ersten Treffers an (−1, wenn es keinen gibt).`,
          en: `Ray p(t) = e + t·d with e = (0, 0, 0), d = (${d.join(', ')}); sphere with centre (${c.join(', ')}) and radius ${rad}. Give a, b, c of the quadratic, the discriminant and the t of the first hit (−1 when there is none).`,
        },
        fields: [
          num('a', 'a', s.a, 1e-6, 0),
          num('b', 'b', s.b, 1e-6, 0),
          num('c', 'c', s.c, 1e-6, 0),
          num('disc', 'b² − 4ac', s.discriminant, 1e-6, 1),
          num('t', 't', hit ? (s.t ?? -1) : -1, 0.005, 2),
        ],
        layout: { kind: 'list' },
        solution: [
          {
            text: {
              de: `a = d·d = ${n(s.a)}, b = 2 d·(e − c) = ${n(s.b)}, c = (e − c)·(e − c) − r² = ${n(s.c)}.`,
              en: `a = d·d = ${n(s.a)}, b = 2 d·(e − c) = ${n(s.b)}, c = (e − c)·(e − c) − r² = ${n(s.c)}.`,
            },
          },
          {
            text: {
              de: `Diskriminante b² − 4ac = ${n(s.discriminant)}${s.discriminant < 0 ? ' < 0: kein Treffer' : ''}.`,
              en: `Discriminant b² − 4ac = ${n(s.discriminant)}${s.discriminant < 0 ? ' < 0: no hit' : ''}.`,
            },
          },
          {
            text: {
              de: `Nullstellen ${s.roots.map((x) => n(x)).join(', ') || '—'}; es zählt die kleinste positive: t = ${hit ? n(s.t ?? 0) : '—'}.`,
              en: `Roots ${s.roots.map((x) => n(x)).join(', ') || '—'}; the smallest positive one counts: t = ${hit ? n(s.t ?? 0) : '—'}.`,
            },
          },
        ],
      };
    }
  },
};

export const rayTriangleEx: ExerciseType = {
  id: 'raytrace-triangle',
  chapter: 'raytrace',
  title: { de: 'Strahl–Dreieck: β und γ (Cramer)', en: 'Ray–triangle: β and γ (Cramer)' },
  generate(seed, level) {
    const r = rand(seed);
    const z = -r.int(2, 6);
    const A = [r.int(-3, -1), r.int(-3, -1), z];
    const B = [r.int(1, 3), r.int(-3, -1), z + (level === 1 ? 0 : r.int(-1, 1))];
    const C = [r.int(-1, 1), r.int(1, 3), z + (level === 1 ? 0 : r.int(-1, 1))];
    const d = [level === 3 ? r.dec(-0.5, 0.5, 1) : 0, level === 3 ? r.dec(-0.5, 0.5, 1) : 0, -1];
    const o = [r.int(-1, 1), r.int(-1, 1), 0];
    const s = triangleDetail(
      new Float64Array(o),
      new Float64Array(d),
      new Float64Array(A),
      new Float64Array(B),
      new Float64Array(C),
    );
    return {
      ...base(this, seed, level),
      question: {
        de: `Strahl e = (${o.join(', ')}), d = (${d.join(', ')}); Dreieck A = (${A.join(', ')}), B = (${B.join(', ')}), C = (${C.join(', ')}). Löse [d, A−B, A−C]·(t, β, γ) = A − e mit der Cramerschen Regel.`,
        en: `Ray e = (${o.join(', ')}), d = (${d.join(', ')}); triangle A = (${A.join(', ')}), B = (${B.join(', ')}), C = (${C.join(', ')}). Solve [d, A−B, A−C]·(t, β, γ) = A − e with Cramer's rule.`,
      },
      fields: [
        num('det', 'det', s.det, 1e-4, 0),
        num('t', 't', s.t ?? NaN, 0.005, 1),
        num('beta', 'β', s.beta ?? NaN, 0.005, 1),
        num('gamma', 'γ', s.gamma ?? NaN, 0.005, 1),
        {
          id: 'hit',
          label: { de: 'Trifft der Strahl das Dreieck?', en: 'Does the ray hit the triangle?' },
          kind: 'choice',
          options: [
            { de: 'nein', en: 'no' },
            { de: 'ja', en: 'yes' },
          ],
          expected: s.hit ? 1 : 0,
          step: 2,
        },
      ],
      layout: { kind: 'list' },
      solution: [
        { text: { de: `det[d, A−B, A−C] = ${n(s.det)}.`, en: `det[d, A−B, A−C] = ${n(s.det)}.` } },
        {
          text: {
            de: `t = ${n(s.detT)}/${n(s.det)} = ${n(s.t ?? NaN)}, β = ${n(s.detBeta)}/${n(s.det)} = ${n(s.beta ?? NaN)}, γ = ${n(s.detGamma)}/${n(s.det)} = ${n(s.gamma ?? NaN)}.`,
            en: `t = ${n(s.detT)}/${n(s.det)} = ${n(s.t ?? NaN)}, β = ${n(s.detBeta)}/${n(s.det)} = ${n(s.beta ?? NaN)}, γ = ${n(s.detGamma)}/${n(s.det)} = ${n(s.gamma ?? NaN)}.`,
          },
        },
        {
          text: {
            de: `Innentest: β ≥ 0 ${s.tests.betaNonNegative ? '✓' : '✗'}, γ ≥ 0 ${s.tests.gammaNonNegative ? '✓' : '✗'}, β + γ ≤ 1 ${s.tests.sumAtMostOne ? '✓' : '✗'}, t > 0 ${s.tests.tAfterTMin ? '✓' : '✗'} ⇒ ${s.hit ? 'Treffer' : 'kein Treffer'}.`,
            en: `Inside test: β ≥ 0 ${s.tests.betaNonNegative ? '✓' : '✗'}, γ ≥ 0 ${s.tests.gammaNonNegative ? '✓' : '✗'}, β + γ ≤ 1 ${s.tests.sumAtMostOne ? '✓' : '✗'}, t > 0 ${s.tests.tAfterTMin ? '✓' : '✗'} ⇒ ${s.hit ? 'hit' : 'no hit'}.`,
          },
        },
      ],
    };
  },
};

export const perspectiveEx: ExerciseType = {
  id: 'texture-perspective',
  chapter: 'textures',
  title: { de: 'Perspektivisch korrekte Interpolation', en: 'Perspective-correct interpolation' },
  generate(seed, level) {
    const r = rand(seed);
    // Level 1 is the lecture's worked example itself.
    const z: [number, number, number] = level === 1 ? [1, 2, 2] : [r.int(1, 4), r.int(1, 4), r.int(1, 4)];
    const uv: [number[], number[], number[]] =
      level === 1
        ? [
            [0, 0],
            [0, 1],
            [1, 0],
          ]
        : [
            [0, 0],
            [r.int(0, 1), 1],
            [1, r.int(0, 1)],
          ];
    const w: [number, number, number] = level === 3 ? [0.5, 0.25, 0.25] : [1 / 3, 1 / 3, 1 / 3];
    const s = perspectiveCorrectSteps(w, uv, z);
    const [u, v] = s.result;
    const names = ['A', 'B', 'C'];
    return {
      ...base(this, seed, level),
      question: {
        de: `Dreieck mit A (z = ${z[0]}, uv = (${uv[0].join(', ')})), B (z = ${z[1]}, uv = (${uv[1].join(', ')})), C (z = ${z[2]}, uv = (${uv[2].join(', ')})). Ein Pixel hat die baryzentrischen Gewichte (${w.map((x) => n(x, 3)).join(', ')}). Welche Texturkoordinaten (u, v) ergibt die perspektivisch korrekte Interpolation?`,
        en: `Triangle with A (z = ${z[0]}, uv = (${uv[0].join(', ')})), B (z = ${z[1]}, uv = (${uv[1].join(', ')})), C (z = ${z[2]}, uv = (${uv[2].join(', ')})). A pixel has barycentric weights (${w.map((x) => n(x, 3)).join(', ')}). Which texture coordinates (u, v) does perspective-correct interpolation give?`,
      },
      fields: [num('u', 'u', u ?? NaN, 0.005, 3, true), num('v', 'v', v ?? NaN, 0.005, 3, true)],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `1. Schritt: (u, v) zu (u, v, 1) erweitern und durch z teilen: ${names
              .map((nm, k) => `${nm}′ = (${(s.homogenised[k] ?? []).map((x) => n(x)).join(', ')})`)
              .join(', ')}.`,
            en: `Step 1: extend (u, v) to (u, v, 1) and divide by z: ${names
              .map((nm, k) => `${nm}′ = (${(s.homogenised[k] ?? []).map((x) => n(x)).join(', ')})`)
              .join(', ')}.`,
          },
        },
        {
          text: {
            de: `2. Schritt: die baryzentrischen Koordinaten sind gegeben, (α, β, γ) = (${w.map((x) => n(x)).join(', ')}).`,
            en: `Step 2: the barycentric coordinates are given, (α, β, γ) = (${w.map((x) => n(x)).join(', ')}).`,
          },
        },
        {
          text: {
            de: `3. Schritt: α A′ + β B′ + γ C′ = (${s.sum.map((x) => n(x)).join(', ')}) – interpoliert werden u/z, v/z und 1/z, nicht u und v selbst.`,
            en: `Step 3: α A′ + β B′ + γ C′ = (${s.sum.map((x) => n(x)).join(', ')}) – it is u/z, v/z and 1/z that are interpolated, not u and v.`,
          },
        },
        {
          text: {
            de: `4. Schritt: durch den letzten Eintrag (das interpolierte 1/z = ${n(s.sum[2] ?? NaN)}) teilen: (u, v) = (${n(u ?? NaN)}, ${n(v ?? NaN)}).`,
            en: `Step 4: divide by the last entry (the interpolated 1/z = ${n(s.sum[2] ?? NaN)}): (u, v) = (${n(u ?? NaN)}, ${n(v ?? NaN)}).`,
          },
        },
      ],
    };
  },
};
