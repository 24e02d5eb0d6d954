// Text with sub- and superscripts as DOM nodes ("k_a" → k<sub>a</sub>), for exercise texts that come as plain
// strings with the usual "_" and "^" marks (quiz/subscripts richText); no HTML strings. The catalogues' strict
// `_{…}` marks go through kit/richtext, which builds its nodes here too.
import { richText, type Rich } from '../../quiz/subscripts';
import { h } from './dom';

/** DOM nodes for parsed parts: each sub- or superscript a <sub>/<sup> element holding its own parts. */
export function nodes(parts: readonly Rich[]): Node[] {
  return parts.map((p) =>
    typeof p === 'string'
      ? document.createTextNode(p)
      : 'sub' in p
        ? h('sub', {}, ...nodes(p.sub))
        : h('sup', {}, ...nodes(p.sup)),
  );
}

/** The nodes for `text`, its "_x" and "^x" written as <sub>/<sup>. */
export function rich(text: string): Node[] {
  return nodes(richText(text));
}
