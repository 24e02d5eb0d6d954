// The tone-mapping widgets' shared model parts: the HDR source (built-in or a loaded .hdr or .exr file), the probe
// pixel and numbers across many decades as text and TeX.
import { hdrStats, readEXR, readRGBE, type HdrImage, type HdrStats } from '../../core';
import { builtinImage, fitFileImage, HDR_SOURCES, type HdrSource } from '../../render/hdrsources';
import { choice, int, num, type ParamTable, type ParamValues } from '../../services/params';
import type { WidgetModel } from './runtime';
import { hdrMsg } from './hdr-messages';

/** The parameters every tone-mapping widget has: the source, the room's sun and the probe (u right, v up). */
export const sourceParams = {
  source: choice(HDR_SOURCES, 'room', 'source'),
  sun: int(1, 0, 3, 'sun'),
  pu: num(0.5, 0, 1, 'pu', 0.005),
  pv: num(0.3, 0, 1, 'pv', 0.005),
} as const;

export interface LoadedFile {
  name: string;
  img: HdrImage;
}

/** What a widget's state holds about its source beside the link's parameters. */
export interface SourceState {
  source: HdrSource;
  sun: number;
  pu: number;
  pv: number;
  file: LoadedFile | null;
  /** The last sentence about the file (loaded, scaled, failed, none yet), '' for none. */
  fileNote: string;
  fileFailed: boolean;
}

/**
 * A file for the state: a Radiance .hdr file's bytes (read by the reducer), or a file decoded before the reducer
 * sees it (OpenEXR, whose reader is asynchronous): its image or what went wrong.
 */
export type SourceAction =
  | { type: 'file'; name: string; bytes: Uint8Array }
  | { type: 'decoded'; name: string; image: HdrImage | Error }
  | { type: 'reading'; name: string };

/** Whether a file goes to the OpenEXR reader: its magic number 76 2f 31 01, or a name ending in .exr. */
export function isExrFile(name: string, b: Uint8Array): boolean {
  return (b[0] === 0x76 && b[1] === 0x2f && b[2] === 0x31 && b[3] === 0x01) || /\.exr$/i.test(name);
}

/**
 * The action for a file the user chose: OpenEXR (see isExrFile) is decoded here,
 * anything else goes to the reducer as bytes for the .hdr reader. Never rejects.
 */
export async function fileAction(name: string, bytes: Uint8Array): Promise<SourceAction> {
  if (!isExrFile(name, bytes)) return { type: 'file', name, bytes };
  try {
    return { type: 'decoded', name, image: await readEXR(bytes) };
  } catch (e) {
    return { type: 'decoded', name, image: e instanceof Error ? e : new Error(String(e)) };
  }
}

/** The state's source fields for link values (a link asking for 'file' has no file yet: the room, with a note). */
export function initSource(v: { source: HdrSource; sun: number; pu: number; pv: number }): SourceState {
  const noFile = v.source === 'file';
  return {
    source: noFile ? 'room' : v.source,
    sun: v.sun,
    pu: v.pu,
    pv: v.pv,
    file: null,
    fileNote: noFile ? hdrMsg.t('noFile') : '',
    fileFailed: false,
  };
}

const shortName = (name: string): string => (name.length > 80 ? `${name.slice(0, 77)}…` : name);

/** Reads a file into the state: parsed, scaled down when larger than 2048², or refused with the previous image kept. */
function loadFile<S extends SourceState>(s: S, name: string, read: () => HdrImage): S {
  const short = shortName(name);
  try {
    const raw = read();
    const { img, scaledFrom } = fitFileImage(raw);
    hdrStats(img.data); // throws for a negative or non-finite pixel
    const fileNote =
      scaledFrom === null
        ? hdrMsg.t('fileLoaded', { name: short, w: img.width, h: img.height })
        : hdrMsg.t('fileScaled', {
            name: short,
            W: scaledFrom[0],
            H: scaledFrom[1],
            w: img.width,
            h: img.height,
          });
    return { ...s, source: 'file', file: { name: short, img }, fileNote, fileFailed: false };
  } catch (e) {
    const reason = e instanceof Error ? e.message : String(e);
    return { ...s, fileNote: hdrMsg.t('fileFailed', { name: short, reason }), fileFailed: true };
  }
}

/** A choice of source: 'file' only once a file is loaded (otherwise the state stays as it is). */
function setSource<S extends SourceState>(s: S, source: HdrSource): S {
  if (source === 'file' && s.file === null) return { ...s, fileNote: hdrMsg.t('noFile') };
  return { ...s, source, fileNote: source === 'file' ? s.fileNote : s.fileFailed ? s.fileNote : '' };
}

/** The image the state shows. */
export function sourceImage(s: SourceState): HdrImage {
  if (s.source === 'file' && s.file !== null) return s.file.img;
  return builtinImage(s.source === 'file' ? 'room' : s.source, s.sun);
}

const statsCache = new WeakMap<HdrImage, HdrStats>();

/** The image's luminance statistics (kept per image). */
export function statsOf(img: HdrImage): HdrStats {
  let st = statsCache.get(img);
  if (st === undefined) {
    st = hdrStats(img.data);
    statsCache.set(img, st);
  }
  return st;
}

/** The probe's pixel: x right, y down from the top row (as the image is stored). */
export function probePixel(img: HdrImage, pu: number, pv: number): { x: number; y: number; i: number } {
  const x = Math.min(img.width - 1, Math.max(0, Math.floor(pu * img.width)));
  const y = Math.min(img.height - 1, Math.max(0, Math.floor((1 - pv) * img.height)));
  return { x, y, i: y * img.width + x };
}

/** The probe's linear radiance (R, G, B). */
export function probeRgb(img: HdrImage, i: number): [number, number, number] {
  return [img.data[3 * i] ?? 0, img.data[3 * i + 1] ?? 0, img.data[3 * i + 2] ?? 0];
}

// Numbers across many decades (text and TeX) are services/tex's; the tone-mapping views import them from here.
export { sig, texSig } from '../../services/tex';

/** The actions every tone-mapping widget has: fields of its link (P), the probe, a file. */
export type HdrAction<P> =
  { type: 'set'; values: Partial<P> } | { type: 'probe'; u: number; v: number } | SourceAction;

/** Per field of the state, how a value is brought into its range and step. */
export type Coercers<S> = { readonly [K in keyof S]?: (v: S[K]) => S[K] };

/** A value coerced into its spec's range and rounded to `digits` decimals. */
export function rounded(spec: { coerce(v: number): number }, digits: number): (v: number) => number {
  const f = 10 ** digits;
  return (v) => Math.round(spec.coerce(v) * f) / f;
}

/** The state with each listed field coerced; the same object when nothing changed. */
function coerceFields<S extends object>(s: S, fields: Coercers<S>): S {
  let out: S | null = null;
  for (const k of Object.keys(fields) as (keyof S)[]) {
    const c = fields[k];
    if (c === undefined) continue;
    const v = c(s[k]);
    if (v !== s[k]) (out ??= { ...s })[k] = v;
  }
  return out ?? s;
}

/**
 * The reducer the tone-mapping widgets share: a field change (a new source first, then the fields, coerced),
 * the probe moved, a file read. It returns the same state when nothing the widget shows has changed.
 */
export function hdrReducer<S extends SourceState, P extends { source?: HdrSource }>(
  fields: Coercers<S>,
): (s: S, a: HdrAction<P>) => S {
  const keys = Object.keys(fields) as (keyof S)[];
  const coerce = (s: S): S => coerceFields(s, fields);
  return (s, a) => {
    let next: S;
    switch (a.type) {
      case 'set': {
        const { source, ...rest } = a.values;
        const base = source !== undefined ? setSource(s, sourceParams.source.coerce(source)) : s;
        next = coerce({ ...base, ...rest });
        break;
      }
      case 'probe':
        next = coerce({ ...s, pu: a.u, pv: a.v });
        break;
      case 'file':
        next = loadFile(s, a.name, () => readRGBE(a.bytes));
        break;
      case 'reading':
        next = { ...s, fileNote: hdrMsg.t('fileReading', { name: shortName(a.name) }), fileFailed: false };
        break;
      case 'decoded': {
        const { image } = a;
        next = loadFile(s, a.name, () => {
          if (image instanceof Error) throw image;
          return image;
        });
        break;
      }
    }
    const same =
      keys.every((k) => next[k] === s[k]) &&
      next.source === s.source &&
      next.file === s.file &&
      next.fileNote === s.fileNote;
    return same ? s : next;
  };
}

/**
 * A tone-mapping widget's runtime model from its parts: the state is the source's fields plus the link's other
 * values (coerced by `fields`), and the link is written back from the state's fields of the same names.
 */
export function hdrModel<T extends ParamTable & typeof sourceParams, S extends SourceState, V>(
  params: T,
  fields: Coercers<S>,
  reduce: (s: S, a: HdrAction<ParamValues<T>>) => S,
  derive: (s: S) => V,
  presenter: NoInfer<WidgetModel<T, S, HdrAction<ParamValues<T>>, V>['presenter']>,
): WidgetModel<T, S, HdrAction<ParamValues<T>>, V> {
  const names = Object.keys(params) as (keyof ParamValues<T> & keyof S)[];
  return {
    params,
    init: (v) => {
      const { source, sun, pu, pv } = v as unknown as Parameters<typeof initSource>[0];
      return coerceFields({ ...v, ...initSource({ source, sun, pu, pv }) } as unknown as S, fields);
    },
    reduce,
    toParams: (s) => Object.fromEntries(names.map((k) => [k, s[k]])) as ParamValues<T>,
    derive,
    ...(presenter === undefined ? {} : { presenter }),
  };
}
