// Text with sub- and superscripts as DOM nodes ("k_a" → k<sub>a</sub>), for labels and texts that come as plain
// strings with the usual "_" and "^" marks (exercise texts); no HTML strings.
import { richText, type Rich } from '../../quiz/subscripts';
import { h } from './dom';

function nodes(parts: readonly Rich[]): Node[] {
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
