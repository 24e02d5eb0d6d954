// More exam-style exercises: fill in the edge table, which order of two operations, where a point lands in NDC.
import {
  applyMat3ToPoint,
  clipToNdc,
  compose2,
  degToRad,
  perspective,
  rotate2,
  scale2,
  scanlineEdgeTable,
  transformPoint4,
  translate2,
} from '../../core';
import { n, rand } from '../random';
import { base, num, vertexLetter } from '../fields';
import type { Exercise, ExerciseType, Field, Level } from '../types';

export const scanlineEt: ExerciseType = {
  id: 'scanline-et',
  chapter: 'raster',
  title: { de: 'Scanline: die Kantentabelle', en: 'Scanline: the edge table' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const count = level + 2;
    // Vertices around a circle with jitter: a simple polygon, some edges possibly horizontal.
    const poly: Array<[number, number]> = [];
    for (let i = 0; i < count; i++) {
      const a = (2 * Math.PI * i) / count + r.dec(-0.3, 0.3, 2);
      poly.push([Math.round(5 + 4 * Math.cos(a)), Math.round(5 + 4 * Math.sin(a))]);
    }
    const et = scanlineEdgeTable(poly);
    const fields: Field[] = [];
    const rows: string[][] = [];
    et.edges.forEach((e, i) => {
      fields.push(num(`yl${i}`, `${e.name}: y_lower`, e.y_lower, 0, i));
      fields.push(num(`xl${i}`, `${e.name}: x_lower`, e.x_lower, 0.01, i));
      fields.push(num(`yu${i}`, `${e.name}: y_upper`, e.y_upper, 0, i));
      fields.push({ ...num(`m${i}`, `${e.name}: 1/m`, e.invM, 0.01, i), fraction: true } as Field);
      rows.push([`yl${i}`, `xl${i}`, `yu${i}`, `m${i}`]);
    });
    const vs = poly.map(([x, y], i) => `${vertexLetter(i)} = (${x}, ${y})`).join(', ');
    return {
      ...base(this, seed, level),
      question: {
        de: `Polygon ${vs} (Kanten AB, BC, …, zurück zu A). Fülle die Kantentabelle aus, sortiert nach y_lower (dann x_lower); waagerechte Kanten entfallen. Reihenfolge der Zeilen: ${et.edges.map((e) => e.name).join(', ')}.`,
        en: `Polygon ${vs} (edges AB, BC, …, back to A). Fill in the edge table, sorted by y_lower (then x_lower); horizontal edges are left out. Row order: ${et.edges.map((e) => e.name).join(', ')}.`,
      },
      fields,
      layout: {
        kind: 'table',
        columns: [
          { de: 'y_lower', en: 'y_lower' },
          { de: 'x_lower', en: 'x_lower' },
          { de: 'y_upper', en: 'y_upper' },
          { de: '1/m', en: '1/m' },
        ],
        rows,
        rowLabels: et.edges.map((e) => e.name),
        rowHead: { de: 'Kante', en: 'Edge' },
      },
      solution: et.edges.map((e) => ({
        text: {
          de: `${e.name}: unteres Ende (${n(e.x_lower)}, ${e.y_lower}), oberes y = ${e.y_upper}, 1/m = Δx/Δy = ${n(e.invM)}.`,
          en: `${e.name}: lower end (${n(e.x_lower)}, ${e.y_lower}), upper y = ${e.y_upper}, 1/m = Δx/Δy = ${n(e.invM)}.`,
        },
      })),
    };
  },
};

export const transformOrder: ExerciseType = {
  id: 'transform-order',
  chapter: 'transform',
  title: { de: 'Transformationen: welche Reihenfolge?', en: 'Transformations: which order?' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const tx = r.pick([2, 3, -2]);
    const ty = r.pick([0, 1, -1]);
    const deg = r.pick([90, -90, 180]);
    const s = r.pick([2, 3]);
    const T = translate2(tx, ty);
    const other =
      level === 1 ? rotate2(degToRad(deg)) : r.int(0, 1) === 0 ? rotate2(degToRad(deg)) : scale2(s, s);
    const otherName = other[0] === s && other[4] === s ? `S(${s})` : `R(${deg}°)`;
    const p: [number, number] = [r.int(1, 2), r.int(0, 2)];
    const trFirst = compose2(other, T); // T acts first
    const otherFirst = compose2(T, other); // the other acts first
    const pick = r.int(0, 1);
    const M = pick === 0 ? trFirst : otherFirst;
    const q = applyMat3ToPoint(M, p);
    const a = applyMat3ToPoint(trFirst, p);
    const b = applyMat3ToPoint(otherFirst, p);
    return {
      ...base(this, seed, level),
      question: {
        de: `Der Punkt (${p[0]}, ${p[1]}) landet nach zwei Operationen bei (${n(q[0] ?? 0)}, ${n(q[1] ?? 0)}). Welches Produkt war es (Spaltenvektoren, der rechte Faktor wirkt zuerst)? T = T(${tx}, ${ty}).`,
        en: `The point (${p[0]}, ${p[1]}) lands at (${n(q[0] ?? 0)}, ${n(q[1] ?? 0)}) after two operations. Which product was it (column vectors, the right factor acts first)? T = T(${tx}, ${ty}).`,
      },
      fields: [
        {
          id: 'order',
          label: { de: 'Produkt', en: 'Product' },
          kind: 'choice',
          options: [
            { de: `${otherName} · T (erst verschieben)`, en: `${otherName} · T (translate first)` },
            { de: `T · ${otherName} (zuletzt verschieben)`, en: `T · ${otherName} (translate last)` },
          ],
          expected: pick,
          step: 0,
        },
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `${otherName} · T bildet (${p.join(', ')}) auf (${n(a[0] ?? 0)}, ${n(a[1] ?? 0)}) ab, T · ${otherName} auf (${n(b[0] ?? 0)}, ${n(b[1] ?? 0)}). Die Reihenfolge zählt: Matrixprodukte sind nicht kommutativ.`,
            en: `${otherName} · T maps (${p.join(', ')}) to (${n(a[0] ?? 0)}, ${n(a[1] ?? 0)}), T · ${otherName} to (${n(b[0] ?? 0)}, ${n(b[1] ?? 0)}). Order matters: matrix products do not commute.`,
          },
        },
      ],
    };
  },
};

export const viewingNdc: ExerciseType = {
  id: 'viewing-ndc',
  chapter: 'viewing',
  title: {
    de: 'Projektion: wohin fällt ein Punkt in NDC?',
    en: 'Projection: where does a point land in NDC?',
  },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const fov = r.pick([60, 90]);
    const aspect = level === 1 ? 1 : r.pick([1, 2, 1.5]);
    const near = r.pick([1, 2]);
    const far = r.pick([10, 20, 100]);
    const z = -r.int(near + 1, Math.min(far - 1, 9));
    const x = r.int(-3, 3);
    const y = r.int(-3, 3);
    const P = perspective(degToRad(fov), aspect, near, far);
    const clip = transformPoint4(P, [x, y, z]);
    const ndc = clipToNdc(clip);
    return {
      ...base(this, seed, level),
      question: {
        de: `Perspektivische Projektion (OpenGL, Kamera blickt entlang −z) mit fovy = ${fov}°, aspect = ${aspect}, n = ${near}, f = ${far}. Wohin fällt der Kamerapunkt (${x}, ${y}, ${z})? Gib w_clip und die NDC-Koordinaten an.`,
        en: `Perspective projection (OpenGL, camera looking down −z) with fovy = ${fov}°, aspect = ${aspect}, n = ${near}, f = ${far}. Where does the camera-space point (${x}, ${y}, ${z}) land? Give w_clip and the NDC coordinates.`,
      },
      fields: [
        num('w', 'w_clip', clip[3] ?? 0, 0.005, 0),
        num('x', 'x_ndc', ndc[0] ?? 0, 0.005, 1),
        num('y', 'y_ndc', ndc[1] ?? 0, 0.005, 1),
        num('z', 'z_ndc', ndc[2] ?? 0, 0.005, 1),
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `Clip = P·(x, y, z, 1) = (${Array.from(clip, (v) => n(v)).join(', ')}); w_clip = −z = ${n(clip[3] ?? 0)}.`,
            en: `Clip = P·(x, y, z, 1) = (${Array.from(clip, (v) => n(v)).join(', ')}); w_clip = −z = ${n(clip[3] ?? 0)}.`,
          },
        },
        {
          text: {
            de: `NDC = Clip / w = (${Array.from(ndc, (v) => n(v)).join(', ')}).`,
            en: `NDC = clip / w = (${Array.from(ndc, (v) => n(v)).join(', ')}).`,
          },
        },
      ],
    };
  },
};

export const whichShading: ExerciseType = {
  id: 'shading-which',
  chapter: 'shading',
  title: { de: 'Schattierung: welches Verfahren?', en: 'Shading: which method?' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const modes = ['flat', 'gouraud', 'phong'] as const;
    const mode = r.pick(modes);
    // Coarser meshes and sharper highlights make the difference stark; level 3 uses finer meshes.
    const detail = level === 1 ? r.int(5, 7) : level === 2 ? r.int(7, 10) : r.int(10, 14);
    const mesh = level === 3 && r.int(0, 1) === 1 ? 'torus' : 'sphere';
    const names = [
      { de: 'Flat Shading', en: 'flat shading' },
      { de: 'Gouraud Shading', en: 'Gouraud shading' },
      { de: 'Phong Shading', en: 'Phong shading' },
    ];
    const why = {
      flat: {
        de: 'Jede Fläche hat genau eine Farbe (aus ihrer Flächennormale): die Facetten sind sichtbar.',
        en: 'Every face has exactly one colour (from its face normal): the facets show.',
      },
      gouraud: {
        de: 'Glatte Übergänge, aber das Glanzlicht ist eckig verschmiert oder fehlt: Farben werden nur an den Ecken berechnet und interpoliert.',
        en: 'Smooth transitions, but the highlight is smeared into a polygon or missing: colours are computed at the vertices only and interpolated.',
      },
      phong: {
        de: 'Glatt und mit rundem, scharfem Glanzlicht: die Normalen werden interpoliert und jedes Pixel einzeln beleuchtet.',
        en: 'Smooth with a round, sharp highlight: the normals are interpolated and every pixel is lit on its own.',
      },
    };
    return {
      ...base(this, seed, level),
      question: {
        de: 'Mit welchem Schattierungsverfahren wurde dieses Bild berechnet (gleiches Netz, gleiches Phong-Modell)?',
        en: 'Which shading method produced this picture (same mesh, same Phong model)?',
      },
      figure: {
        kind: 'shading',
        mode,
        mesh,
        detail,
        yaw: r.int(-40, 40),
        pitch: r.int(10, 35),
        shininess: r.pick([40, 60, 80]),
      },
      fields: [
        {
          id: 'mode',
          label: { de: 'Verfahren', en: 'Method' },
          kind: 'choice',
          options: names,
          expected: modes.indexOf(mode),
          step: 0,
        },
      ],
      layout: { kind: 'list' },
      solution: [{ text: why[mode] }],
    };
  },
};
