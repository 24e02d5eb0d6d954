// What the VR chapter's views share: the top view of eyes and frusta (angle arcs with their numbers, a coarser
// grid), the side column's controls with a reset button, and a titled panel.
import { canvasFont, FigureSurface, type Ink } from '../../render/surface';
import type { ParamTable, ParamValues } from '../../services/params';
import { ParamControls } from './controls';
import { h, type Child } from './dom';
import { Plot2D } from './plot2d';

/** A top view: x across, depth up the canvas; grid lines every `gridStep` world units. */
export class VrTopView extends Plot2D {
  constructor(
    label: string,
    help: string,
    x0: number,
    x1: number,
    y0: number,
    y1: number,
    private readonly gridStep = 1,
  ) {
    super(label, help, x0, x1, y0, y1);
  }

  protected override unitGrid(g: CanvasRenderingContext2D): void {
    const m = this.map;
    const s = this.gridStep;
    g.beginPath();
    for (let x = Math.ceil(m.x0 / s) * s; x <= m.x1; x += s) {
      g.moveTo(this.toX(x), this.toY(m.y0));
      g.lineTo(this.toX(x), this.toY(m.y1));
    }
    for (let y = Math.ceil(m.y0 / s) * s; y <= m.y1; y += s) {
      g.moveTo(this.toX(m.x0), this.toY(y));
      g.lineTo(this.toX(m.x1), this.toY(y));
    }
    g.stroke();
  }

  /**
   * An angle at world point `c` between the directions `a0` and `a1` (azimuths in radians from straight ahead,
   * i.e. from +y, positive to the right), as an arc of `r` CSS pixels, and its `label` beyond the arc's middle.
   */
  angle(
    c: readonly number[],
    r: number,
    a0: number,
    a1: number,
    ink: Ink,
    label = '',
    dr = 14,
    labelInk: Ink = ink,
  ): void {
    const g = this.ctx;
    if (g === null) return;
    const cx = this.sx(c[0] ?? 0);
    const cy = this.sy(c[1] ?? 0);
    // Azimuth φ points along (sin φ, cos φ) in the world, y up: on the canvas (y down) that is the angle φ − π/2.
    const lo = Math.min(a0, a1);
    const hi = Math.max(a0, a1);
    g.strokeStyle = this.frameInk(ink);
    g.lineWidth = 1.5;
    g.beginPath();
    g.arc(cx, cy, r, lo - Math.PI / 2, hi - Math.PI / 2);
    g.stroke();
    if (label === '') return;
    const mid = (lo + hi) / 2;
    const pal = this.palette;
    if (pal !== null) g.font = canvasFont(pal, 13, '600');
    g.fillStyle = this.frameInk(labelInk);
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    g.fillText(label, cx + Math.sin(mid) * (r + dr), cy - Math.cos(mid) * (r + dr));
    g.textAlign = 'start';
    g.textBaseline = 'alphabetic';
  }
}

/** What the controls dispatch: new values, or reset. */
export type SetOrReset<S> = { type: 'set'; values: Partial<S> } | { type: 'reset' };

/**
 * The parameter controls of a table with a reset button under them: labels are `t(key)`, the button's
 * `t('reset')`; choices are labelled by `choiceLabel`, 'keyed' for `t('key.choice')` (their own names when absent).
 */
export function controlsWithReset<T extends ParamTable>(
  table: T,
  io: { dispatch(a: SetOrReset<ParamValues<T>>): void; state(): ParamValues<T> },
  t: (key: string) => string,
  choiceLabel?: ((key: string, choice: string) => string) | 'keyed',
): { controls: ParamControls<T>; el: HTMLElement } {
  const controls = new ParamControls(
    table,
    t,
    io.state(),
    (key, value) => io.dispatch({ type: 'set', values: { [key]: value } as Partial<ParamValues<T>> }),
    choiceLabel === 'keyed' ? (key, c) => t(`${key}.${c}`) : choiceLabel,
  );
  const resetBtn = h('button', { type: 'button', class: 'secondary' }, t('reset'));
  resetBtn.addEventListener('click', () => io.dispatch({ type: 'reset' }));
  return { controls, el: h('div', {}, controls.el, h('div', { class: 'button-row' }, resetBtn)) };
}

/** A picture without handles on the figure surface: its label, class, PNG name and how it redraws. */
export function pictureSurface(
  label: string,
  className: string,
  png: string,
  redraw: () => void,
): FigureSurface {
  return new FigureSurface({
    label,
    className,
    png: () => png,
    toCss: () => null,
    fromCss: () => null,
    redraw,
  });
}

/**
 * A picture as a part of a column: keeps what it last drew (the view model and the state) so that the surface
 * can draw it again on a resize or a theme change (`redraw`), and forgets it when derive failed.
 */
export function heldPicture<V, S>(surface: FigureSurface, draw: (v: V, s: S) => void) {
  let shown: { v: V; s: S } | null = null;
  return {
    redraw(): void {
      if (shown !== null) draw(shown.v, shown.s);
    },
    render(v: V, s: S): void {
      shown = { v, s };
      draw(v, s);
    },
    fail(): void {
      shown = null;
    },
    destroy: (): void => surface.destroy(),
  };
}

/** A side panel: a region named by its heading. */
export function panel(title: string, ...children: Child[]): HTMLElement {
  return h('section', { class: 'panel', 'aria-label': title }, h('h3', {}, title), ...children);
}
