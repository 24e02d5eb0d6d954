// Plain-text labels with real subscripts and superscripts: "k_{ambient}" and "x^{n_{s}}" become <sub>/<sup>
// elements instead of a raw "_" or "^" on screen (labels that are whole formulas use KaTeX instead).
import { bracedText } from '../../quiz/subscripts';
import { nodes } from './rich';

/** `_{…}` or `^{…}` with no braces inside, innermost first (so nested marks work from the inside out). */
const MARK = /([_^])\{([^{}]*)\}/;

/** The nodes of `text` with every `_{…}` as <sub> and every `^{…}` as <sup> (nesting allowed). */
export function rich(text: string): Node[] {
  return nodes(bracedText(text));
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
