// A tiny element builder: attributes through setAttribute, text through textContent, never HTML strings.

export type Child = Node | string | null | undefined | false;
export type Attrs = Record<string, string | number | boolean | undefined | null>;

/** Creates `<tag>` with the given attributes (false/null/undefined are left out) and children. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Attrs = {},
  ...children: Child[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [name, value] of Object.entries(attrs)) {
    if (value === undefined || value === null || value === false) continue;
    if (name === 'style') throw new Error('inline style attributes break the CSP; use classes or el.style');
    el.setAttribute(name, value === true ? '' : String(value));
  }
  append(el, ...children);
  return el;
}

function append(el: Element, ...children: Child[]): void {
  for (const c of children) {
    if (c === null || c === undefined || c === false) continue;
    el.append(typeof c === 'string' ? document.createTextNode(c) : c);
  }
}

/** Replaces all children of `el`. */
export function replace(el: Element, ...children: Child[]): void {
  el.replaceChildren();
  append(el, ...children);
}

let nextId = 0;
/** A document-unique id for label/aria wiring. */
export function uid(prefix = 'id'): string {
  nextId += 1;
  return `${prefix}-${nextId}`;
}

/** A letter or digit, an underscore, then a braced group or a run of letters and digits: the lecture's "n_y". */
const SUBSCRIPT = /([\p{L}\p{N}])_(?:\{([^{}]*)\}|([\p{L}\p{N}]+))/gu;

/**
 * A plain label with real subscripts: "Axis n_y" and "k_{ambient}" become "Axis n" + <sub>y</sub> and "k" +
 * <sub>ambient</sub>, so no raw underscore reaches the page.
 */
export function subscripted(text: string): Child[] {
  const out: Child[] = [];
  let at = 0;
  for (const m of text.matchAll(SUBSCRIPT)) {
    const start = m.index + (m[1] ?? '').length;
    out.push(text.slice(at, start), h('sub', {}, m[2] ?? m[3] ?? ''));
    at = m.index + m[0].length;
  }
  out.push(text.slice(at));
  return out.filter((c) => c !== '');
}

/** The label with every bare subscript braced ("Axis n_y" → "Axis n_{y}"), for kit/richtext's rich() and plain(). */
export function braced(text: string): string {
  return text.replace(SUBSCRIPT, (whole, base: string, _braced?: string, run?: string) =>
    run === undefined ? whole : `${base}_{${run}}`,
  );
}

/** The text a subscripted label reads as (for an aria-label): "Axis n_y" → "Axis ny". */
export function subscriptText(text: string): string {
  return text.replace(
    SUBSCRIPT,
    (_m, base: string, braced?: string, run?: string) => base + (braced ?? run ?? ''),
  );
}
