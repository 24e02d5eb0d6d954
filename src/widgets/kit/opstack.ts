// The list of an operation-stack editor: one item per factor with its fields and matrix, reordered by drag, buttons or Alt+arrows.
import { h, replace } from './dom';
import { Formula } from './formula';

/** Where the focus goes after a rebuild: an item itself or one of its arrow buttons. */
export interface StackFocus {
  index: number;
  what: 'up' | 'down' | 'item';
}

interface OpStackItem {
  li: HTMLLIElement;
  formula: Formula;
  title: HTMLElement;
}

interface OpStackOptions<Op> {
  /** The list's accessible name. */
  label: string;
  /** The text of the empty list. */
  empty: string;
  moveUp(i: number): string;
  moveDown(i: number): string;
  remove(i: number): string;
  /** The item's accessible name (i is 0-based, k the stack's length). */
  itemLabel(op: Op, i: number, k: number): string;
  /** The editing fields of one operation. */
  fields(op: Op, i: number): HTMLElement[];
  onMove(from: number, to: number, focus: StackFocus): void;
  onRemove(index: number, focus: StackFocus): void;
}

/**
 * An ordered list M1 … Mk. Rebuild it with build() after a structural change (add, remove, move, preset);
 * the view fills each item's title and formula. Pointer events serve mouse, touch and pen alike.
 */
export class OpStackList<Op> {
  readonly el: HTMLOListElement;
  items: OpStackItem[] = [];
  private drag: { from: number; to: number; pointer: number } | null = null;

  constructor(private readonly o: OpStackOptions<Op>) {
    this.el = h('ol', { class: 'op-stack', 'aria-label': o.label });
  }

  build(ops: readonly Op[], focus?: StackFocus): void {
    const o = this.o;
    const k = ops.length;
    this.items = ops.map((op, i) => {
      const title = h('span', { class: 'op-title' });
      const grip = h('span', { class: 'op-grip', 'aria-hidden': 'true' }, '⠿');
      const iconButton = (label: string, text: string, act: string, disabled: boolean): HTMLButtonElement =>
        h(
          'button',
          { type: 'button', class: 'icon', 'aria-label': label, title: label, disabled, 'data-act': act },
          text,
        );
      const up = iconButton(o.moveUp(i), '↑', 'up', i === 0);
      const down = iconButton(o.moveDown(i), '↓', 'down', i === k - 1);
      const del = iconButton(o.remove(i), '✕', 'remove', false);
      const afterRemove: StackFocus = { index: Math.min(i, k - 2), what: 'item' };
      up.addEventListener('click', () => o.onMove(i, i - 1, { index: i - 1, what: 'up' }));
      down.addEventListener('click', () => o.onMove(i, i + 1, { index: i + 1, what: 'down' }));
      del.addEventListener('click', () => o.onRemove(i, afterRemove));
      const formula = new Formula('', true, `M${i + 1}`);
      const li = h(
        'li',
        { class: 'op-item', tabindex: 0, 'data-index': i },
        h('div', { class: 'op-head' }, grip, title, h('span', { class: 'op-buttons' }, up, down, del)),
        h('div', { class: 'op-fields' }, ...o.fields(op, i)),
        formula.el,
      );
      li.setAttribute('aria-label', o.itemLabel(op, i, k));
      li.addEventListener('keydown', (e) => {
        if (e.target !== li) return;
        if (e.altKey && (e.key === 'ArrowUp' || e.key === 'ArrowDown')) {
          e.preventDefault();
          const to = e.key === 'ArrowUp' ? i - 1 : i + 1;
          if (to >= 0 && to < k) o.onMove(i, to, { index: to, what: 'item' });
        } else if (e.key === 'Delete') {
          e.preventDefault();
          o.onRemove(i, afterRemove);
        }
      });
      grip.addEventListener('pointerdown', (e) => {
        this.drag = { from: i, to: i, pointer: e.pointerId };
        grip.setPointerCapture(e.pointerId);
        li.classList.add('dragging');
        e.preventDefault();
      });
      grip.addEventListener('pointermove', (e) => {
        const d = this.drag;
        if (d === null || d.pointer !== e.pointerId) return;
        d.to = this.dropIndex(e.clientY);
        this.items.forEach((it, j) => it.li.classList.toggle('drop-target', j === d.to && j !== d.from));
      });
      const end = (e: PointerEvent): void => {
        const d = this.drag;
        if (d === null || d.pointer !== e.pointerId) return;
        this.drag = null;
        this.items.forEach((it) => it.li.classList.remove('drop-target', 'dragging'));
        if (d.to !== d.from) o.onMove(d.from, d.to, { index: d.to, what: 'item' });
      };
      grip.addEventListener('pointerup', end);
      grip.addEventListener('pointercancel', end);
      return { li, formula, title };
    });
    replace(this.el, ...this.items.map((it) => it.li));
    if (k === 0) this.el.append(h('li', { class: 'op-empty' }, o.empty));
    if (focus !== undefined && focus.index >= 0) {
      const it = this.items[focus.index];
      if (it !== undefined) {
        const btn =
          focus.what === 'item'
            ? null
            : it.li.querySelector<HTMLButtonElement>(`button[data-act="${focus.what}"]`);
        if (btn !== null && !btn.disabled) btn.focus();
        else it.li.focus();
      }
    }
  }

  /** The index a dragged item lands on: the last item whose middle lies above the pointer. */
  private dropIndex(clientY: number): number {
    let to = 0;
    this.items.forEach((it, j) => {
      const r = it.li.getBoundingClientRect();
      if (clientY > r.top + r.height / 2) to = j;
    });
    return to;
  }
}
