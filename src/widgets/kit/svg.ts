// A tiny SVG element builder for diagrams and plots: attributes through setAttribute, never markup strings.

const NS = 'http://www.w3.org/2000/svg';

type SvgAttrs = Record<string, string | number | undefined>;

/** Creates an SVG element with the given attributes (undefined ones are left out) and children. */
export function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: SvgAttrs = {},
  ...children: (Node | string)[]
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(NS, tag);
  for (const [name, value] of Object.entries(attrs)) {
    if (value === undefined) continue;
    el.setAttribute(name, String(value));
  }
  for (const c of children) el.append(typeof c === 'string' ? document.createTextNode(c) : c);
  return el;
}

/** Sets several attributes of an existing SVG element (numbers rounded to 0.01 to keep the DOM small). */
export function setAttrs(el: Element, attrs: SvgAttrs): void {
  for (const [name, value] of Object.entries(attrs)) {
    if (value === undefined) el.removeAttribute(name);
    else el.setAttribute(name, typeof value === 'number' ? String(Math.round(value * 100) / 100) : value);
  }
}

/** An SVG polyline's points attribute from parallel coordinate lists. */
export function points(xs: ArrayLike<number>, ys: ArrayLike<number>): string {
  let s = '';
  for (let i = 0; i < xs.length; i++) {
    const x = xs[i] ?? 0;
    const y = ys[i] ?? 0;
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    s += `${(Math.round(x * 10) / 10).toString()},${(Math.round(y * 10) / 10).toString()} `;
  }
  return s.trim();
}
