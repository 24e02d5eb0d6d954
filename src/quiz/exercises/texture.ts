// Exercises on texture sampling: the nearest texel, bilinear weights and value, one box-filtered mip texel, and
// the mip level λ of a pixel footprint, each computed by the core's texture functions the widgets use.
import {
  bilinearWeights,
  buildMipChain,
  createTexture,
  mipLevel,
  sampleBilinear,
  texel,
  wrapIndex,
  type Wrap,
} from '../../core';
import { base, num } from '../fields';
import { n, rand } from '../random';
import type { Bi, ExerciseType, Field } from '../types';

const WRAP_NAME: Record<Wrap, Bi> = {
  clamp: { de: 'Clamp (Randtexel)', en: 'clamp (edge texel)' },
  repeat: { de: 'Repeat (kacheln)', en: 'repeat (tile)' },
  mirror: { de: 'Mirror (gespiegelt kacheln)', en: 'mirror (tile mirrored)' },
};

export const nearestTexelEx: ExerciseType = {
  id: 'texture-nearest',
  chapter: 'textures',
  title: { de: 'Nächster Nachbar: welches Texel?', en: 'Nearest neighbour: which texel?' },
  generate(seed, level) {
    const r = rand(seed);
    const W = r.pick([4, 8, 16]);
    const H = r.pick([4, 8]);
    // Level 3 reads outside [0, 1], where the wrap mode decides.
    const wrap: Wrap = level === 3 ? r.pick(['clamp', 'repeat', 'mirror'] as const) : 'clamp';
    const lo = level === 3 ? -1 : 0;
    const hi = level === 3 ? 2 : 1;
    const u = r.dec(lo, hi, 2);
    const v = r.dec(lo, hi, 2);
    const i = Math.floor(u * W);
    const j = Math.floor(v * H);
    const ri = wrapIndex(i, W, wrap);
    const rj = wrapIndex(j, H, wrap);
    const wrapText = level === 3 ? WRAP_NAME[wrap] : null;
    return {
      ...base(this, seed, level),
      question: {
        de: `Eine ${W}×${H}-Textur (Texel (i, j) bedeckt [i/W, (i+1)/W] × [j/H, (j+1)/H])${wrapText === null ? '' : `, Randbehandlung ${wrapText.de}`}. Welches Texel (i, j) liefert der nächste Nachbar bei (u, v) = (${n(u)}, ${n(v)})?`,
        en: `A ${W}×${H} texture (texel (i, j) covers [i/W, (i+1)/W] × [j/H, (j+1)/H])${wrapText === null ? '' : `, wrap mode ${wrapText.en}`}. Which texel (i, j) does nearest-neighbour sampling read at (u, v) = (${n(u)}, ${n(v)})?`,
      },
      fields: [num('i', 'i', ri, 0, 1), num('j', 'j', rj, 0, 1)],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `u·W = ${n(u * W)}, v·H = ${n(v * H)}: abrunden gibt (${i}, ${j}).`,
            en: `u·W = ${n(u * W)}, v·H = ${n(v * H)}: rounding down gives (${i}, ${j}).`,
          },
          tex: `(\\lfloor u W \\rfloor, \\lfloor v H \\rfloor) = (${i}, ${j})`,
        },
        {
          text:
            wrapText === null
              ? { de: `Das Texel ist (${ri}, ${rj}).`, en: `The texel is (${ri}, ${rj}).` }
              : {
                  de: `Randbehandlung ${wrapText.de}: (${i}, ${j}) → (${ri}, ${rj}).`,
                  en: `Wrap mode ${wrapText.en}: (${i}, ${j}) → (${ri}, ${rj}).`,
                },
        },
      ],
    };
  },
};

export const bilinearEx: ExerciseType = {
  id: 'texture-bilinear',
  chapter: 'textures',
  title: {
    de: 'Bilineare Interpolation: Gewichte und Wert',
    en: 'Bilinear interpolation: weights and value',
  },
  generate(seed, level) {
    const r = rand(seed);
    const W = 4;
    const H = 4;
    // Grey values 0…1 in tenths: one can add them by hand.
    const data = Array.from({ length: W * H }, () => r.int(0, 10) / 10);
    const tex = createTexture(W, H, 1, data);
    // Level 1: the lecture's example, halfway between four texel centres (every weight ¼); then quarters
    // of a texel, then any hundredth.
    const k = r.int(1, 3);
    const l = r.int(1, 3);
    const quarter = (): number => r.pick([0.25, 0.5, 0.75]);
    const u = level === 1 ? k / W : level === 2 ? (k + quarter()) / W : r.dec(0.15, 0.85, 2);
    const v = level === 1 ? l / H : level === 2 ? (l + quarter()) / H : r.dec(0.15, 0.85, 2);
    const bw = bilinearWeights(W, H, u, v);
    const value = sampleBilinear(tex, u, v)[0] ?? NaN;
    const taps = bw.taps.map((t) => ({ ...t, t: texel(tex, t.i, t.j)[0] ?? NaN }));
    const rows: string[] = [];
    for (let j = H - 1; j >= 0; j--) {
      rows.push(`j = ${j}: ${Array.from({ length: W }, (_, i) => n(texel(tex, i, j)[0] ?? NaN)).join(', ')}`);
    }
    const fields: Field[] = [
      num('fx', 'f_x', bw.fx, 0.005, 0),
      num('fy', 'f_y', bw.fy, 0.005, 0),
      num('w00', 'w₀₀', taps[0]?.weight ?? NaN, 0.005, 1),
      num('w10', 'w₁₀', taps[1]?.weight ?? NaN, 0.005, 1),
      num('w01', 'w₀₁', taps[2]?.weight ?? NaN, 0.005, 1),
      num('w11', 'w₁₁', taps[3]?.weight ?? NaN, 0.005, 1),
      num('c', 'c', value, 0.005, 2),
    ];
    return {
      ...base(this, seed, level),
      question: {
        de: `Eine 4×4-Textur mit Grauwerten (Zeilen j, in jeder Zeile die Spalten i = 0 … 3): ${rows.join('; ')}. Texel (i, j) hat seinen Mittelpunkt bei ((i + ½)/4, (j + ½)/4). Bestimme bei (u, v) = (${n(u)}, ${n(v)}) die Anteile f_x, f_y, die vier Gewichte (w₀₀ für (i₀, j₀), w₁₀ für (i₀+1, j₀), …) und den bilinearen Wert c.`,
        en: `A 4×4 texture of grey values (rows j, each listing columns i = 0 … 3): ${rows.join('; ')}. Texel (i, j) has its centre at ((i + ½)/4, (j + ½)/4). At (u, v) = (${n(u)}, ${n(v)}) find the fractions f_x, f_y, the four weights (w₀₀ for (i₀, j₀), w₁₀ for (i₀+1, j₀), …) and the bilinear value c.`,
      },
      fields,
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `x = u·W − ½ = ${n(u * W - 0.5)}, y = v·H − ½ = ${n(v * H - 0.5)}: i₀ = ${bw.i0}, j₀ = ${bw.j0}, f_x = ${n(bw.fx)}, f_y = ${n(bw.fy)}.`,
            en: `x = u·W − ½ = ${n(u * W - 0.5)}, y = v·H − ½ = ${n(v * H - 0.5)}: i₀ = ${bw.i0}, j₀ = ${bw.j0}, f_x = ${n(bw.fx)}, f_y = ${n(bw.fy)}.`,
          },
        },
        {
          text: {
            de: `Gewichte (1−f_x)(1−f_y), f_x(1−f_y), (1−f_x)f_y, f_x f_y = ${taps.map((t) => n(t.weight)).join(', ')}${level === 1 ? ' – alle ¼, wie im Beispiel der Vorlesung' : ''}.`,
            en: `Weights (1−f_x)(1−f_y), f_x(1−f_y), (1−f_x)f_y, f_x f_y = ${taps.map((t) => n(t.weight)).join(', ')}${level === 1 ? " – all ¼, as in the lecture's example" : ''}.`,
          },
        },
        {
          text: {
            de: `c = ${taps.map((t) => `${n(t.weight)}·${n(t.t)}`).join(' + ')} = ${n(value)}.`,
            en: `c = ${taps.map((t) => `${n(t.weight)}·${n(t.t)}`).join(' + ')} = ${n(value)}.`,
          },
        },
      ],
    };
  },
};

export const boxFilterEx: ExerciseType = {
  id: 'texture-boxfilter',
  chapter: 'textures',
  title: { de: 'Mip-Map: ein Texel per Box-Filter', en: 'Mip-map: one texel by the box filter' },
  generate(seed, level) {
    const r = rand(seed);
    const W = 4;
    const channels = level === 1 ? 1 : 3;
    const data = Array.from({ length: W * W * channels }, () => r.int(0, 255));
    const tex = createTexture(W, W, channels, data);
    const chain = buildMipChain(tex);
    const i = r.int(0, 1);
    const j = r.int(0, 1);
    const got = texel(chain[1] ?? tex, i, j);
    const src = [
      [2 * i, 2 * j],
      [2 * i + 1, 2 * j],
      [2 * i, 2 * j + 1],
      [2 * i + 1, 2 * j + 1],
    ].map(([a = 0, b = 0]) => texel(tex, a, b));
    const cell = (t: number[]): string =>
      channels === 1 ? n(t[0] ?? NaN) : `(${t.map((x) => n(x)).join(', ')})`;
    const rows: string[] = [];
    for (let y = W - 1; y >= 0; y--)
      rows.push(`j = ${y}: ${Array.from({ length: W }, (_, x) => cell(texel(tex, x, y))).join(', ')}`);
    const names = channels === 1 ? ['p'] : ['r', 'g', 'b'];
    return {
      ...base(this, seed, level),
      question: {
        de: `Eine 4×4-Textur (${channels === 1 ? 'Grauwerte' : 'RGB'}, Zeilen j, Spalten i = 0 … 3): ${rows.join('; ')}. Welchen Wert hat Texel (${i}, ${j}) der 2×2-Stufe 1 nach dem Box-Filter?`,
        en: `A 4×4 texture (${channels === 1 ? 'grey values' : 'RGB'}, rows j, columns i = 0 … 3): ${rows.join('; ')}. Which value does texel (${i}, ${j}) of the 2×2 level 1 get from the box filter?`,
      },
      fields: names.map((nm, k) => num(nm, nm, got[k] ?? NaN, 0.01, 1)),
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `Texel (${i}, ${j}) von Stufe 1 deckt die Texel (${2 * i}, ${2 * j}), (${2 * i + 1}, ${2 * j}), (${2 * i}, ${2 * j + 1}), (${2 * i + 1}, ${2 * j + 1}) von Stufe 0: ${src.map(cell).join(', ')}.`,
            en: `Texel (${i}, ${j}) of level 1 covers texels (${2 * i}, ${2 * j}), (${2 * i + 1}, ${2 * j}), (${2 * i}, ${2 * j + 1}), (${2 * i + 1}, ${2 * j + 1}) of level 0: ${src.map(cell).join(', ')}.`,
          },
        },
        {
          text: {
            de: `p₀ = ¼ · Σ p_i = ${cell(got)}.`,
            en: `p₀ = ¼ · Σ p_i = ${cell(got)}.`,
          },
        },
      ],
    };
  },
};

export const mipLevelEx: ExerciseType = {
  id: 'texture-miplevel',
  chapter: 'textures',
  title: { de: 'Mip-Stufe eines Pixel-Footprints', en: 'The mip level of a pixel footprint' },
  generate(seed, level) {
    const r = rand(seed);
    const size = r.pick([64, 128, 256, 512]);
    // Level 1: an axis-aligned footprint of a power of two; then any footprint.
    const texels = level === 1 ? 2 ** r.int(0, 4) : r.dec(1.2, 20, 1);
    const ratio = level === 3 ? r.dec(0.2, 0.9, 2) : 1;
    // A footprint of `texels` texels along x and `texels · ratio` along y, turned by a right angle at level 3.
    const dudx = texels / size;
    const dvdx = 0;
    const dudy = 0;
    const dvdy = (texels * ratio) / size;
    const [a, b, c, d] = level === 3 ? [dvdx, dudx, dvdy, dudy] : [dudx, dvdx, dudy, dvdy];
    const lambda = mipLevel(a, b, c, d, size, size);
    const rho = 2 ** lambda;
    const l0 = Math.floor(lambda);
    return {
      ...base(this, seed, level),
      question: {
        de: `Eine ${size}×${size}-Textur. Über ein Pixel ändern sich die Texturkoordinaten um ∂u/∂x = ${n(a, 6)}, ∂v/∂x = ${n(b, 6)}, ∂u/∂y = ${n(c, 6)}, ∂v/∂y = ${n(d, 6)}. Wie groß ist ρ (die längere Seite des Footprints in Texeln), λ = log₂ ρ, und welche Stufe L₀ = ⌊λ⌋ liest die trilineare Filterung zuerst?`,
        en: `A ${size}×${size} texture. Across one pixel the texture coordinates change by ∂u/∂x = ${n(a, 6)}, ∂v/∂x = ${n(b, 6)}, ∂u/∂y = ${n(c, 6)}, ∂v/∂y = ${n(d, 6)}. What is ρ (the longer side of the footprint in texels), λ = log₂ ρ, and which level L₀ = ⌊λ⌋ does trilinear filtering read first?`,
      },
      fields: [num('rho', 'ρ', rho, 0.05, 0), num('lambda', 'λ', lambda, 0.01, 1), num('l0', 'L₀', l0, 0, 2)],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `In Texeln: |(∂u/∂x·W, ∂v/∂x·H)| = ${n(Math.hypot(a * size, b * size))}, |(∂u/∂y·W, ∂v/∂y·H)| = ${n(Math.hypot(c * size, d * size))}; ρ ist das größere, ${n(rho)}.`,
            en: `In texels: |(∂u/∂x·W, ∂v/∂x·H)| = ${n(Math.hypot(a * size, b * size))}, |(∂u/∂y·W, ∂v/∂y·H)| = ${n(Math.hypot(c * size, d * size))}; ρ is the larger, ${n(rho)}.`,
          },
        },
        { text: { de: `λ = log₂ ${n(rho)} = ${n(lambda)}.`, en: `λ = log₂ ${n(rho)} = ${n(lambda)}.` } },
        {
          text: {
            de: `L₀ = ⌊λ⌋ = ${l0}, dann Stufe ${l0 + 1} mit dem Anteil ${n(lambda - l0)}.`,
            en: `L₀ = ⌊λ⌋ = ${l0}, then level ${l0 + 1} with the fraction ${n(lambda - l0)}.`,
          },
        },
      ],
    };
  },
};
