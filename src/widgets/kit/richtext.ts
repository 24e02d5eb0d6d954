// Plain-text labels with real subscripts and superscripts: "k_{ambient}" and "x^{n_{s}}" become <sub>/<sup>
// elements instead of a raw "_" or "^" on screen (labels that are whole formulas use KaTeX instead).
import { h } from './dom';

/** `_{…}` or `^{…}` with no braces inside, innermost first (so nested marks work from the inside out). */
const MARK = /([_^])\{([^{}]*)\}/;

/** The nodes of `text` with every `_{…}` as <sub> and every `^{…}` as <sup> (nesting allowed). */
export function rich(text: string): (string | HTMLElement)[] {
  const out: (string | HTMLElement)[] = [];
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
    out.push(h(rest[i] === '_' ? 'sub' : 'sup', {}, ...rich(rest.slice(i + 2, end))));
    rest = rest.slice(end + 1);
  }
  if (rest !== '') out.push(rest);
  return out;
}

/** The text a screen reader gets for a marked-up label (for aria-label): the marks dropped, their text kept. */
export function plain(text: string): string {
  let s = text;
  while (MARK.test(s)) s = s.replace(MARK, '$2');
  return s;
}

/**
 * The spoken form of a marked-up sentence (for live regions): a subscript is read after a space ("E_{AB} = 3" →
 * "E AB = 3", "L_{d}" → "L d"), a superscript's text is kept as plain() keeps it.
 */
export function spoken(text: string): string {
  let s = text;
  while (MARK.test(s))
    s = s.replace(MARK, (_m, mark: string, inner: string) => (mark === '_' ? ` ${inner}` : inner));
  return s;
}
