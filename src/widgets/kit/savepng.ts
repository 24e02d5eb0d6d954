// "Save as PNG" for a canvas: a button that downloads the canvas' current picture.
import { h } from './dom';
import { shellMsg } from '../../services/messages';

export function savePngButton(canvas: HTMLCanvasElement, filename: () => string): HTMLButtonElement {
  const b = h('button', { type: 'button', class: 'secondary' }, shellMsg.t('savePng'));
  b.addEventListener('click', () => {
    canvas.toBlob((blob) => {
      if (blob === null) return;
      const url = URL.createObjectURL(blob);
      const a = h('a', { href: url, download: filename() });
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 1000);
    }, 'image/png');
  });
  return b;
}
