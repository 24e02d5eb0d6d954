// Tone-mapping exercises: Reinhard's global value for a pixel and a key, exposure and display encoding for a pixel,
// and which operator made a curve given as a table, from the core functions the chapter's widgets use.
import { acesFilmic, dragoLog, exposureClamp, gammaEncode, reinhardGlobal, srgbEncode } from '../../core';
import { base, num } from '../fields';
import { n, rand } from '../random';
import type { Exercise, ExerciseType, Field, Level, SolutionStep } from '../types';

export const reinhardEx: ExerciseType = {
  id: 'tonemap-reinhard',
  chapter: 'tonemap',
  title: { de: 'Reinhards globaler Operator', en: 'Reinhard’s global operator' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const key = level === 1 ? 0.18 : r.pick([0.09, 0.18, 0.36, 0.5]);
    const avg = r.pick([0.05, 0.1, 0.2, 0.25, 0.5, 1, 2]);
    const L = level === 1 ? avg : r.pick([0.02, 0.1, 0.4, 1, 2.5, 5, 10, 40]);
    const Lm = (key * L) / avg;
    const fields: Field[] = [num('Lm', 'L_m', Lm, Math.max(0.002, 0.005 * Lm), 0)];
    const solution: SolutionStep[] = [
      {
        text: {
          de: `Skalieren mit dem Schlüssel: L_m = a · L / L̄ = ${key} · ${L} / ${avg} = ${n(Lm)}.`,
          en: `Scale by the key: L_m = a · L / L̄ = ${key} · ${L} / ${avg} = ${n(Lm)}.`,
        },
      },
    ];
    let white = 0;
    if (level === 3) {
      white = r.pick([1, 1.5, 2, 4]);
      const Ld = reinhardGlobal(L, key, avg, white);
      fields.push(num('Ld', 'L_d', Ld, 0.003, 1));
      solution.push({
        text: {
          de: `Erweiterte Form: L_d = L_m (1 + L_m / L_white²) / (1 + L_m) = ${n(Lm)} · (1 + ${n(Lm)} / ${white}²) / (1 + ${n(Lm)}) = ${n(Ld)}${Ld > 1 ? ' (über 1: der Bildschirm schneidet ab)' : ''}.`,
          en: `Extended form: L_d = L_m (1 + L_m / L_white²) / (1 + L_m) = ${n(Lm)} · (1 + ${n(Lm)} / ${white}²) / (1 + ${n(Lm)}) = ${n(Ld)}${Ld > 1 ? ' (above 1: the screen clips)' : ''}.`,
        },
      });
    } else {
      const Ld = reinhardGlobal(L, key, avg);
      fields.push(num('Ld', 'L_d', Ld, 0.003, 1));
      solution.push({
        text: {
          de: `L_d = L_m / (1 + L_m) = ${n(Lm)} / ${n(1 + Lm)} = ${n(Ld)}${level === 1 ? ' – bei L = L̄ also genau a / (1 + a)' : ''}.`,
          en: `L_d = L_m / (1 + L_m) = ${n(Lm)} / ${n(1 + Lm)} = ${n(Ld)}${level === 1 ? ' – at L = L̄ exactly a / (1 + a)' : ''}.`,
        },
      });
    }
    const w =
      level === 3 ? { de: ` und L_white = ${white}`, en: ` and L_white = ${white}` } : { de: '', en: '' };
    return {
      ...base(this, seed, level),
      question: {
        de: `Ein HDR-Bild hat die logarithmisch gemittelte Leuchtdichte L̄ = ${avg}. Berechne für ein Pixel mit L = ${L} beim Schlüssel a = ${key}${w.de} die skalierte Leuchtdichte L_m und die Anzeige-Leuchtdichte L_d nach Reinhard${level === 3 ? ' (erweiterte Form)' : ''}.`,
        en: `An HDR image has the log-average luminance L̄ = ${avg}. For a pixel with L = ${L}, key a = ${key}${w.en}, compute the scaled luminance L_m and Reinhard’s display luminance L_d${level === 3 ? ' (extended form)' : ''}.`,
      },
      fields,
      layout: { kind: 'list' },
      solution,
    };
  },
};

export const exposureEx: ExerciseType = {
  id: 'tonemap-exposure',
  chapter: 'tonemap',
  title: { de: 'Belichtung und Gamma für ein Pixel', en: 'Exposure and gamma for a pixel' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const ev = r.pick(level === 1 ? [0, 1, 2, -1] : [-3, -2, -1, 1, 2, 3]);
    const c = r.pick([0.002, 0.01, 0.03, 0.05, 0.1, 0.2, 0.3, 0.6]);
    const k = Math.pow(2, ev);
    const lin = exposureClamp(c, k);
    const srgb = level >= 2;
    const V = srgb ? srgbEncode(lin) : gammaEncode(lin, 2.2);
    const byte = Math.round(255 * V);
    const enc = srgb
      ? lin <= 0.0031308
        ? `12.92 · ${n(lin, 5)}`
        : `1.055 · ${n(lin, 5)}^(1/2.4) − 0.055`
      : `${n(lin, 5)}^(1/2.2)`;
    return {
      ...base(this, seed, level),
      question: {
        de: `Ein Kanal eines HDR-Pixels hat den linearen Wert ${c}. Er wird mit EV = ${ev} belichtet (k = 2^EV), bei 1 abgeschnitten und dann ${srgb ? 'mit der sRGB-Übertragungsfunktion' : 'mit Gamma 2,2 (x^(1/2,2))'} kodiert. Gib den linearen Wert nach der Belichtung, den kodierten Wert V und das Byte round(255 V) an.`,
        en: `One channel of an HDR pixel has the linear value ${c}. It is exposed with EV = ${ev} (k = 2^EV), clipped at 1 and then encoded ${srgb ? 'with the sRGB transfer function' : 'with gamma 2.2 (x^(1/2.2))'}. Give the linear value after exposure, the encoded value V and the byte round(255 V).`,
      },
      fields: [
        num('lin', 'min(1, k·c)', lin, Math.max(0.0005, 0.002 * lin), 0),
        num('V', 'V', V, 0.003, 1),
        num('byte', 'Byte', byte, 1, 2),
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `k = 2^${ev} = ${n(k)}; k · c = ${n(k * c, 5)}${k * c > 1 ? ', abgeschnitten auf 1' : ''}.`,
            en: `k = 2^${ev} = ${n(k)}; k · c = ${n(k * c, 5)}${k * c > 1 ? ', clipped to 1' : ''}.`,
          },
        },
        {
          text: {
            de: `V = ${enc} = ${n(V)}${srgb ? (lin <= 0.0031308 ? ' (linearer Teil unter 0,0031308)' : ' (Potenzteil über 0,0031308)') : ''}.`,
            en: `V = ${enc} = ${n(V)}${srgb ? (lin <= 0.0031308 ? ' (the linear part below 0.0031308)' : ' (the power part above 0.0031308)') : ''}.`,
          },
        },
        {
          text: {
            de: `Byte = round(255 · ${n(V)}) = ${byte}.`,
            en: `Byte = round(255 · ${n(V)}) = ${byte}.`,
          },
        },
      ],
    };
  },
};

const CURVES = ['clamp', 'reinhard', 'drago', 'aces'] as const;

export const whichCurveEx: ExerciseType = {
  id: 'tonemap-which-curve',
  chapter: 'tonemap',
  title: { de: 'Welcher Operator war es?', en: 'Which operator was it?' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const pick = r.int(0, CURVES.length - 1);
    const op = CURVES[pick] ?? 'clamp';
    const Ls = level === 1 ? [0.25, 1, 4, 16] : [0.1, 0.5, 1, 2, 8, 50];
    // Parameters that the question states: k = 1, a = 0.18 with L̄ = 0.18 (so L_m = L), Drago with L_max = 100.
    const f = (L: number): number =>
      op === 'clamp'
        ? exposureClamp(L, 1)
        : op === 'reinhard'
          ? reinhardGlobal(L, 0.18, 0.18)
          : op === 'drago'
            ? dragoLog(L, 100, 0.85)
            : acesFilmic(L);
    const table = Ls.map((L) => `${L} → ${n(f(L), 3)}`).join(', ');
    const names = [
      { de: 'Belichtung und Abschneiden (k = 1)', en: 'Exposure and clamp (k = 1)' },
      { de: 'Reinhard global (L_m = L)', en: 'Reinhard global (L_m = L)' },
      { de: 'Drago (L_max = 100, b = 0,85)', en: 'Drago (L_max = 100, b = 0.85)' },
      { de: 'ACES-Filmkurve', en: 'ACES filmic curve' },
    ];
    const signature = {
      clamp: {
        de: 'linear bis 1 (0,25 → 0,25), ab L = 1 konstant 1: abgeschnitten.',
        en: 'linear up to 1 (0.25 → 0.25), constant 1 from L = 1 on: clipped.',
      },
      reinhard: {
        de: 'L = 1 gibt genau ½, und die Werte nähern sich 1, ohne sie zu erreichen: L/(1 + L).',
        en: 'L = 1 gives exactly ½, and the values approach 1 without reaching it: L/(1 + L).',
      },
      drago: {
        de: 'logarithmisch: schon kleine L geben große Werte, der Anstieg flacht langsam ab und erst L_max = 100 gibt 1.',
        en: 'logarithmic: even small L give large values, the rise flattens slowly and only L_max = 100 gives 1.',
      },
      aces: {
        de: 'S-förmig: unten flacher als linear (Schultern und Fuß), L = 1 gibt 0,804 (= 2,54/3,16), ab etwa L = 10 wird 1 erreicht.',
        en: 'S-shaped: flatter than linear at the bottom (toe and shoulder), L = 1 gives 0.804 (= 2.54/3.16), 1 is reached from about L = 10.',
      },
    }[op];
    return {
      ...base(this, seed, level),
      question: {
        de: `Eine Tonkurve (Welt-Leuchtdichte L → Anzeigewert L_d, linear, vor der Kodierung) hat die Werte ${table}. Welcher Operator war es?`,
        en: `A tone curve (world luminance L → display value L_d, linear, before encoding) has the values ${table}. Which operator was it?`,
      },
      fields: [
        {
          id: 'op',
          label: { de: 'Operator', en: 'Operator' },
          kind: 'choice',
          options: names,
          expected: pick,
          step: 0,
        },
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `${names[pick]?.de ?? ''}: ${signature.de}`,
            en: `${names[pick]?.en ?? ''}: ${signature.en}`,
          },
        },
      ],
    };
  },
};
