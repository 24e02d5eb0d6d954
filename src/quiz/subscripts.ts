// Sub- and superscripts in exercise texts: "k_a", "x_inters", "max(0, r·v)^n_s" are written as the symbols
// they stand for (HTML <sub>/<sup>) instead of showing the raw "_" and "^". Pure: the views and the Moodle
// export turn the parts into DOM nodes or HTML.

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
