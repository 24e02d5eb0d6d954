// The Whitted ray tracer's per-pixel shading as a pure module (node-testable, run by the workers): spheres, planes and a triangle mesh through the core's BVH, k-d tree or brute force; shadows, reflection, refraction, Fresnel, area lights, and a ray tree for one pixel.
import {
  buildBVH,
  buildKdTree,
  fresnelExact,
  intersectBruteForce,
  schlick,
  type Accelerator,
  type BVH,
  type Hit,
} from '../core';
import { faceNormals } from './soupmeshes';

export type V3 = [number, number, number];

export interface Material {
  /** Diffuse colour, linear 0…1. */
  color: V3;
  /** A checkerboard of color and color2 (planes), for seeing reflections and refraction. */
  color2?: V3;
  kd: number;
  ks: number;
  shininess: number;
  /** Mirror reflection coefficient (used without Fresnel). */
  reflect: number;
  /** Share of light that is transmitted (refraction); 0 for opaque. */
  transparency: number;
  /** Index of refraction of the inside. */
  ior: number;
}

export interface SceneDesc {
  spheres: { c: V3; r: number; m: number; name: string }[];
  planes: { p: V3; n: V3; m: number; name: string }[];
  /** Triangle soup (9 floats per triangle) or null. */
  mesh: Float32Array | null;
  meshMaterial: number;
  materials: Material[];
  /** radius > 0: a square area light of side 2·radius facing down, sampled by several shadow rays. */
  lights: { pos: V3; color: V3; radius: number }[];
  ambient: number;
  camera: { eye: V3; target: V3; up: V3; fovY: number };
  background: V3;
}

export type Accel = 'brute' | 'bvh' | 'kd';

export interface TraceOptions {
  accel: Accel;
  strategy: 'sah' | 'median';
  shadows: boolean;
  /** Shadow-ray start offset along the normal; 0 shows self-shadowing "acne". */
  shadowOffset: number;
  /** Shadow rays per area light: lightSamples² (stratified). */
  lightSamples: number;
  reflection: boolean;
  /** Scales every material's mirror coefficient. */
  reflectScale: number;
  refraction: boolean;
  /** Overrides the transparent materials' index of refraction when > 0. */
  ior: number;
  maxDepth: number;
  fresnel: 'off' | 'schlick' | 'exact';
  /** Rays per pixel (1, 4, 9, …: a regular grid). */
  spp: number;
  /** Camera rays as 4 × 4 packets through the BVH (the same hits, faster; off: every counter per ray). */
  packets: boolean;
}

export const DEFAULT_OPTIONS: TraceOptions = {
  accel: 'bvh',
  strategy: 'sah',
  shadows: true,
  shadowOffset: 1e-4,
  lightSamples: 1,
  reflection: true,
  reflectScale: 1,
  refraction: true,
  ior: 0,
  maxDepth: 4,
  fresnel: 'schlick',
  spp: 1,
  packets: true,
};

/** One ray of a pixel's ray tree. */
export interface RayNode {
  id: number;
  parent: number;
  kind: 'camera' | 'reflection' | 'refraction' | 'shadow';
  depth: number;
  origin: V3;
  dir: V3;
  /** Hit distance, null for a miss (for shadow rays: the blocker's distance, null = light reached). */
  t: number | null;
  /** What was hit ('' for nothing). */
  object: string;
  /** The weight this ray's colour gets in its parent (reflection coefficient, Fresnel term, …). */
  weight: number;
  /** The colour this ray returns (for shadow rays: the light it lets through). */
  color: V3;
  /** Explanation key: 'tir' for total internal reflection, 'maxDepth', 'acne', … */
  note: string;
  /**
   * Where this ray's hit spawned reflection or refraction rays: the unit normal facing the ray that built
   * them, and the refractive indices on the ray's side (n1) and the far side (n2).
   */
  surface?: { normal: V3; n1: number; n2: number };
}

interface TracerStats {
  /** Every ray cast: camera, reflection, refraction and shadow rays. */
  rays: number;
  shadowRays: number;
  /** Rays tested against the mesh (through the acceleration structure or by brute force). */
  meshRays: number;
  nodeVisits: number;
  triangleTests: number;
}

// Nearest-hit record of the last intersect call (module scratch: single-threaded per worker).
let hitT = 0;
let hitKind = 0; // 0 none, 1 sphere, 2 plane, 3 triangle
let hitIndex = -1;
const meshHit: Hit = { t: 0, triangle: -1 };
// Per-depth colour scratch: trace() writes its colour into col[depth*3 ..].
const MAX_DEPTH = 12;
const col = new Float64Array((MAX_DEPTH + 2) * 3);

/** Deterministic hash to [0, 1) for stratified jitter (no allocation, reproducible per pixel and sample). */
function hash01(a: number, b: number, c: number): number {
  let h = Math.imul(a | 0, 0x27d4eb2d) ^ Math.imul(b | 0, 0x165667b1) ^ Math.imul(c | 0, 0x9e3779b1);
  h = Math.imul(h ^ (h >>> 15), 0x85ebca6b);
  h = Math.imul(h ^ (h >>> 13), 0xc2b2ae35);
  return ((h ^ (h >>> 16)) >>> 0) / 4294967296;
}

export class RayTracer {
  readonly stats: TracerStats = { rays: 0, shadowRays: 0, meshRays: 0, nodeVisits: 0, triangleTests: 0 };
  /** Acceleration structure build time in ms (0 for brute force). */
  readonly buildMs: number;
  readonly accelDepth: number;
  readonly accelNodes: number;
  readonly triangleCount: number;
  private readonly accel: Accelerator | null;
  /** The same structure when it is a BVH (it traces packets). */
  private readonly bvh: BVH | null;
  private readonly normals: Float32Array;
  private readonly mesh: Float32Array;
  /** The colour of the last tracePixel call. */
  readonly rgb: V3 = [0, 0, 0];
  private tree: RayNode[] | null = null;
  private pixelX = 0;
  private pixelY = 0;
  private sampleK = 0;
  // Camera basis (setCamera).
  private cu: V3 = [1, 0, 0];
  private cv: V3 = [0, 1, 0];
  private cw: V3 = [0, 0, 1];
  private tanHalf = 1;
  private eye: V3 = [0, 0, 0];
  /** Sub-pixel position of the sample grid (0.5, 0.5: centred), moved by each accumulation pass. */
  private jx = 0.5;
  private jy = 0.5;
  /** Offsets the area-light jitter per accumulation pass, so that passes average different shadow rays. */
  private passSeed = 0;

  constructor(
    readonly scene: SceneDesc,
    public opts: TraceOptions,
  ) {
    this.mesh = scene.mesh ?? new Float32Array(0);
    this.triangleCount = this.mesh.length / 9;
    this.normals = faceNormals(this.mesh);
    const t0 = now();
    this.accel =
      this.triangleCount === 0 || opts.accel === 'brute'
        ? null
        : opts.accel === 'kd'
          ? buildKdTree(this.mesh)
          : buildBVH(this.mesh, { strategy: opts.strategy });
    this.buildMs = this.accel === null ? 0 : now() - t0;
    this.bvh = this.accel !== null && opts.accel === 'bvh' ? (this.accel as BVH) : null;
    this.accelDepth = this.accel?.depth ?? 0;
    this.accelNodes = this.accel?.nodeCount ?? 0;
    this.setCamera(scene.camera);
  }

  /** Moves the camera (an orbit) without rebuilding the acceleration structure. */
  setCamera(camera: SceneDesc['camera']): void {
    const { eye, target, up, fovY } = camera;
    const w = norm([eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]]);
    const u = norm(crossV(up, w));
    this.cw = w;
    this.cu = u;
    this.cv = crossV(w, u);
    this.tanHalf = Math.tan((fovY * Math.PI) / 360);
    this.eye = [eye[0], eye[1], eye[2]];
  }

  resetStats(): void {
    const s = this.stats;
    s.rays = s.shadowRays = s.meshRays = s.nodeVisits = s.triangleTests = 0;
    this.accel?.resetStats();
  }

  /** Copies the acceleration structure's counters into stats (brute force counts n tests per mesh ray). */
  syncStats(): void {
    if (this.accel !== null) {
      this.stats.nodeVisits = this.accel.stats.nodeVisits;
      this.stats.triangleTests = this.accel.stats.triangleTests;
    } else {
      this.stats.nodeVisits = 0;
      this.stats.triangleTests = this.stats.meshRays * this.triangleCount;
    }
  }

  /** Nearest hit with eps < t < tMax; sets hitT/hitKind/hitIndex. */
  private intersect(
    ox: number,
    oy: number,
    oz: number,
    dx: number,
    dy: number,
    dz: number,
    tMax: number,
  ): boolean {
    let best = tMax;
    hitKind = 0;
    const sp = this.scene.spheres;
    const a = dx * dx + dy * dy + dz * dz;
    for (let i = 0; i < sp.length; i++) {
      const s = sp[i]!;
      const ex = ox - s.c[0];
      const ey = oy - s.c[1];
      const ez = oz - s.c[2];
      const b = 2 * (dx * ex + dy * ey + dz * ez);
      const c = ex * ex + ey * ey + ez * ez - s.r * s.r;
      const disc = b * b - 4 * a * c;
      if (disc < 0) continue;
      // The same stable roots as the core's sphereDetail.
      const sq = Math.sqrt(disc);
      const q = -0.5 * (b + (b >= 0 ? sq : -sq));
      const t0 = q / a;
      const t1 = q === 0 ? -t0 : c / q;
      const lo = Math.min(t0, t1);
      const hi = Math.max(t0, t1);
      const t = lo > 0 ? lo : hi;
      if (t > 0 && t < best) {
        best = t;
        hitKind = 1;
        hitIndex = i;
      }
    }
    const pl = this.scene.planes;
    for (let i = 0; i < pl.length; i++) {
      const p = pl[i]!;
      const den = dx * p.n[0] + dy * p.n[1] + dz * p.n[2];
      if (Math.abs(den) < 1e-12) continue;
      const t = ((p.p[0] - ox) * p.n[0] + (p.p[1] - oy) * p.n[1] + (p.p[2] - oz) * p.n[2]) / den;
      if (t > 0 && t < best) {
        best = t;
        hitKind = 2;
        hitIndex = i;
      }
    }
    if (this.triangleCount > 0) {
      this.stats.meshRays++;
      let found: boolean;
      if (preUse) {
        // A camera ray whose packet found its mesh hit: the nearest triangle below best is that one, if any.
        preUse = false;
        found = preTri >= 0 && preT < best;
        meshHit.t = preT;
        meshHit.triangle = preTri;
      } else
        found =
          this.accel !== null
            ? this.accel.intersect(ox, oy, oz, dx, dy, dz, best, meshHit)
            : intersectBruteForce(this.mesh, ox, oy, oz, dx, dy, dz, best, meshHit);
      if (found && meshHit.t < best) {
        best = meshHit.t;
        hitKind = 3;
        hitIndex = meshHit.triangle;
      }
    }
    hitT = best;
    return hitKind !== 0;
  }

  private objectName(kind: number, index: number): string {
    if (kind === 1) return this.scene.spheres[index]?.name ?? '';
    if (kind === 2) return this.scene.planes[index]?.name ?? '';
    if (kind === 3) return `mesh#${index}`;
    return '';
  }

  private record(n: Omit<RayNode, 'id'>): number {
    if (this.tree === null) return -1;
    const id = this.tree.length;
    this.tree.push({ id, ...n });
    return id;
  }

  /** Traces one ray; its colour goes to col[depth*3..]. `parent` is the ray-tree parent (-1 when not recording). */
  private trace(
    ox: number,
    oy: number,
    oz: number,
    dx: number,
    dy: number,
    dz: number,
    depth: number,
    kind: RayNode['kind'],
    weight: number,
    parent: number,
  ): void {
    this.stats.rays++;
    const o3 = depth * 3;
    const found = this.intersect(ox, oy, oz, dx, dy, dz, Infinity);
    const node =
      this.tree === null
        ? -1
        : this.record({
            parent,
            kind,
            depth,
            origin: [ox, oy, oz],
            dir: [dx, dy, dz],
            t: found ? hitT : null,
            object: found ? this.objectName(hitKind, hitIndex) : '',
            weight,
            color: [0, 0, 0],
            note: '',
          });
    if (!found) {
      const bg = this.scene.background;
      col[o3] = bg[0];
      col[o3 + 1] = bg[1];
      col[o3 + 2] = bg[2];
    } else {
      const sc = this.scene;
      const t = hitT;
      const px = ox + t * dx;
      const py = oy + t * dy;
      const pz = oz + t * dz;
      let nx: number;
      let ny: number;
      let nz: number;
      let matIndex: number;
      if (hitKind === 1) {
        const s = sc.spheres[hitIndex]!;
        nx = (px - s.c[0]) / s.r;
        ny = (py - s.c[1]) / s.r;
        nz = (pz - s.c[2]) / s.r;
        matIndex = s.m;
      } else if (hitKind === 2) {
        const p = sc.planes[hitIndex]!;
        const l = Math.hypot(p.n[0], p.n[1], p.n[2]);
        nx = p.n[0] / l;
        ny = p.n[1] / l;
        nz = p.n[2] / l;
        matIndex = p.m;
      } else {
        nx = this.normals[hitIndex * 3]!;
        ny = this.normals[hitIndex * 3 + 1]!;
        nz = this.normals[hitIndex * 3 + 2]!;
        matIndex = sc.meshMaterial;
      }
      const mat = sc.materials[matIndex] ?? sc.materials[0]!;
      const dl = Math.sqrt(dx * dx + dy * dy + dz * dz);
      const ux = dx / dl;
      const uy = dy / dl;
      const uz = dz / dl;
      // Entering (d·n < 0) or leaving the object; the shading normal faces the incoming ray.
      let cosI = -(ux * nx + uy * ny + uz * nz);
      const entering = cosI > 0;
      if (!entering) {
        nx = -nx;
        ny = -ny;
        nz = -nz;
        cosI = -cosI;
      }
      // A checkerboard in world x, z (the floor).
      const c =
        mat.color2 !== undefined && hitKind === 2 && (Math.floor(px) + Math.floor(pz)) % 2 !== 0
          ? mat.color2
          : mat.color;
      // Local illumination: ambient + Phong per light, each light's share seen through its shadow rays.
      const o = this.opts;
      const cr = c[0];
      const cg = c[1];
      const cb = c[2];
      let lr = sc.ambient * cr;
      let lg = sc.ambient * cg;
      let lb = sc.ambient * cb;
      const off = o.shadowOffset;
      const sx = px + off * nx;
      const sy = py + off * ny;
      const sz = pz + off * nz;
      for (let li = 0; li < sc.lights.length; li++) {
        const L = sc.lights[li]!;
        const m = L.radius > 0 && o.shadows ? Math.max(1, o.lightSamples) : 1;
        let dr = 0;
        let dsp = 0;
        for (let a = 0; a < m; a++) {
          for (let b = 0; b < m; b++) {
            // A stratified point on the square light (its centre for a point light).
            let qx = L.pos[0];
            let qz = L.pos[2];
            if (L.radius > 0) {
              const k = a * m + b;
              const seed = (this.sampleK + this.passSeed) * 977;
              qx += L.radius * (2 * ((a + hash01(this.pixelX, this.pixelY, k * 2 + seed)) / m) - 1);
              qz += L.radius * (2 * ((b + hash01(this.pixelY, this.pixelX, k * 2 + 1 + seed)) / m) - 1);
            }
            const qy = L.pos[1];
            let lx = qx - px;
            let ly = qy - py;
            let lz = qz - pz;
            const dist = Math.sqrt(lx * lx + ly * ly + lz * lz);
            lx /= dist;
            ly /= dist;
            lz /= dist;
            const ndl = nx * lx + ny * ly + nz * lz;
            if (ndl <= 0) continue;
            let vis = 1;
            if (o.shadows) {
              this.stats.rays++;
              this.stats.shadowRays++;
              const blocked = this.intersect(sx, sy, sz, qx - sx, qy - sy, qz - sz, 1);
              // A transparent blocker still lets some light through (a cheap stand-in for caustics).
              if (blocked) vis = o.refraction ? this.blockerMaterial().transparency * 0.8 : 0;
              if (this.tree !== null)
                this.recordShadow(sx, sy, sz, qx, qy, qz, dist, L.color, m, depth, node, blocked, vis);
            }
            dr += vis * ndl;
            // Phong: (r·v)^n with r the light reflected at n.
            const rdl = 2 * ndl;
            const rv = -((rdl * nx - lx) * ux + (rdl * ny - ly) * uy + (rdl * nz - lz) * uz);
            if (rv > 0) dsp += vis * rv ** mat.shininess;
          }
        }
        const inv = 1 / (m * m);
        lr += L.color[0] * (mat.kd * cr * dr + mat.ks * dsp) * inv;
        lg += L.color[1] * (mat.kd * cg * dr + mat.ks * dsp) * inv;
        lb += L.color[2] * (mat.kd * cb * dr + mat.ks * dsp) * inv;
      }
      col[o3] = lr;
      col[o3 + 1] = lg;
      col[o3 + 2] = lb;
      // Only mirrors and glass spawn secondary rays (a diffuse hit skips the call).
      if (mat.reflect > 0 || mat.transparency > 0)
        this.secondary(mat, px, py, pz, nx, ny, nz, ux, uy, uz, cosI, entering, depth, node);
    }
    this.finish(node, o3);
  }

  /** The ray tree's record of one shadow ray from s to the light point q (only while recording). */
  private recordShadow(
    sx: number,
    sy: number,
    sz: number,
    qx: number,
    qy: number,
    qz: number,
    dist: number,
    light: V3,
    m: number,
    depth: number,
    node: number,
    blocked: boolean,
    vis: number,
  ): void {
    this.record({
      parent: node,
      kind: 'shadow',
      depth: depth + 1,
      origin: [sx, sy, sz],
      dir: [qx - sx, qy - sy, qz - sz],
      t: blocked ? hitT : null,
      object: blocked ? this.objectName(hitKind, hitIndex) : '',
      weight: 1 / (m * m),
      color: [vis * light[0], vis * light[1], vis * light[2]],
      note: blocked && hitT * dist < 1e-3 ? 'acne' : '',
    });
  }

  /**
   * Reflection and refraction at the hit p (normal n facing the ray u, cos θi, entering or leaving): Snell's
   * direction or total internal reflection, Fresnel's mix, the secondary rays traced one level deeper and
   * added to col[depth*3..], which holds the local colour.
   */
  private secondary(
    mat: Material,
    px: number,
    py: number,
    pz: number,
    nx: number,
    ny: number,
    nz: number,
    ux: number,
    uy: number,
    uz: number,
    cosI: number,
    entering: boolean,
    depth: number,
    node: number,
  ): void {
    const o = this.opts;
    const kt = o.refraction ? mat.transparency : 0;
    const kr = o.reflection ? mat.reflect * o.reflectScale : 0;
    if (kr <= 0 && kt <= 0) return;
    if (!(depth + 1 <= o.maxDepth && depth + 1 < MAX_DEPTH)) {
      if (this.tree !== null && node >= 0) this.tree[node]!.note = 'maxDepth';
      return;
    }
    const ior = o.ior > 0 && mat.transparency > 0 ? o.ior : mat.ior;
    const n1 = entering ? 1 : ior;
    const n2 = entering ? ior : 1;
    let kReflect = kr;
    let kRefract = kt;
    let tir = false;
    // Snell: refracted direction, or total internal reflection.
    const eta = n1 / n2;
    const sin2 = eta * eta * (1 - cosI * cosI);
    if (kt > 0) {
      if (sin2 > 1) tir = true;
      if (o.fresnel !== 'off') {
        // The lecture's water: reflection and refraction mixed by the Fresnel term F.
        const c = Math.min(1, cosI);
        const F = tir ? 1 : o.fresnel === 'schlick' ? schlick(c, n1, n2) : fresnelExact(c, n1, n2);
        kReflect = kt * F + kr * (1 - kt);
        kRefract = kt * (1 - F);
      } else if (tir) {
        kReflect += kt;
        kRefract = 0;
      }
    }
    const o3 = depth * 3;
    const local = 1 - Math.min(1, kr + kt);
    let r = col[o3]! * local;
    let g = col[o3 + 1]! * local;
    let b = col[o3 + 2]! * local;
    const o1 = (depth + 1) * 3;
    if (kReflect > 0) {
      const k2 = 2 * cosI;
      const rx = ux + k2 * nx;
      const ry = uy + k2 * ny;
      const rz = uz + k2 * nz;
      this.trace(
        px + 1e-4 * nx,
        py + 1e-4 * ny,
        pz + 1e-4 * nz,
        rx,
        ry,
        rz,
        depth + 1,
        'reflection',
        kReflect,
        node,
      );
      r += kReflect * col[o1]!;
      g += kReflect * col[o1 + 1]!;
      b += kReflect * col[o1 + 2]!;
    }
    if (kRefract > 0 && !tir) {
      const k = eta * cosI - Math.sqrt(1 - sin2);
      const tx = eta * ux + k * nx;
      const ty = eta * uy + k * ny;
      const tz = eta * uz + k * nz;
      this.trace(
        px - 1e-4 * nx,
        py - 1e-4 * ny,
        pz - 1e-4 * nz,
        tx,
        ty,
        tz,
        depth + 1,
        'refraction',
        kRefract,
        node,
      );
      r += kRefract * col[o1]!;
      g += kRefract * col[o1 + 1]!;
      b += kRefract * col[o1 + 2]!;
    }
    if (this.tree !== null && node >= 0) {
      // What the ray tree shows of this surface: the normal the secondary rays were built with, n1 → n2.
      const rec = this.tree[node]!;
      rec.surface = { normal: [nx, ny, nz], n1, n2 };
      if (tir) rec.note = 'tir';
    }
    col[o3] = r;
    col[o3 + 1] = g;
    col[o3 + 2] = b;
  }

  private blockerMaterial(): Material {
    const sc = this.scene;
    const m =
      hitKind === 1 ? sc.spheres[hitIndex]!.m : hitKind === 2 ? sc.planes[hitIndex]!.m : sc.meshMaterial;
    return sc.materials[m] ?? sc.materials[0]!;
  }

  private finish(node: number, o3: number): void {
    if (this.tree !== null && node >= 0) this.tree[node]!.color = [col[o3]!, col[o3 + 1]!, col[o3 + 2]!];
  }

  /** The colour of pixel (x, y) of a w × h image (y down), averaged over spp rays; into this.rgb. */
  tracePixel(x: number, y: number, w: number, h: number): V3 {
    const side = Math.max(1, Math.round(Math.sqrt(this.opts.spp)));
    const aspect = w / h;
    let r = 0;
    let g = 0;
    let b = 0;
    this.pixelX = x;
    this.pixelY = y;
    const eye = this.eye;
    const u = this.cu;
    const v = this.cv;
    const wv = this.cw;
    for (let j = 0; j < side; j++) {
      for (let i = 0; i < side; i++) {
        this.sampleK = j * side + i;
        const sx = ((2 * (x + (i + this.jx) / side)) / w - 1) * this.tanHalf * aspect;
        const sy = (1 - (2 * (y + (j + this.jy) / side)) / h) * this.tanHalf;
        const dx = sx * u[0] + sy * v[0] - wv[0];
        const dy = sx * u[1] + sy * v[1] - wv[1];
        const dz = sx * u[2] + sy * v[2] - wv[2];
        this.trace(eye[0], eye[1], eye[2], dx, dy, dz, 0, 'camera', 1, -1);
        r += col[0]!;
        g += col[1]!;
        b += col[2]!;
      }
    }
    const inv = 1 / (side * side);
    this.rgb[0] = r * inv;
    this.rgb[1] = g * inv;
    this.rgb[2] = b * inv;
    return this.rgb;
  }

  /** The ray tree of pixel (x, y) (first sample ray of the pixel's centre): every ray, hit and contribution. */
  rayTree(x: number, y: number, w: number, h: number): RayNode[] {
    // Asked between the pixels of a render: keep its samples per pixel and its pass's jitter.
    const keep = [this.opts.spp, this.jx, this.jy, this.passSeed] as const;
    (this.opts as { spp: number }).spp = 1;
    this.jx = this.jy = 0.5;
    this.passSeed = 0;
    this.tree = [];
    try {
      this.tracePixel(x, y, w, h);
      return this.tree;
    } finally {
      this.tree = null;
      (this.opts as { spp: number }).spp = keep[0];
      [, this.jx, this.jy, this.passSeed] = keep;
    }
  }

  /**
   * Renders rows y0 ≤ y < y1 of a w × h image as linear radiance (3 floats per pixel, row 0 at the top, no
   * clamping: the tone-mapping chapter's HDR input). The same rays and colours renderRows turns into bytes with
   * toByte; a NaN or negative sample becomes 0.
   */
  renderRadiance(w: number, h: number, out: Float32Array, y0 = 0, y1 = h): Float32Array {
    if (out.length < w * h * 3) throw new RangeError(`out must hold ${w * h * 3} floats, got ${out.length}`);
    for (let y = y0; y < y1; y++) {
      for (let x = 0; x < w; x++) {
        const c = this.tracePixel(x, y, w, h);
        const o = (y * w + x) * 3;
        out[o] = c[0] > 0 ? c[0] : 0;
        out[o + 1] = c[1] > 0 ? c[1] : 0;
        out[o + 2] = c[2] > 0 ? c[2] : 0;
      }
    }
    return out;
  }

  /**
   * Renders rows y0 ≤ y < y1 of a w × h image into rgba (the whole image's bytes). step > 1 is the coarse
   * pass: one ray per step × step block, copied into the block. originRow: the row rgba starts at.
   */
  renderRows(
    w: number,
    h: number,
    y0: number,
    y1: number,
    rgba: Uint8ClampedArray,
    step = 1,
    originRow = 0,
  ): void {
    this.renderBand({ w, h, y0, y1, rgba, originRow, step, pass: 0, acc: null }, 0, never);
  }

  /**
   * Renders blocks [from, …) of a band (row-major, one block per step × step pixels; at step 1 with the BVH
   * and one ray per pixel, PACKET × PACKET tiles of camera rays traced as packets) until the band is done
   * or stop() says so (asked before every block or tile, so a cancel is seen within a few pixels' rays).
   * Returns where to resume, or -1 when the band is done. Pass 0 writes the colour (and, at step 1, the
   * accumulator); pass k ≥ 1 adds one more jittered sample to the accumulator and writes the mean of k + 1.
   */
  renderBand(b: BandJob, from: number, stop: () => boolean): number {
    const { w, h, y0, y1, step, pass } = b;
    // Pass k's sample position: the Halton (2, 3) point k (pass 0 is the pixel centre).
    this.jx = pass === 0 ? 0.5 : halton(pass, 2);
    this.jy = pass === 0 ? 0.5 : halton(pass, 3);
    this.passSeed = pass * 7919;
    const packets =
      step === 1 && this.bvh !== null && this.opts.packets && Math.round(Math.sqrt(this.opts.spp)) <= 1;
    const size = packets ? PACKET : step;
    const cols = Math.ceil(w / size);
    const total = Math.ceil((y1 - y0) / size) * cols;
    let k = from;
    for (; k < total; k++) {
      if (stop()) break;
      const y = y0 + Math.floor(k / cols) * size;
      const x = (k % cols) * size;
      if (packets) this.packetTile(b, x, y);
      else
        this.writePixel(
          b,
          x,
          y,
          this.tracePixel(Math.min(w - 1, x + (step >> 1)), Math.min(h - 1, y + (step >> 1)), w, h),
        );
    }
    this.jx = this.jy = 0.5;
    this.passSeed = 0;
    return k < total ? k : -1;
  }

  /** The camera rays of one tile as a packet through the BVH, then each pixel shaded with its mesh hit. */
  private packetTile(b: BandJob, x0: number, y0: number): void {
    const { w, h } = b;
    const xe = Math.min(w, x0 + PACKET);
    const ye = Math.min(b.y1, y0 + PACKET);
    const aspect = w / h;
    const u = this.cu;
    const v = this.cv;
    const wv = this.cw;
    let n = 0;
    for (let y = y0; y < ye; y++) {
      for (let x = x0; x < xe; x++) {
        // The same arithmetic as tracePixel, so that the packet's rays are bit for bit the pixels' rays.
        const sx = ((2 * (x + (0 + this.jx) / 1)) / w - 1) * this.tanHalf * aspect;
        const sy = (1 - (2 * (y + (0 + this.jy) / 1)) / h) * this.tanHalf;
        packetDirs[3 * n] = sx * u[0] + sy * v[0] - wv[0];
        packetDirs[3 * n + 1] = sx * u[1] + sy * v[1] - wv[1];
        packetDirs[3 * n + 2] = sx * u[2] + sy * v[2] - wv[2];
        packetT[n++] = Infinity;
      }
    }
    this.bvh!.intersectPacket(this.eye[0], this.eye[1], this.eye[2], packetDirs, n, packetT, packetTri);
    n = 0;
    for (let y = y0; y < ye; y++) {
      for (let x = x0; x < xe; x++) {
        // The pixel's first intersect call (its camera ray) takes the packet's mesh hit.
        preTri = packetTri[n]!;
        preT = packetT[n++]!;
        preUse = true;
        this.writePixel(b, x, y, this.tracePixel(x, y, w, h));
        preUse = false;
      }
    }
  }

  /** One block's colour into the band (and the accumulator at step 1). */
  private writePixel(b: BandJob, x: number, y: number, c: V3): void {
    const { w, step, pass, acc } = b;
    let r = c[0];
    let g = c[1];
    let bl = c[2];
    // A NaN sample enters the sums as 0, so it cannot spread to later passes.
    if (acc !== null && step === 1) {
      const a = (y * w + x) * 3;
      if (pass === 0) {
        acc[a] = r > 0 ? r : 0;
        acc[a + 1] = g > 0 ? g : 0;
        acc[a + 2] = bl > 0 ? bl : 0;
      } else {
        const inv = 1 / (pass + 1);
        const sr = acc[a]! + (r > 0 ? r : 0);
        const sg = acc[a + 1]! + (g > 0 ? g : 0);
        const sb = acc[a + 2]! + (bl > 0 ? bl : 0);
        acc[a] = sr;
        acc[a + 1] = sg;
        acc[a + 2] = sb;
        r = sr * inv;
        g = sg * inv;
        bl = sb * inv;
      }
    }
    fillBlock(b, x, y, toByte(r), toByte(g), toByte(bl));
  }
}

/** Side of a camera-ray packet (4 × 4 rays: the benchmark's fastest). */
const PACKET = 4;
const packetDirs = new Float64Array(3 * PACKET * PACKET);
const packetT = new Float64Array(PACKET * PACKET);
const packetTri = new Int32Array(PACKET * PACKET);
// The packet's mesh hit for the next intersect call (a pixel's camera ray), when preUse.
let preUse = false;
let preT = 0;
let preTri = -1;

/** One band of rows to render (see RayTracer.renderBand). */
export interface BandJob {
  w: number;
  h: number;
  y0: number;
  y1: number;
  /** The bytes the band goes to, starting at row originRow. */
  rgba: Uint8ClampedArray;
  originRow: number;
  /** Block size: 1 ray per step × step pixels. */
  step: number;
  /** 0: the first image; k ≥ 1: the (k + 1)-th sample of each pixel, averaged in acc. */
  pass: number;
  /** Linear colour sums of the whole image (3 floats per pixel), or null. */
  acc: Float32Array | null;
}

const never = (): boolean => false;

function fillBlock(b: BandJob, x: number, y: number, R: number, G: number, B: number): void {
  const { w, y1, step, rgba, originRow } = b;
  const ye = Math.min(y1, y + step);
  const xe = Math.min(w, x + step);
  for (let yy = y; yy < ye; yy++) {
    for (let xx = x; xx < xe; xx++) {
      const k = ((yy - originRow) * w + xx) * 4;
      rgba[k] = R;
      rgba[k + 1] = G;
      rgba[k + 2] = B;
      rgba[k + 3] = 255;
    }
  }
}

/** The radical inverse of i in base b: a low-discrepancy sequence in (0, 1). */
function halton(i: number, b: number): number {
  let f = 1;
  let r = 0;
  let n = i;
  while (n > 0) {
    f /= b;
    r += f * (n % b);
    n = Math.floor(n / b);
  }
  return r;
}

/** Linear 0…1 to a byte with gamma 2.2 (a NaN becomes 0, so no NaN pixel is ever drawn). */
export function toByte(v: number): number {
  if (!(v > 0)) return 0;
  if (v >= 1) return 255;
  return Math.round(255 * Math.pow(v, 1 / 2.2));
}

function now(): number {
  return typeof performance !== 'undefined' ? performance.now() : Date.now();
}

function norm(a: V3): V3 {
  const l = Math.hypot(a[0], a[1], a[2]);
  if (!(l > 0))
    throw new RangeError('the camera needs distinct eye and target and an up vector off the view direction');
  return [a[0] / l, a[1] / l, a[2] / l];
}

function crossV(a: V3, b: V3): V3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
