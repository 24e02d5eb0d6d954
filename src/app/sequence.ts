// Lecture sequences: a list of widget setups (their deep links) with a note each, stepped through on the
// projector. Pure: parsing (files and links are untrusted), editing and the way through, tested without a DOM.
import { parseHash } from './router';

/** One setup: the widget's deep link (a hash such as "#/raster/bresenham?x0=1"), a note, a small picture. */
export interface SequenceEntry {
  readonly link: string;
  readonly note: string;
  /** A JPEG data URL of the figure when the setup was added (for the handout); empty when there was none. */
  readonly picture: string;
}

export interface Sequence {
  readonly title: string;
  readonly entries: readonly SequenceEntry[];
}

export const EMPTY_SEQUENCE: Sequence = { title: '', entries: [] };

/** Limits that keep a hostile file or link small: entries, text lengths, picture size. */
export const LIMITS = { entries: 60, link: 2000, note: 1000, title: 200, picture: 200_000 } as const;

const PICTURE = /^data:image\/(jpeg|png|webp);base64,[A-Za-z0-9+/=]*$/;

/** Why an entry cannot be opened as it stands (shown as its notice), or null when it can. */
type EntryProblem = 'notALink' | 'unknownRoute';

/** The route check is the catalogue's; passed in so the model stays free of the chapters. */
type RouteExists = (path: string) => boolean;

export function entryProblem(e: SequenceEntry, exists: RouteExists): EntryProblem | null {
  if (!e.link.startsWith('#/')) return 'notALink';
  const loc = parseHash(e.link);
  return exists(loc.path) ? null : 'unknownRoute';
}

function text(v: unknown, max: number): string {
  return typeof v === 'string' ? v.slice(0, max) : '';
}

/**
 * A sequence from untrusted data (an imported file, a link, the store): only the known fields, strings cut
 * to their limits, links that are not app hashes kept (so the notice can say which entry is wrong) but never
 * followed anywhere else. Returns null when the data is not a sequence at all.
 */
export function parseSequence(raw: unknown): Sequence | null {
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) return null;
  const r = raw as { title?: unknown; entries?: unknown };
  if (!Array.isArray(r.entries)) return null;
  const entries: SequenceEntry[] = [];
  for (const e of r.entries.slice(0, LIMITS.entries)) {
    if (typeof e !== 'object' || e === null) continue;
    const x = e as { link?: unknown; note?: unknown; picture?: unknown };
    const link = text(x.link, LIMITS.link);
    if (link === '') continue;
    const picture = text(x.picture, LIMITS.picture);
    entries.push({ link, note: text(x.note, LIMITS.note), picture: PICTURE.test(picture) ? picture : '' });
  }
  return { title: text(r.title, LIMITS.title), entries };
}

/** The file form: pretty JSON with a format tag. */
export function sequenceToJson(s: Sequence): string {
  return JSON.stringify({ format: 'cg-companion-sequence', version: 1, ...s }, null, 2);
}

function toBase64Url(bytes: Uint8Array): string {
  let bin = '';
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(s: string): Uint8Array | null {
  if (!/^[A-Za-z0-9_-]*$/.test(s)) return null;
  try {
    const bin = atob(s.replace(/-/g, '+').replace(/_/g, '/'));
    return Uint8Array.from(bin, (c) => c.charCodeAt(0));
  } catch {
    return null;
  }
}

/** The query of the one link that carries a whole sequence (pictures left out: a link must stay short). */
export function sequenceToQuery(s: Sequence): string {
  const light = { t: s.title, e: s.entries.map((e) => [e.link, e.note]) };
  return `s=${toBase64Url(new TextEncoder().encode(JSON.stringify(light)))}`;
}

/** The sequence in a link's query, or null when there is none or it is broken. */
export function sequenceFromQuery(query: string, parse: (text: string) => unknown): Sequence | null {
  const m = /(?:^|&)s=([^&]*)/.exec(query);
  if (m === null || (m[1] ?? '').length > 40_000) return null;
  const bytes = fromBase64Url(m[1] ?? '');
  if (bytes === null) return null;
  let decoded: string;
  try {
    decoded = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    return null;
  }
  const raw = parse(decoded);
  if (typeof raw !== 'object' || raw === null) return null;
  const r = raw as { t?: unknown; e?: unknown };
  if (!Array.isArray(r.e)) return null;
  return parseSequence({
    title: r.t,
    entries: r.e.map((x: unknown) => {
      const pair: unknown[] | null = Array.isArray(x) ? (x as unknown[]) : null;
      return pair === null ? null : { link: pair[0], note: pair[1] };
    }),
  });
}

// ---- editing ----

export function addEntry(s: Sequence, e: SequenceEntry): Sequence {
  if (s.entries.length >= LIMITS.entries) return s;
  return { ...s, entries: [...s.entries, e] };
}

export function removeEntry(s: Sequence, i: number): Sequence {
  return { ...s, entries: s.entries.filter((_, k) => k !== i) };
}

/** Moves entry i by d places (−1 up, +1 down); out of range: unchanged. */
export function moveEntry(s: Sequence, i: number, d: -1 | 1): Sequence {
  const j = i + d;
  if (i < 0 || j < 0 || i >= s.entries.length || j >= s.entries.length) return s;
  const entries = [...s.entries];
  const a = entries[i];
  const b = entries[j];
  if (a === undefined || b === undefined) return s;
  entries[i] = b;
  entries[j] = a;
  return { ...s, entries };
}

export function setNote(s: Sequence, i: number, note: string): Sequence {
  return {
    ...s,
    entries: s.entries.map((e, k) => (k === i ? { ...e, note: note.slice(0, LIMITS.note) } : e)),
  };
}

// ---- the way through ----

/**
 * The entry to show after `from` going `d`, skipping entries that cannot be opened (each one skipped is
 * reported, so the shell can say so), or null at the end.
 */
export function nextEntry(
  s: Sequence,
  from: number,
  d: -1 | 1,
  exists: RouteExists,
): { index: number; skipped: number[] } | null {
  const skipped: number[] = [];
  for (let i = from + d; i >= 0 && i < s.entries.length; i += d) {
    const e = s.entries[i];
    if (e !== undefined && entryProblem(e, exists) === null) return { index: i, skipped };
    skipped.push(i);
  }
  return null;
}
