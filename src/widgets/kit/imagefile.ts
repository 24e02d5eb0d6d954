// "Your own image" for the texture widgets: a file field and a drop target that decode a PNG, JPEG or WebP with
// createImageBitmap (nothing leaves the browser), scale it down to at most 1024 × 1024 and hand it over as a
// float RGB texture; anything that is not an image, or fails to decode, gives a message and changes nothing.
import { createTexture, type Texture } from '../../core';
import { defineMessages } from '../../services/i18n';
import { h, uid } from './dom';

const MAX_IMAGE_SIDE = 1024;

const msg = defineMessages(
  {
    label: 'Eigenes Bild (PNG, JPEG, WebP; hierher ziehen oder wählen)',
    loaded: 'Eigenes Bild „{name}“ geladen ({w}×{h}).',
    scaled: 'Eigenes Bild „{name}“ von {W}×{H} auf {w}×{h} verkleinert (höchstens 1024×1024) und geladen.',
    notImage: '„{name}“ ist kein Bild (PNG, JPEG oder WebP): die bisherige Textur bleibt.',
    failed: '„{name}“ ließ sich nicht als Bild lesen: die bisherige Textur bleibt.',
    back: 'Wieder das Muster verwenden',
    local: 'Das Bild bleibt im Browser; es wird nirgendwohin hochgeladen.',
  },
  {
    label: 'Your own image (PNG, JPEG, WebP; drop it here or choose)',
    loaded: 'Own image “{name}” loaded ({w}×{h}).',
    scaled: 'Own image “{name}” scaled down from {W}×{H} to {w}×{h} (at most 1024×1024) and loaded.',
    notImage: '“{name}” is not an image (PNG, JPEG or WebP): the previous texture stays.',
    failed: '“{name}” could not be read as an image: the previous texture stays.',
    back: 'Use the pattern again',
    local: 'The image stays in the browser; it is not uploaded anywhere.',
  },
);

/** The size an image of W × H gets: scaled down (aspect kept) so that neither side exceeds `max`. */
export function fitSize(
  W: number,
  H: number,
  max = MAX_IMAGE_SIDE,
): { w: number; h: number; scaled: boolean } {
  const s = Math.min(1, max / Math.max(W, H));
  return { w: Math.max(1, Math.round(W * s)), h: Math.max(1, Math.round(H * s)), scaled: s < 1 };
}

/** RGBA bytes (ImageData's order, top row first) as a float RGB texture with row 0 at v = 0 (the bottom). */
export function rgbaToTexture(w: number, h: number, rgba: ArrayLike<number>): Texture {
  const data = new Float32Array(w * h * 3);
  for (let y = 0; y < h; y++) {
    const src = (h - 1 - y) * w;
    for (let x = 0; x < w; x++) {
      const o = (src + x) * 4;
      const d = (y * w + x) * 3;
      data[d] = (rgba[o] ?? 0) / 255;
      data[d + 1] = (rgba[o + 1] ?? 0) / 255;
      data[d + 2] = (rgba[o + 2] ?? 0) / 255;
    }
  }
  return createTexture(w, h, 3, data);
}

const TYPES = ['image/png', 'image/jpeg', 'image/webp'];

/** The file field, the drop target and the status line; `onImage(null)` means back to the pattern. */
export class ImagePicker {
  readonly el: HTMLElement;
  private readonly status: HTMLElement;
  private readonly back: HTMLButtonElement;
  private busy = 0;

  constructor(
    private readonly onImage: (tex: Texture | null, name: string) => void,
    dropTarget?: HTMLElement,
  ) {
    const id = uid('img');
    const input = h('input', { type: 'file', id, accept: TYPES.join(','), class: 'image-file' });
    this.status = h('p', { class: 'image-status', role: 'status' });
    this.back = h('button', { type: 'button', class: 'secondary', hidden: true }, msg.t('back'));
    this.back.addEventListener('click', () => {
      this.back.hidden = true;
      this.status.textContent = '';
      this.onImage(null, '');
    });
    input.addEventListener('change', () => {
      const f = input.files?.[0];
      if (f !== undefined) void this.read(f);
      input.value = '';
    });
    this.el = h(
      'div',
      { class: 'image-picker' },
      h('label', { for: id }, msg.t('label')),
      input,
      this.back,
      this.status,
      h('p', { class: 'hint' }, msg.t('local')),
    );
    for (const target of [this.el, dropTarget]) {
      if (target === undefined) continue;
      target.addEventListener('dragover', (e) => {
        e.preventDefault();
        target.classList.add('image-drop');
      });
      target.addEventListener('dragleave', () => target.classList.remove('image-drop'));
      target.addEventListener('drop', (e) => {
        e.preventDefault();
        target.classList.remove('image-drop');
        const f = e.dataTransfer?.files[0];
        if (f !== undefined) void this.read(f);
      });
    }
  }

  private problem(text: string): void {
    this.status.textContent = text;
    this.status.classList.add('image-error');
  }

  /** Decodes, scales down and hands over one file (a later file wins over one still decoding). */
  async read(file: File): Promise<void> {
    const ticket = ++this.busy;
    const name = file.name;
    if (!TYPES.includes(file.type)) return this.problem(msg.t('notImage', { name }));
    let bitmap: ImageBitmap;
    try {
      bitmap = await createImageBitmap(file);
    } catch {
      return this.problem(msg.t('failed', { name }));
    }
    if (ticket !== this.busy) return bitmap.close();
    const { w, h: hh, scaled } = fitSize(bitmap.width, bitmap.height);
    const canvas = document.createElement('canvas');
    canvas.width = w;
    canvas.height = hh;
    const ctx = canvas.getContext('2d');
    if (ctx === null) return this.problem(msg.t('failed', { name }));
    ctx.drawImage(bitmap, 0, 0, w, hh);
    const W = bitmap.width;
    const H = bitmap.height;
    bitmap.close();
    const tex = rgbaToTexture(w, hh, ctx.getImageData(0, 0, w, hh).data);
    this.status.classList.remove('image-error');
    this.status.textContent = scaled
      ? msg.t('scaled', { name, W, H, w, h: hh })
      : msg.t('loaded', { name, w, h: hh });
    this.back.hidden = false;
    this.onImage(tex, name);
  }
}
