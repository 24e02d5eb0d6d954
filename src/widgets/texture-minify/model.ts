// The "minification, aliasing and the pixel footprint" model: the floor scene's parameters and a probe pixel;
// derive finds the pixel's footprint in texture space (render/texfloor: its corners and the pipeline's 2×2
// differences), λ by core mipLevel, and the level(s) each method reads there. The view renders the pictures.
import { resampleTexture, type Texture } from '../../core';
import { floorScene, pixelFootprint, type FloorScene, type PixelFootprint } from '../../render/texfloor';
import { TEX_FILTERS, type TexFilter } from '../../render/texpipe';
import { imageKey, makePattern, PATTERNS } from '../../render/textures';
import { fmt } from '../../services/i18n';
import { choice, int, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import type { WidgetModel } from '../kit/runtime';
import { msg } from './messages';

/** The pictures' size in pixels (each method and the reference). */
export const IMG_W = 160;
export const IMG_H = 100;
const SIZES = ['8', '16', '32', '64'] as const;
const ZOOMS = ['1', '2', '3'] as const;

export const params = {
  pattern: choice(PATTERNS, 'checker', 'pattern'),
  n: choice(SIZES, '16', 'size'),
  repeat: int(40, 4, 120, 'repeat'),
  height: num(1.2, 0.3, 4, 'height', 0.1),
  px: int(80, 0, IMG_W - 1, 'px'),
  py: int(60, 0, IMG_H - 1, 'py'),
  zoom: choice(ZOOMS, '2', 'zoom'),
} as const;

export type Params = ParamValues<typeof params>;
/** The parameters, and an own image (not in the link) that replaces the pattern while it is set. */
export type State = Params & { image: Texture | null };

export type Action =
  | { type: 'set'; values: Partial<Params> }
  | { type: 'pick'; x: number; y: number }
  | { type: 'image'; image: Texture | null };

const KEYS = Object.keys(params) as (keyof Params)[];

function coerce(s: State): State {
  const out = { image: s.image } as Record<string, unknown>;
  for (const k of KEYS) out[k] = (params[k].coerce as (v: unknown) => unknown)(s[k]);
  return out as State;
}

export function reduce(s: State, a: Action): State {
  let next: State;
  if (a.type === 'set')
    // Choosing a pattern puts the pattern back in place of an own image.
    next = coerce({ ...s, ...a.values, image: a.values.pattern !== undefined ? null : s.image });
  else if (a.type === 'image') next = { ...s, image: a.image };
  else next = coerce({ ...s, px: Math.floor(a.x), py: Math.floor(a.y) });
  return next.image === s.image && KEYS.every((k) => next[k] === s[k]) ? s : next;
}

/** What one method reads at the probe pixel. */
export interface MethodAt {
  filter: TexFilter;
  /** The level(s) read and the blend between them (trilinear), or one level. */
  levels: number[];
  fraction: number;
}

export interface View {
  scene: FloorScene;
  tex: Texture;
  key: string;
  px: number;
  py: number;
  zoom: number;
  fp: PixelFootprint | null;
  rho: number;
  methods: MethodAt[];
  texFootprint: string;
  say: string;
}

let cache: { key: string; scene: FloorScene; tex: Texture } | null = null;

export function derive(s: State): View {
  const n = Number(s.n);
  const key = `${s.image === null ? s.pattern : imageKey(s.image)}/${n}/${s.repeat}/${s.height}`;
  if (cache?.key !== key) {
    const tex = s.image === null ? makePattern(s.pattern, n) : resampleTexture(s.image, n, n);
    cache = { key, scene: floorScene(IMG_W, IMG_H, s.height, s.repeat), tex };
  }
  const { scene, tex } = cache;
  const fp = pixelFootprint(scene, s.px, s.py, n, n);
  const top = Math.log2(n);
  const lam = fp === null ? 0 : fp.lambda;
  const l = Math.max(0, Math.min(top, Number.isFinite(lam) ? lam : 0));
  const l0 = Math.floor(l);
  const methods: MethodAt[] = TEX_FILTERS.map((filter) =>
    filter === 'trilinear'
      ? { filter, levels: l0 < top ? [l0, l0 + 1] : [l0], fraction: l - l0 }
      : filter === 'mipmap'
        ? { filter, levels: [Math.round(l)], fraction: 0 }
        : { filter, levels: [0], fraction: 0 },
  );
  const rho = fp === null ? 0 : Math.pow(2, fp.lambda);
  const texFootprint =
    fp === null
      ? ''
      : `\\begin{aligned} \\tfrac{\\partial u}{\\partial x} &= ${texNum(fp.dudx, 4)}, \\quad \\tfrac{\\partial v}{\\partial x} = ${texNum(fp.dvdx, 4)} \\\\ ` +
        `\\tfrac{\\partial u}{\\partial y} &= ${texNum(fp.dudy, 4)}, \\quad \\tfrac{\\partial v}{\\partial y} = ${texNum(fp.dvdy, 4)} \\\\ ` +
        `\\rho &= \\max\\!\\big(\\lVert (\\tfrac{\\partial u}{\\partial x} W, \\tfrac{\\partial v}{\\partial x} H)\\rVert,\\ \\lVert (\\tfrac{\\partial u}{\\partial y} W, \\tfrac{\\partial v}{\\partial y} H)\\rVert\\big) \\\\ ` +
        `&= ${texNum(rho, 3)}\\ \\text{${msg.t('texels')}} \\\\ ` +
        `\\lambda &= \\log_2 \\rho = ${texNum(fp.lambda, 3)} \\end{aligned}`;
  const say =
    fp === null
      ? msg.t('saySky', { x: s.px, y: s.py })
      : msg.t('say', {
          x: s.px,
          y: s.py,
          u: fmt(fp.centre[0], 3),
          v: fmt(fp.centre[1], 3),
          rho: fmt(rho, 2),
          lambda: fmt(fp.lambda, 2),
          l0,
          f: fmt(l - l0, 2),
        });
  return { scene, tex, key, px: s.px, py: s.py, zoom: Number(s.zoom), fp, rho, methods, texFootprint, say };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => coerce({ ...values, image: null }),
  reduce,
  toParams: ({ image: _image, ...p }) => p,
  derive,
};
