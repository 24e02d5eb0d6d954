// A focusable, draggable handle over any positioned element: pointer drags (mouse, touch, pen) and arrow keys.
import { h } from './dom';

export interface DragHandleOptions {
  /** The accessible name (updated with `setLabel`). */
  label: string;
  /** Id of an element that explains the keys (aria-describedby). */
  describedBy?: string;
  /** A drag: the pointer's position as fractions (0..1) of the container's width and height, y down. */
  onDrag: (fx: number, fy: number) => void;
  /** An arrow key: dx, dy in {−1, 0, 1} (dy = +1 is up), big with Shift. */
  onKey: (dx: number, dy: number, big: boolean) => void;
  /** Extra class (the look: 'grid-handle' plus this). */
  className?: string;
}

export class DragHandle {
  readonly el: HTMLButtonElement;

  constructor(
    private readonly container: HTMLElement,
    opts: DragHandleOptions,
  ) {
    this.el = h('button', {
      type: 'button',
      class: `grid-handle drag-handle ${opts.className ?? ''}`.trim(),
      'aria-label': opts.label,
      'aria-describedby': opts.describedBy,
    });
    container.append(this.el);
    this.el.addEventListener('keydown', (e) => {
      const d: Record<string, [number, number]> = {
        ArrowLeft: [-1, 0],
        ArrowRight: [1, 0],
        ArrowUp: [0, 1],
        ArrowDown: [0, -1],
      };
      const m = Object.hasOwn(d, e.key) ? d[e.key] : undefined;
      if (m === undefined) return;
      e.preventDefault();
      e.stopPropagation();
      opts.onKey(m[0], m[1], e.shiftKey);
    });
    let dragging = false;
    this.el.addEventListener('pointerdown', (e) => {
      dragging = true;
      this.el.setPointerCapture(e.pointerId);
      this.el.focus();
      e.preventDefault();
    });
    this.el.addEventListener('pointermove', (e) => {
      if (!dragging) return;
      const r = this.container.getBoundingClientRect();
      if (r.width <= 0 || r.height <= 0) return;
      opts.onDrag((e.clientX - r.left) / r.width, (e.clientY - r.top) / r.height);
    });
    const end = (): void => {
      dragging = false;
    };
    this.el.addEventListener('pointerup', end);
    this.el.addEventListener('pointercancel', end);
  }

  /** Places the handle's centre at fractions of the container (clamped to it). */
  place(fx: number, fy: number): void {
    const c = (v: number): number => (Number.isFinite(v) ? Math.max(0, Math.min(1, v)) : 0.5);
    this.el.style.left = `${(c(fx) * 100).toFixed(3)}%`;
    this.el.style.top = `${(c(fy) * 100).toFixed(3)}%`;
  }

  setLabel(label: string): void {
    if (this.el.getAttribute('aria-label') !== label) this.el.setAttribute('aria-label', label);
  }
}
