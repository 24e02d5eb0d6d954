// Transformation self-study: a point through a hierarchy, quaternions and slerp, Euler matrices and gimbal lock,
// from the core functions the hierarchy and rotation widgets use.
import {
  applyMat3ToPoint,
  applyMat4ToPoint,
  compose2,
  eulerXYZ,
  gimbalCombined,
  isGimbalLock,
  mat4Rows,
  quatAngle,
  quatFromAxisAngle,
  quatToMat4,
  rotate2,
  scale2,
  slerp,
  translate2,
  worldMatrices,
  type SceneNode,
  degToRad,
  radToDeg,
} from '../../core';
import { base, num } from '../fields';
import { n, rand } from '../random';
import type { Exercise, ExerciseType, Field, Level, SolutionStep } from '../types';

export const hierarchyEx: ExerciseType = {
  id: 'transform-hierarchy',
  chapter: 'transform',
  title: {
    de: 'Transformationshierarchie: ein Punkt in Weltkoordinaten',
    en: 'Transformation hierarchy: a point in world coordinates',
  },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const names = level === 1 ? ['Arm', 'Hand'] : ['Körper', 'Arm', 'Hand'];
    const namesEn = level === 1 ? ['arm', 'hand'] : ['body', 'arm', 'hand'];
    const parts = names.map((_, i) => {
      const tx = r.int(-3, 4);
      const ty = r.int(-3, 4);
      const deg = r.pick([0, 90, -90, 180]);
      const s = level === 3 && i === 1 ? r.pick([2, 0.5]) : 1;
      const local = compose2(translate2(tx, ty), rotate2(degToRad(deg)), scale2(s, s));
      const tex = `T(${tx}, ${ty})·R(${deg}°)${s === 1 ? '' : `·S(${s})`}`;
      return { local, tex };
    });
    const nodes: SceneNode[] = parts.map((p, i) => ({ parent: i - 1, local: p.local }));
    const world = worldMatrices(nodes);
    const p: [number, number] = [r.int(1, 3), r.int(-1, 2)];
    // From the child upwards: the point in each parent's coordinates, the last one in world coordinates.
    const fields: Field[] = [];
    const solution: SolutionStep[] = [];
    let q: [number, number] = p;
    for (let i = parts.length - 1; i >= 0; i--) {
      const part = parts[i]!;
      const next = applyMat3ToPoint(part.local, q);
      const nq: [number, number] = [next[0] ?? 0, next[1] ?? 0];
      const step = parts.length - 1 - i;
      const where = i === 0 ? { de: 'Welt', en: 'world' } : { de: names[i - 1]!, en: namesEn[i - 1]! };
      fields.push(num(`x${step}`, `x (${where.de === 'Welt' ? 'Welt' : where.de})`, nq[0], 0.01, step));
      fields.push(num(`y${step}`, `y (${where.de === 'Welt' ? 'Welt' : where.de})`, nq[1], 0.01, step));
      fields[fields.length - 2]!.label.en = `x (${where.en})`;
      fields[fields.length - 1]!.label.en = `y (${where.en})`;
      solution.push({
        text: {
          de: `M_${names[i]} = ${part.tex} bildet (${n(q[0])}, ${n(q[1])}) auf (${n(nq[0])}, ${n(nq[1])}) ab${i === 0 ? ' (Weltkoordinaten)' : ` (Koordinaten von ${names[i - 1]})`}.`,
          en: `M_${namesEn[i]} = ${part.tex} maps (${n(q[0])}, ${n(q[1])}) to (${n(nq[0])}, ${n(nq[1])})${i === 0 ? ' (world coordinates)' : ` (${namesEn[i - 1]} coordinates)`}.`,
        },
      });
      q = nq;
    }
    const W = world[world.length - 1]!;
    const wp = applyMat3ToPoint(W, p);
    solution.push({
      text: {
        de: `Zusammen: W = ${names.map((nm) => `M_${nm}`).join('·')} (die eigene Matrix wirkt zuerst), W·p = (${n(wp[0] ?? 0)}, ${n(wp[1] ?? 0)}).`,
        en: `Together: W = ${namesEn.map((nm) => `M_${nm}`).join('·')} (the node’s own matrix acts first), W·p = (${n(wp[0] ?? 0)}, ${n(wp[1] ?? 0)}).`,
      },
    });
    const chain = parts.map((pt, i) => `M_${names[i]} = ${pt.tex}`).join(', ');
    const chainEn = parts.map((pt, i) => `M_${namesEn[i]} = ${pt.tex}`).join(', ');
    return {
      ...base(this, seed, level),
      question: {
        de: `Szenengraph ${names.join(' → ')}; jede Matrix gibt die Lage eines Teils relativ zu seinem Elternteil an (Spaltenvektoren): ${chain}. Wo liegt der Punkt (${p[0]}, ${p[1]}) der ${names[names.length - 1]} in den Koordinaten jedes Elternteils und in der Welt?`,
        en: `Scene graph ${namesEn.join(' → ')}; each matrix places a part relative to its parent (column vectors): ${chainEn}. Where is the point (${p[0]}, ${p[1]}) of the ${namesEn[namesEn.length - 1]} in each parent’s coordinates and in the world?`,
      },
      fields,
      layout: { kind: 'list' },
      solution,
    };
  },
};

const AXES: Array<{ v: [number, number, number]; name: string }> = [
  { v: [1, 0, 0], name: 'x' },
  { v: [0, 1, 0], name: 'y' },
  { v: [0, 0, 1], name: 'z' },
];

export const quaternionEx: ExerciseType = {
  id: 'transform-quaternion',
  chapter: 'transform',
  title: { de: 'Quaternionen: Achse, Winkel, slerp', en: 'Quaternions: axis, angle, slerp' },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const axis = r.pick(AXES);
    if (level < 3) {
      const deg = r.pick([60, 90, 120, 180, -90]);
      const q = quatFromAxisAngle(axis.v, degToRad(deg));
      const [x = 0, y = 0, z = 0, w = 0] = q;
      const fields: Field[] = [
        num('w', 'w', w, 0.005, 0),
        num('x', 'x', x, 0.005, 0),
        num('y', 'y', y, 0.005, 0),
        num('z', 'z', z, 0.005, 0),
      ];
      const solution: SolutionStep[] = [
        {
          text: {
            de: `q = (cos(α/2), sin(α/2)·n) mit α/2 = ${deg / 2}°, n = ${axis.name}-Achse: q = (${n(w)}, ${n(x)}, ${n(y)}, ${n(z)}).`,
            en: `q = (cos(α/2), sin(α/2)·n) with α/2 = ${deg / 2}°, n = the ${axis.name} axis: q = (${n(w)}, ${n(x)}, ${n(y)}, ${n(z)}).`,
          },
        },
      ];
      const p: [number, number, number] = [r.int(-2, 2), r.int(-2, 2), r.int(1, 3)];
      if (level === 2) {
        const pr = applyMat4ToPoint(quatToMat4(q), p);
        fields.push(
          num('px', "x'", pr[0] ?? 0, 0.01, 1),
          num('py', "y'", pr[1] ?? 0, 0.01, 1),
          num('pz', "z'", pr[2] ?? 0, 0.01, 1),
        );
        solution.push({
          text: {
            de: `p' = q·(0, p)·q* = R(q)·p = (${n(pr[0] ?? 0)}, ${n(pr[1] ?? 0)}, ${n(pr[2] ?? 0)}): eine Drehung um ${deg}° um die ${axis.name}-Achse.`,
            en: `p' = q·(0, p)·q* = R(q)·p = (${n(pr[0] ?? 0)}, ${n(pr[1] ?? 0)}, ${n(pr[2] ?? 0)}): a turn by ${deg}° about the ${axis.name} axis.`,
          },
        });
      }
      return {
        ...base(this, seed, level),
        question: {
          de: `Gib das Einheitsquaternion (w, x, y, z) (Skalarteil zuerst, wie in der Vorlesung) der Drehung um ${deg}° um die ${axis.name}-Achse an${level === 2 ? ` und drehe damit den Punkt p = (${p.join(', ')})` : ''}.`,
          en: `Give the unit quaternion (w, x, y, z) (scalar part first, as in the lecture) of the rotation by ${deg}° about the ${axis.name} axis${level === 2 ? ` and rotate the point p = (${p.join(', ')}) with it` : ''}.`,
        },
        fields,
        layout: { kind: 'list' },
        solution,
      };
    }
    const a = r.pick([0, 30, 60]);
    const b = a + r.pick([60, 90, 120, 150]);
    const t = r.pick([0.25, 0.5, 0.75]);
    const qa = quatFromAxisAngle(axis.v, degToRad(a));
    const qb = quatFromAxisAngle(axis.v, degToRad(b));
    const dot = Array.from(qa).reduce((s, v, i) => s + v * (qb[i] ?? 0), 0);
    const omega = radToDeg(Math.acos(Math.min(1, dot)));
    const qt = slerp(qa, qb, t);
    const turned = radToDeg(quatAngle(qt));
    return {
      ...base(this, seed, level),
      question: {
        de: `q_a dreht um ${a}°, q_b um ${b}°, beide um die ${axis.name}-Achse. Wie groß ist der Winkel Ω zwischen den Quaternionen (cos Ω = q_a·q_b, in Grad), der Skalarteil w von slerp(q_a, q_b, ${t}) und um wie viel Grad dreht slerp(q_a, q_b, ${t}) insgesamt?`,
        en: `q_a turns by ${a}°, q_b by ${b}°, both about the ${axis.name} axis. What is the angle Ω between the quaternions (cos Ω = q_a·q_b, in degrees), the scalar part w of slerp(q_a, q_b, ${t}), and by how many degrees does slerp(q_a, q_b, ${t}) turn in all?`,
      },
      fields: [
        num('omega', 'Ω (°)', omega, 0.2, 0),
        num('w', 'w', qt[3] ?? 0, 0.005, 1),
        num('angle', 'α(t) (°)', turned, 0.2, 2),
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `q_a·q_b = cos(${a / 2}°)cos(${b / 2}°) + sin(${a / 2}°)sin(${b / 2}°) = cos(${(b - a) / 2}°) = ${n(dot)}, also Ω = ${n(omega)}° (halber Drehwinkel zwischen den Lagen).`,
            en: `q_a·q_b = cos(${a / 2}°)cos(${b / 2}°) + sin(${a / 2}°)sin(${b / 2}°) = cos(${(b - a) / 2}°) = ${n(dot)}, so Ω = ${n(omega)}° (half the angle between the orientations).`,
          },
        },
        {
          text: {
            de: `slerp = (sin((1 − t)Ω) q_a + sin(tΩ) q_b)/sin Ω; w = ${n(qt[3] ?? 0)}.`,
            en: `slerp = (sin((1 − t)Ω) q_a + sin(tΩ) q_b)/sin Ω; w = ${n(qt[3] ?? 0)}.`,
          },
        },
        {
          text: {
            de: `Drehwinkel 2·acos(w) = ${n(turned)}° = ${a}° + ${t}·(${b}° − ${a}°): slerp dreht mit konstanter Winkelgeschwindigkeit.`,
            en: `Rotation angle 2·acos(w) = ${n(turned)}° = ${a}° + ${t}·(${b}° − ${a}°): slerp turns at constant angular speed.`,
          },
        },
      ],
    };
  },
};

export const eulerEx: ExerciseType = {
  id: 'transform-euler',
  chapter: 'transform',
  title: {
    de: 'Euler-Winkel: Matrixeintrag und Gimbal Lock',
    en: 'Euler angles: matrix entry and gimbal lock',
  },
  generate(seed, level: Level): Exercise {
    const r = rand(seed);
    const set =
      level === 1 ? [0, 90, -90, 180] : level === 2 ? [0, 30, 45, 60, 90] : [-60, -45, 15, 30, 45, 60, 120];
    const alpha = r.pick(set);
    const beta = r.int(0, 2) === 0 ? r.pick([90, -90]) : r.pick(set);
    const gamma = r.pick(set);
    const M = mat4Rows(eulerXYZ(degToRad(alpha), degToRad(beta), degToRad(gamma)));
    const i = r.int(0, 2);
    const j = r.int(0, 2);
    const entry = M[i]?.[j] ?? 0;
    const lock = isGimbalLock(degToRad(beta));
    const combined = gimbalCombined(degToRad(alpha), degToRad(beta), degToRad(gamma));
    const cs = (d: number): string =>
      `cos ${d}° = ${n(Math.cos(degToRad(d)))}, sin ${d}° = ${n(Math.sin(degToRad(d)))}`;
    const rows = M.slice(0, 3)
      .map(
        (row) =>
          `(${row
            .slice(0, 3)
            .map((v) => n(v))
            .join(', ')})`,
      )
      .join(', ');
    return {
      ...base(this, seed, level),
      question: {
        de: `R = Rx(α)·Ry(β)·Rz(γ) mit α = ${alpha}°, β = ${beta}°, γ = ${gamma}°. Welchen Wert hat der Eintrag r${i + 1}${j + 1} (Zeile ${i + 1}, Spalte ${j + 1})? Ist diese Lage im Gimbal Lock?`,
        en: `R = Rx(α)·Ry(β)·Rz(γ) with α = ${alpha}°, β = ${beta}°, γ = ${gamma}°. What is the entry r${i + 1}${j + 1} (row ${i + 1}, column ${j + 1})? Is this orientation in gimbal lock?`,
      },
      fields: [
        num('r', `r${i + 1}${j + 1}`, entry, 0.005, 1),
        {
          id: 'lock',
          label: { de: 'Gimbal Lock', en: 'Gimbal lock' },
          kind: 'choice',
          options: [
            { de: 'nein', en: 'no' },
            { de: 'ja', en: 'yes' },
          ],
          expected: lock ? 1 : 0,
          step: 2,
        },
      ],
      layout: { kind: 'list' },
      solution: [
        {
          text: {
            de: `${cs(alpha)}; ${cs(beta)}; ${cs(gamma)}.`,
            en: `${cs(alpha)}; ${cs(beta)}; ${cs(gamma)}.`,
          },
        },
        {
          text: {
            de: `Rx·Ry·Rz hat die Zeilen ${rows}; r${i + 1}${j + 1} = ${n(entry)}.`,
            en: `Rx·Ry·Rz has the rows ${rows}; r${i + 1}${j + 1} = ${n(entry)}.`,
          },
        },
        {
          text: lock
            ? {
                de: `cos β = 0: Rx und Rz drehen um dieselbe Achse, nur α ${beta > 0 ? '+' : '−'} γ = ${n(radToDeg(combined ?? 0))}° zählt – Gimbal Lock, ein Freiheitsgrad fehlt.`,
                en: `cos β = 0: Rx and Rz turn about the same axis, only α ${beta > 0 ? '+' : '−'} γ = ${n(radToDeg(combined ?? 0))}° matters – gimbal lock, one degree of freedom is lost.`,
              }
            : {
                de: `cos β = ${n(Math.cos(degToRad(beta)))} ≠ 0: kein Gimbal Lock (der tritt nur bei β = ±90° auf).`,
                en: `cos β = ${n(Math.cos(degToRad(beta)))} ≠ 0: no gimbal lock (that happens only at β = ±90°).`,
              },
        },
      ],
    };
  },
};
