// Hash routes: "#/chapter/widget?query". The path is matched against the known routes only.

export interface Location {
  /** Normalised path such as "/raster/images"; "/" is home. */
  path: string;
  /** The query part after "?", without the "?". */
  query: string;
}

const PATH = /^\/[a-z0-9/-]{0,80}$/;

/** Splits a location hash into path and query; anything odd becomes an unmatched path. Never throws. */
export function parseHash(hash: string): Location {
  let h = hash.startsWith('#') ? hash.slice(1) : hash;
  if (h === '') h = '/';
  const q = h.indexOf('?');
  let path = q < 0 ? h : h.slice(0, q);
  const query = q < 0 ? '' : h.slice(q + 1);
  if (path.length > 1 && path.endsWith('/')) path = path.slice(0, -1);
  if (!PATH.test(path)) path = '/?'; // matches no route; the shell shows "not found"
  return { path, query };
}

export function formatHash(path: string, query: string): string {
  return `#${path}${query === '' ? '' : `?${query}`}`;
}
