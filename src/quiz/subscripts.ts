// Sub- and superscripts in texts: "k_a", "x_inters", "max(0, r·v)^n_s" are written as the symbols they stand
// for (HTML <sub>/<sup>) instead of showing the raw "_" and "^". Two readings: richText for exercise texts
// (a bare mark after a symbol counts), bracedText for the message catalogues (only `_{…}`, `^{…}`). Pure: the
// views (kit/rich) and the Moodle export turn the parts into DOM nodes or HTML.

/** A piece of text: plain, or a subscript/superscript holding pieces of its own. */
export type Rich = string | { sub: Rich[] } | { sup: Rich[] };

// A symbol character before the mark, then the script: {…}, a word (letters, digits, Greek), or a signed number.
const SCRIPT = /([\p{L}\p{N})\]′'])([_^])(\{[^{}]*\}|[-−]?\d+(?:\.\d+)?|[\p{L}\p{N}]+(?:_[\p{L}\p{N}]+)?)/u;

/** Splits `text` into plain runs and scripts; text without a script comes back as one string. */
export function richText(text: string): Rich[] {
  const out: Rich[] = [];
  let rest = text;
  for (;;) {
    const m = SCRIPT.exec(rest);
    if (m === null) break;
    const [whole, before = '', mark, body = ''] = m;
    const head = rest.slice(0, m.index) + before;
    if (head !== '') out.push(head);
    const inner = body.startsWith('{') ? body.slice(1, -1) : body;
    // A script may carry a script of its own (n_s in ^n_s).
    const parts = richText(inner);
    out.push(mark === '_' ? { sub: parts } : { sup: parts });
    rest = rest.slice(m.index + whole.length);
  }
  if (rest !== '') out.push(rest);
  return merge(out);
}

/**
 * The strict form the message catalogues use: only `_{…}` and `^{…}` are marks (nested ones too), so a bare
 * "_" (a constant like GL_LESS, a file name) stays text. Text without a mark comes back as one string.
 */
export function bracedText(text: string): Rich[] {
  const out: Rich[] = [];
  let rest = text;
  for (;;) {
    const i = rest.search(/[_^]\{/);
    if (i < 0) break;
    // The matching closing brace of the mark starting at i.
    let depth = 0;
    let end = -1;
    for (let k = i + 1; k < rest.length; k++) {
      if (rest[k] === '{') depth++;
      else if (rest[k] === '}' && --depth === 0) {
        end = k;
        break;
      }
    }
    if (end < 0) break;
    if (i > 0) out.push(rest.slice(0, i));
    const parts = bracedText(rest.slice(i + 2, end));
    out.push(rest[i] === '_' ? { sub: parts } : { sup: parts });
    rest = rest.slice(end + 1);
  }
  if (rest !== '') out.push(rest);
  return out;
}

function merge(parts: Rich[]): Rich[] {
  const out: Rich[] = [];
  for (const p of parts) {
    const last = out[out.length - 1];
    if (typeof p === 'string' && typeof last === 'string') out[out.length - 1] = last + p;
    else out.push(p);
  }
  return out;
}

/** The parts as HTML, each plain run escaped by `escape` (for the Moodle export). */
export function richHtml(text: string, escape: (s: string) => string): string {
  const html = (parts: Rich[]): string =>
    parts
      .map((p) =>
        typeof p === 'string'
          ? escape(p)
          : 'sub' in p
            ? `<sub>${html(p.sub)}</sub>`
            : `<sup>${html(p.sup)}</sup>`,
      )
      .join('');
  return html(richText(text));
}

/** The text as it is read out (live regions): a script's content after a space, without the marks ("y_scan" → "y scan"). */
export function plainText(text: string): string {
  const flat = (parts: Rich[]): string =>
    parts.map((p) => (typeof p === 'string' ? p : ` ${flat('sub' in p ? p.sub : p.sup)}`)).join('');
  return flat(richText(text));
}
