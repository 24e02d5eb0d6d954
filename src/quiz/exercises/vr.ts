// Virtual reality self-study: the screen parallax for given distances, the angular error of a head turn after a
// latency (with and without prediction), and which glasses show both images at once; from the chapter's core.
import { angularLag, motionToPhoton, screenParallax } from '../../core';
import { base, num } from '../fields';
import { n, rand } from '../random';
import type { Exercise, ExerciseType, Level } from '../types';

export const screenParallaxEx: ExerciseType = {
  id: 'vr-parallax',
  chapter: 'vr',
  title: { de: 'Bildschirmparallaxe', en: 'Screen parallax' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const ipd = r.int(58, 70);
    const ds = r.pick([0.6, 1, 1.5, 2, 2.5, 3]);
    // Level 1 behind the screen, level 2 in front, level 3 either and the vergence check too.
    const dobj =
      level === 1
        ? Number((ds * r.pick([1.5, 2, 3, 4])).toFixed(2))
        : Number((ds * r.pick([0.25, 0.5, 0.75])).toFixed(2));
    const p = screenParallax(ipd, ds, dobj);
    const fields = [num('p', 'p (mm)', p, 0.05, 1)];
    return {
      ...base(this, seed, level),
      question: {
        de: `Augenabstand IPD = ${ipd} mm, Bildschirm in D_Bildschirm = ${n(ds)} m, Objekt in D_Objekt = ${n(dobj)} m. Wie groß ist die Bildschirmparallaxe p in mm (Vorzeichen: positiv hinter dem Bildschirm)?`,
        en: `Interocular distance IPD = ${ipd} mm, screen at D_screen = ${n(ds)} m, object at D_object = ${n(dobj)} m. What is the screen parallax p in mm (sign: positive behind the screen)?`,
      },
      givensTex: `\\mathrm{IPD} = ${ipd}\\,\\text{mm},\\ D_s = ${n(ds)}\\,\\text{m},\\ D_o = ${n(dobj)}\\,\\text{m}`,
      fields,
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: 'Die Sehstrahlen beider Augen zum Objekt treffen den Bildschirm im Abstand p voneinander (ähnliche Dreiecke).',
            en: "The two eyes' lines of sight to the object meet the screen p apart (similar triangles).",
          },
          tex: 'p = \\mathrm{IPD}\\,(1 - D_s / D_o)',
        },
        {
          text: {
            de: `p = ${ipd} · (1 − ${n(ds)}/${n(dobj)}) = ${n(p, 2)} mm: ${p > 0 ? 'positiv, das Objekt erscheint hinter dem Bildschirm' : p < 0 ? 'negativ (gekreuzt), das Objekt erscheint vor dem Bildschirm' : 'null, auf dem Bildschirm'}.`,
            en: `p = ${ipd} · (1 − ${n(ds)}/${n(dobj)}) = ${n(p, 2)} mm: ${p > 0 ? 'positive, the object appears behind the screen' : p < 0 ? 'negative (crossed), the object appears in front of the screen' : 'zero, on the screen'}.`,
          },
        },
      ],
    };
  },
};

export const latencyErrorEx: ExerciseType = {
  id: 'vr-latency',
  chapter: 'vr',
  title: { de: 'Latenz und Winkelfehler', en: 'Latency and angular error' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const track = r.int(1, 10);
    const rend = r.int(8, 25);
    const disp = r.int(5, 20);
    const omega = r.pick([60, 90, 120, 150, 200, 300]);
    const total = motionToPhoton(track, rend, disp);
    const lag = angularLag(omega, total / 1000);
    const fields = [num('L', 't_m2p (ms)', total, 0, 0), num('e', 'Δθ (°)', lag, 0.01, 1)];
    if (level === 3) fields.push(num('e2', 'Δθ mit/with ω (°)', 0, 0.001, 2));
    return {
      ...base(this, seed, level),
      question: {
        de: `Tracking ${track} ms, Rendering ${rend} ms, Display ${disp} ms. Der Kopf dreht sich gleichmäßig mit ω = ${omega} °/s. Wie groß ist die Motion-to-Photon-Latenz und um wie viel Grad hängt das Bild hinterher?${level === 3 ? ' Und wie groß ist der Fehler, wenn mit ω vorhergesagt wird?' : ''}`,
        en: `Tracking ${track} ms, rendering ${rend} ms, display ${disp} ms. The head turns steadily at ω = ${omega} °/s. What is the motion-to-photon latency, and by how many degrees does the image lag?${level === 3 ? ' And what is the error when predicting with ω?' : ''}`,
      },
      fields,
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `Die Latenz ist die Summe: ${track} + ${rend} + ${disp} = ${total} ms.`,
            en: `The latency is the sum: ${track} + ${rend} + ${disp} = ${total} ms.`,
          },
          tex: 't_{\\text{m2p}} = t_{\\text{Tracking}} + t_{\\text{Rendering}} + t_{\\text{Display}}',
        },
        {
          text: {
            de: `In dieser Zeit dreht sich der Kopf um ω · t = ${omega} °/s · ${n(total / 1000)} s = ${n(lag, 3)}°.`,
            en: `In that time the head turns by ω · t = ${omega} °/s · ${n(total / 1000)} s = ${n(lag, 3)}°.`,
          },
          tex: '\\Delta\\theta = \\omega \\cdot t_{\\text{m2p}}',
        },
        {
          text: {
            de: 'Mit Vorhersage θ̂ = θ + ω·t ist der Fehler bei konstantem ω null: die Vorhersage ist dann exakt.',
            en: 'Predicting θ̂ = θ + ω·t, the error is zero for constant ω: the prediction is exact then.',
          },
        },
      ],
    };
  },
};

const GLASSES = [
  { de: 'Polarisationsbrille', en: 'Polarised glasses' },
  { de: 'Shutter-Brille', en: 'Shutter glasses' },
  { de: 'Rot-Cyan-Brille (Anaglyph)', en: 'Red–cyan glasses (anaglyph)' },
];

export const glassesEx: ExerciseType = {
  id: 'vr-glasses',
  chapter: 'vr',
  title: {
    de: 'Welche Brille zeigt beide Bilder gleichzeitig?',
    en: 'Which glasses show both images at once?',
  },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const hz = r.pick([50, 60, 72, 90, 120]);
    // Level 1 asks which one alternates; 2 and 3 ask about the display rate of shutter glasses.
    const fields =
      level === 1
        ? [
            {
              id: 'alt',
              label: { de: 'Abwechselnd statt gleichzeitig', en: 'Alternating instead of at once' },
              kind: 'choice' as const,
              options: GLASSES,
              expected: 1,
              step: 0,
            },
          ]
        : [
            {
              id: 'alt',
              label: { de: 'Abwechselnd statt gleichzeitig', en: 'Alternating instead of at once' },
              kind: 'choice' as const,
              options: GLASSES,
              expected: 1,
              step: 0,
            },
            num('hz', 'Hz', 2 * hz, 0, 1),
          ];
    return {
      ...base(this, seed, level),
      question: {
        de: `Zwei der Brillen zeigen beiden Augen ihre Bilder gleichzeitig, eine abwechselnd. Welche zeigt sie abwechselnd?${level > 1 ? ` Mit welcher Bildrate muss die Anzeige dann laufen, damit jedes Auge ${hz} Bilder pro Sekunde sieht?` : ''}`,
        en: `Two of these glasses show both eyes their images at once, one alternately. Which one alternates?${level > 1 ? ` At what frame rate must the display run then for each eye to see ${hz} images per second?` : ''}`,
      },
      fields,
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: 'Polarisation: beide Bilder gleichzeitig, verschieden polarisiert. Rot-Cyan: beide gleichzeitig, nach Farbe getrennt. Shutter: ein Bild nach dem anderen, das andere Glas wird dunkel.',
            en: 'Polarisation: both images at once, polarised differently. Red–cyan: both at once, separated by colour. Shutter: one image after the other, the other glass goes dark.',
          },
        },
        {
          text: {
            de: `Shutter braucht die doppelte Bildrate: 2 · ${hz} = ${2 * hz} Hz.`,
            en: `Shutter needs double the frame rate: 2 · ${hz} = ${2 * hz} Hz.`,
          },
        },
      ],
    };
  },
};
