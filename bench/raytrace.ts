// Ray-tracing benchmark: our BVH against three-mesh-bvh on a 100k-triangle torus knot (build time, camera and random rays, agreement).
import { BufferGeometry, DoubleSide, Ray, TorusKnotGeometry } from 'three';
import { MeshBVH, SAH } from 'three-mesh-bvh';
import {
  buildBVH,
  buildKdTree,
  intersectBruteForce,
  mulberry32,
  PACKET_MAX,
  type BVH,
  type Hit,
  type KdTree,
} from '../src/core';
import { rate, report, time, timeInterleaved } from './harness';

/** Rays as flat arrays: origin and direction, 3 floats each, generated before any timing. */
interface Rays {
  count: number;
  o: Float32Array;
  d: Float32Array;
}

function cameraRays(width: number, height: number, fovY: number, eye: number[], target: number[]): Rays {
  const [ex = 0, ey = 0, ez = 0] = eye;
  const [tx = 0, ty = 0, tz = 0] = target;
  // w points from the target to the eye, u right, v up (up = +y): the lecture's camera frame.
  let wx = ex - tx;
  let wy = ey - ty;
  let wz = ez - tz;
  const wl = Math.hypot(wx, wy, wz);
  wx /= wl;
  wy /= wl;
  wz /= wl;
  let ux = wz;
  let uy = 0;
  let uz = -wx;
  const ul = Math.hypot(ux, uy, uz);
  ux /= ul;
  uy /= ul;
  uz /= ul;
  const vx = wy * uz - wz * uy;
  const vy = wz * ux - wx * uz;
  const vz = wx * uy - wy * ux;
  const h = Math.tan(fovY / 2);
  const aspect = width / height;
  const count = width * height;
  const o = new Float32Array(count * 3);
  const d = new Float32Array(count * 3);
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const k = (j * width + i) * 3;
      const sx = ((2 * (i + 0.5)) / width - 1) * h * aspect;
      const sy = (1 - (2 * (j + 0.5)) / height) * h;
      let dx = sx * ux + sy * vx - wx;
      let dy = sx * uy + sy * vy - wy;
      let dz = sx * uz + sy * vz - wz;
      const l = Math.hypot(dx, dy, dz);
      dx /= l;
      dy /= l;
      dz /= l;
      o[k] = ex;
      o[k + 1] = ey;
      o[k + 2] = ez;
      d[k] = dx;
      d[k + 1] = dy;
      d[k + 2] = dz;
    }
  }
  return { count, o, d };
}

function randomRays(count: number, lo: number[], hi: number[], seed: number): Rays {
  const rnd = mulberry32(seed);
  const o = new Float32Array(count * 3);
  const d = new Float32Array(count * 3);
  for (let r = 0; r < count; r++) {
    for (let k = 0; k < 3; k++) {
      const a = lo[k] ?? 0;
      const b = hi[k] ?? 0;
      o[r * 3 + k] = a + (b - a) * rnd();
    }
    // Uniform on the sphere: z uniform in [-1, 1], azimuth uniform.
    const z = 2 * rnd() - 1;
    const phi = 2 * Math.PI * rnd();
    const s = Math.sqrt(1 - z * z);
    d[r * 3] = s * Math.cos(phi);
    d[r * 3 + 1] = s * Math.sin(phi);
    d[r * 3 + 2] = z;
  }
  return { count, o, d };
}

function traceOurs(bvh: BVH | KdTree, rays: Rays, tOut: Float64Array): number {
  const hit: Hit = { t: 0, triangle: -1 };
  const { o, d } = rays;
  let hits = 0;
  for (let r = 0; r < rays.count; r++) {
    const k = r * 3;
    // Typed-array reads within length: never undefined.
    if (bvh.intersect(o[k]!, o[k + 1]!, o[k + 2]!, d[k]!, d[k + 1]!, d[k + 2]!, Infinity, hit)) {
      hits++;
      tOut[r] = hit.t;
    } else {
      tOut[r] = -1;
    }
  }
  return hits;
}

/** Scratch of the packet tracer: one block's directions, t and triangles. */
const pDirs = new Float64Array(3 * PACKET_MAX);
const pT = new Float64Array(PACKET_MAX);
const pTri = new Int32Array(PACKET_MAX);

/**
 * Camera rays (one origin, row-major width × height) in side × side packets, as the browser tracer casts
 * its primary rays; t into tOut, the triangle into triOut.
 */
function traceOursPackets(
  bvh: BVH,
  rays: Rays,
  width: number,
  side: number,
  tOut: Float64Array,
  triOut: Int32Array,
): number {
  const { o, d } = rays;
  const height = rays.count / width;
  const ox = o[0]!;
  const oy = o[1]!;
  const oz = o[2]!;
  let hits = 0;
  for (let by = 0; by < height; by += side) {
    for (let bx = 0; bx < width; bx += side) {
      let n = 0;
      for (let y = by; y < Math.min(height, by + side); y++) {
        for (let x = bx; x < Math.min(width, bx + side); x++) {
          const k = (y * width + x) * 3;
          pDirs[3 * n] = d[k]!;
          pDirs[3 * n + 1] = d[k + 1]!;
          pDirs[3 * n + 2] = d[k + 2]!;
          pT[n++] = Infinity;
        }
      }
      bvh.intersectPacket(ox, oy, oz, pDirs, n, pT, pTri);
      n = 0;
      for (let y = by; y < Math.min(height, by + side); y++) {
        for (let x = bx; x < Math.min(width, bx + side); x++) {
          const r = y * width + x;
          const hit = pTri[n]! >= 0;
          tOut[r] = hit ? pT[n]! : -1;
          triOut[r] = pTri[n++]!;
          if (hit) hits++;
        }
      }
    }
  }
  return hits;
}

/** Our single-ray hits (t and triangle) for every ray, the reference of the packets. */
function singleHits(bvh: BVH, rays: Rays, tOut: Float64Array, triOut: Int32Array): void {
  const hit: Hit = { t: 0, triangle: -1 };
  const { o, d } = rays;
  for (let r = 0; r < rays.count; r++) {
    const k = r * 3;
    const ok = bvh.intersect(o[k]!, o[k + 1]!, o[k + 2]!, d[k]!, d[k + 1]!, d[k + 2]!, Infinity, hit);
    tOut[r] = ok ? hit.t : -1;
    triOut[r] = ok ? hit.triangle : -1;
  }
}

/** Our 4-wide single rays against our binary walk over the same tree: the same triangle and t on every ray. */
function compareWalks(label: string, bvh: BVH, rays: Rays): void {
  const a: Hit = { t: 0, triangle: -1 };
  const b: Hit = { t: 0, triangle: -1 };
  const { o, d } = rays;
  let same = 0;
  for (let r = 0; r < rays.count; r++) {
    const k = r * 3;
    const ha = bvh.intersect(o[k]!, o[k + 1]!, o[k + 2]!, d[k]!, d[k + 1]!, d[k + 2]!, Infinity, a);
    const hb = bvh.intersectBinary(o[k]!, o[k + 1]!, o[k + 2]!, d[k]!, d[k + 1]!, d[k + 2]!, Infinity, b);
    if (ha === hb && (!ha || (a.t === b.t && a.triangle === b.triangle))) same++;
  }
  report(`${label}: 4-wide = binary walk (triangle and t)`, `${same}/${rays.count}`, {
    ok: same === rays.count,
    text: 'all equal',
  });
}

/** Packets of side × side camera rays against three-mesh-bvh, checked hit for hit against our single rays. */
function comparePackets(
  ours: BVH,
  theirs: MeshBVH,
  rays: Rays,
  width: number,
  side: number,
  targetRatio: number,
): void {
  const label = `camera rays ${width}x${rays.count / width}, ${side}x${side} packets`;
  const tOne = new Float64Array(rays.count);
  const triOne = new Int32Array(rays.count);
  const tPk = new Float64Array(rays.count);
  const triPk = new Int32Array(rays.count);
  const tThree = new Float64Array(rays.count);
  singleHits(ours, rays, tOne, triOne);
  traceOursPackets(ours, rays, width, side, tPk, triPk);
  let same = 0;
  for (let r = 0; r < rays.count; r++) if (tOne[r] === tPk[r] && triOne[r] === triPk[r]) same++;
  report(`${label}: same triangle and t as our single rays`, `${same}/${rays.count}`, {
    ok: same === rays.count,
    text: 'all equal',
  });
  ours.resetStats();
  traceOursPackets(ours, rays, width, side, tPk, triPk);
  const st = ours.stats;
  report(
    `${label}: work per ray`,
    `${(st.nodeVisits / st.rays).toFixed(1)} packet node visits, ${(st.triangleTests / st.rays).toFixed(1)} triangle tests`,
  );
  const cpuOurs: number[] = [];
  const cpuThree: number[] = [];
  const [a, b] = timeInterleaved(
    [
      cpuTimed(() => traceOursPackets(ours, rays, width, side, tPk, triPk), cpuOurs),
      cpuTimed(() => traceThree(theirs, rays, tThree), cpuThree),
    ],
    3,
  );
  const msOurs = a?.bestMs ?? NaN;
  const msThree = b?.bestMs ?? NaN;
  const cOurs = Math.min(...cpuOurs);
  const cThree = Math.min(...cpuThree);
  report(
    `${label}: ours`,
    `${rate(rays.count, msOurs, 'rays')} (CPU time: ${rate(rays.count, cOurs, 'rays')})`,
  );
  report(
    `${label}: three-mesh-bvh`,
    `${rate(rays.count, msThree, 'rays')} (CPU time: ${rate(rays.count, cThree, 'rays')})`,
  );
  report(`${label}: ours / three-mesh-bvh, wall`, `${(msThree / msOurs).toFixed(2)}x`, {
    ok: msThree / msOurs >= targetRatio,
    text: `>= ${targetRatio}x`,
  });
  report(`${label}: ours / three-mesh-bvh, CPU`, `${(cThree / cOurs).toFixed(2)}x`, {
    ok: cThree / cOurs >= targetRatio,
    text: `>= ${targetRatio}x`,
  });
}

function traceThree(bvh: MeshBVH, rays: Rays, tOut: Float64Array): number {
  const ray = new Ray();
  const { o, d } = rays;
  let hits = 0;
  for (let r = 0; r < rays.count; r++) {
    const k = r * 3;
    ray.origin.set(o[k]!, o[k + 1]!, o[k + 2]);
    ray.direction.set(d[k]!, d[k + 1]!, d[k + 2]);
    const res = bvh.raycastFirst(ray, DoubleSide, 0, Infinity);
    if (res !== null) {
      hits++;
      tOut[r] = res.distance; // the directions are unit length, so distance = t
    } else {
      tOut[r] = -1;
    }
  }
  return hits;
}

/** How many rays agree on hit/miss and, for hits, on t within a relative tolerance. */
function agreement(
  a: Float64Array,
  b: Float64Array,
  n: number,
): { same: number; hitMismatch: number; maxDt: number } {
  let same = 0;
  let hitMismatch = 0;
  let maxDt = 0;
  for (let r = 0; r < n; r++) {
    const ta = a[r] ?? -1;
    const tb = b[r] ?? -1;
    if (ta < 0 !== tb < 0) {
      hitMismatch++;
      continue;
    }
    const dt = ta < 0 ? 0 : Math.abs(ta - tb);
    if (dt <= 1e-4 * Math.max(1, ta)) same++;
    maxDt = Math.max(maxDt, dt);
  }
  return { same, hitMismatch, maxDt };
}

function compareRays(label: string, ours: BVH, theirs: MeshBVH, rays: Rays, targetRatio: number): void {
  const tOurs = new Float64Array(rays.count);
  const tThree = new Float64Array(rays.count);
  const hitsOurs = traceOurs(ours, rays, tOurs);
  const hitsThree = traceThree(theirs, rays, tThree);
  const ag = agreement(tOurs, tThree, rays.count);
  report(
    `${label}: agreement with three-mesh-bvh`,
    `${ag.same}/${rays.count} same (hits ours ${hitsOurs}, theirs ${hitsThree}; hit/miss differ on ${ag.hitMismatch}; max |dt| ${ag.maxDt.toExponential(2)})`,
  );
  ours.resetStats();
  traceOurs(ours, rays, tOurs);
  const st = ours.stats;
  report(
    `${label}: our work per ray`,
    `${(st.nodeVisits / st.rays).toFixed(1)} node visits, ${(st.triangleTests / st.rays).toFixed(1)} triangle tests`,
  );
  // Three interleaved runs each, timed by the wall clock (the harness) and by this process's CPU time:
  // on a shared machine other processes stretch the wall time, the CPU time much less.
  const cpuOurs: number[] = [];
  const cpuThree: number[] = [];
  const [a, b] = timeInterleaved(
    [
      cpuTimed(() => traceOurs(ours, rays, tOurs), cpuOurs),
      cpuTimed(() => traceThree(theirs, rays, tThree), cpuThree),
    ],
    3,
  );
  const msOurs = a?.bestMs ?? NaN;
  const msThree = b?.bestMs ?? NaN;
  const cOurs = Math.min(...cpuOurs);
  const cThree = Math.min(...cpuThree);
  report(
    `${label}: ours`,
    `${rate(rays.count, msOurs, 'rays')} (CPU time: ${rate(rays.count, cOurs, 'rays')})`,
  );
  report(
    `${label}: three-mesh-bvh`,
    `${rate(rays.count, msThree, 'rays')} (CPU time: ${rate(rays.count, cThree, 'rays')})`,
  );
  const ratio = msThree / msOurs;
  report(`${label}: ours / three-mesh-bvh, wall`, `${ratio.toFixed(2)}x`, {
    ok: ratio >= targetRatio,
    text: `>= ${targetRatio}x`,
  });
  const cpuRatio = cThree / cOurs;
  report(`${label}: ours / three-mesh-bvh, CPU`, `${cpuRatio.toFixed(2)}x`, {
    ok: cpuRatio >= targetRatio,
    text: `>= ${targetRatio}x`,
  });
}

/** Wraps fn so that each call also records this process's CPU time (user + system) in ms into `out`. */
function cpuTimed(fn: () => void, out: number[]): () => void {
  return () => {
    const c0 = process.cpuUsage();
    fn();
    const c = process.cpuUsage(c0);
    out.push((c.user + c.system) / 1000);
  };
}

export function runRaytrace(): void {
  const knot = new TorusKnotGeometry(10, 3, 500, 100);
  const soup = knot.toNonIndexed();
  const positions = Float32Array.from(soup.getAttribute('position').array);
  const triangles = positions.length / 9;
  report('mesh', `TorusKnotGeometry(10, 3, 500, 100): ${triangles} triangles`);

  // Builds: ours on the soup, three-mesh-bvh (SAH) on fresh copies of the indexed geometry, since its
  // build reorders the index in place.
  let ours = buildBVH(positions);
  const copies: BufferGeometry[] = [];
  for (let i = 0; i < 6; i++) copies.push(knot.clone());
  let theirs = new MeshBVH(knot.clone(), { strategy: SAH });
  const cpuBuildOurs: number[] = [];
  const cpuBuildThree: number[] = [];
  const tb = timeInterleaved(
    [
      cpuTimed(() => {
        ours = buildBVH(positions);
      }, cpuBuildOurs),
      cpuTimed(() => {
        theirs = new MeshBVH(copies.pop() ?? knot.clone(), { strategy: SAH });
      }, cpuBuildThree),
    ],
    5,
  );
  const buildOurs = tb[0]?.bestMs ?? NaN;
  const buildThree = tb[1]?.bestMs ?? NaN;
  const cpuOurs = Math.min(...cpuBuildOurs);
  const cpuThree = Math.min(...cpuBuildThree);
  report(
    'SAH build: ours',
    `${buildOurs.toFixed(1)} ms, CPU ${cpuOurs.toFixed(1)} ms (nodeCount ${ours.nodeCount}, depth ${ours.depth})`,
  );
  report('SAH build: three-mesh-bvh', `${buildThree.toFixed(1)} ms, CPU ${cpuThree.toFixed(1)} ms`);
  report('SAH build: three-mesh-bvh / ours, wall', `${(buildThree / buildOurs).toFixed(2)}x`, {
    ok: buildOurs <= buildThree,
    text: 'no slower',
  });
  report('SAH build: three-mesh-bvh / ours, CPU', `${(cpuThree / cpuOurs).toFixed(2)}x`, {
    ok: cpuOurs <= cpuThree,
    text: 'no slower',
  });
  const tMedian = time(() => {
    buildBVH(positions, { strategy: 'median' });
  }, 2);
  const median = buildBVH(positions, { strategy: 'median' });
  report(
    'median build: ours',
    `${tMedian.bestMs.toFixed(1)} ms (nodeCount ${median.nodeCount}, depth ${median.depth})`,
  );

  // The camera looks at the knot's centre from +z, far enough back for its bounding sphere to fit the 45° view.
  knot.computeBoundingSphere();
  const sphere = knot.boundingSphere;
  const c = sphere === null ? [0, 0, 0] : [sphere.center.x, sphere.center.y, sphere.center.z];
  const radius = sphere?.radius ?? 15;
  const fov = Math.PI / 4;
  const dist = (radius / Math.sin(fov / 2)) * 1.05;
  const cam = cameraRays(1000, 1000, fov, [c[0] ?? 0, c[1] ?? 0, (c[2] ?? 0) + dist], c);
  compareWalks('camera rays 1000x1000', ours, cam);
  compareRays('camera rays 1000x1000', ours, theirs, cam, 2);
  comparePackets(ours, theirs, cam, 1000, 2, 3);
  comparePackets(ours, theirs, cam, 1000, 4, 3);

  knot.computeBoundingBox();
  const bb = knot.boundingBox;
  const lo = bb === null ? [-15, -15, -15] : [bb.min.x, bb.min.y, bb.min.z];
  const hi = bb === null ? [15, 15, 15] : [bb.max.x, bb.max.y, bb.max.z];
  // Origins in the box around the knot, grown by a fifth on each side.
  const pad = lo.map((l, k) => ((hi[k] ?? 0) - l) * 0.2);
  const rnd = randomRays(
    1_000_000,
    lo.map((l, k) => l - (pad[k] ?? 0)),
    hi.map((h, k) => h + (pad[k] ?? 0)),
    12345,
  );
  compareWalks('random rays 1M', ours, rnd);
  compareRays('random rays 1M', ours, theirs, rnd, 2);

  // Our k-d tree (not tuned for speed: the lecture's median split) on every tenth camera ray.
  const kdStart = performance.now();
  const kd = buildKdTree(positions);
  const kdBuild = performance.now() - kdStart;
  const every10th = (a: Float32Array): Float32Array => a.filter((_, i) => Math.floor(i / 3) % 10 === 0);
  const camSample: Rays = { count: cam.count / 10, o: every10th(cam.o), d: every10th(cam.d) };
  const tKd = new Float64Array(camSample.count);
  const tBvh = new Float64Array(camSample.count);
  const kdRun = time(() => traceOurs(kd, camSample, tKd), 2);
  traceOurs(ours, camSample, tBvh);
  let kdSame = 0;
  for (let r = 0; r < camSample.count; r++) if (tKd[r] === tBvh[r]) kdSame++;
  report(
    'k-d tree: build',
    `${kdBuild.toFixed(0)} ms (nodeCount ${kd.nodeCount}, depth ${kd.depth}, ${kd.referenceCount} triangle references)`,
  );
  report(
    'k-d tree: camera rays (every 10th)',
    `${rate(camSample.count, kdRun.bestMs, 'rays')}, same t as our BVH on ${kdSame}/${camSample.count}`,
  );

  // Brute force on a small sample, once (100k triangle tests per ray), and our BVH checked against it.
  const sample = randomRays(2000, lo, hi, 777);
  const bruteT = new Float64Array(sample.count);
  const bruteTri = new Int32Array(sample.count);
  const hit: Hit = { t: 0, triangle: -1 };
  const { o, d } = sample;
  const t0 = performance.now();
  for (let r = 0; r < sample.count; r++) {
    const k = r * 3;
    const ok = intersectBruteForce(
      positions,
      o[k]!,
      o[k + 1]!,
      o[k + 2]!,
      d[k]!,
      d[k + 1]!,
      d[k + 2]!,
      Infinity,
      hit,
    );
    bruteT[r] = ok ? hit.t : -1;
    bruteTri[r] = ok ? hit.triangle : -1;
  }
  const bruteMs = performance.now() - t0;
  let sameTriangle = 0;
  for (let r = 0; r < sample.count; r++) {
    const k = r * 3;
    const ok = ours.intersect(o[k]!, o[k + 1]!, o[k + 2]!, d[k]!, d[k + 1]!, d[k + 2]!, Infinity, hit);
    if (ok ? hit.t === bruteT[r] && hit.triangle === bruteTri[r] : bruteTri[r] === -1) sameTriangle++;
  }
  report(`brute force (${sample.count} random rays, one run)`, rate(sample.count, bruteMs, 'rays'));
  report('ours vs brute force (same triangle, same t)', `${sameTriangle}/${sample.count}`, {
    ok: sameTriangle === sample.count,
    text: 'all equal',
  });
}
