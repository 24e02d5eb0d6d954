// The view shell of the composition widgets (2D and 3D): panels, the stack editor, the step and the product; the widget adds its figure.
import type { ParamTable } from '../../services/params';
import { h, replace } from './dom';
import { ParamControls, SliderField } from './controls';
import type { ComposeShell, ComposeState, ComposeView, ShellT } from './compose-model';
import type { StackModelAction } from './opstack-model';
import { Formula } from './formula';
import type { MessageArea } from './message';
import { OpStackList, type StackFocus } from './opstack';
import { defineModelWidget, type ViewIO, type WidgetView } from './runtime';
import { Stepper } from './stepper';
import { StepTween } from './steptween';
import type { WidgetDef } from '../types';

/** What an operation's fields may do: replace it, patch its numbers, label a field by the widget's key. */
export interface FieldIO<Op> {
  edit: (op: Op) => void;
  label: (key: string) => string;
  /** Edits some numbers of the operation as it is now (its kind and its other numbers stay). */
  patch: (values: Readonly<Record<string, number>>) => void;
}

/** A composition widget's figure: the shell gives it the view model and the matrix of the current state. */
export interface ComposeFigure<VM> {
  /** The nodes at the top of the figure column (the canvas, a legend, hints). */
  readonly nodes: HTMLElement[];
  readonly canvas: HTMLCanvasElement;
  /** Takes the new view model (the next draw shows it). */
  show: (vm: VM) => void;
  /** Draws now (every frame of the step animation, and once after every change). */
  draw: () => void;
  /** Called once the widget is in the document. */
  attach?: () => void;
  destroy: () => void;
}

interface ComposeViewSpec<T extends ParamTable, Op, Kind extends string, Preset extends string, M, F> {
  shell: ComposeShell<T, Op, Kind, Preset, M, F>;
  /** The class of the widget body (the 3D widget adds its own). */
  bodyClass: string;
  /** The editing fields of one operation. */
  fields: (op: Op, io: FieldIO<Op>) => HTMLElement[];
  /** Extra hints under the stack editor's add row. */
  stackNotes?: () => HTMLElement[];
  /** The figure; `current()` is the matrix of the shown state (mid-animation: partly grown). */
  figure: (current: () => M, message: MessageArea) => ComposeFigure<ComposeView<Op, M, F>>;
}

/** The sliders of a translation or a scaling: one per coordinate, 0.1 apart, within the link's limits. */
export function coordSliders<C extends string>(
  coords: readonly C[],
  labels: readonly string[],
  [lo, hi]: readonly [number, number],
  op: Readonly<Record<C, number>>,
  patch: (values: Readonly<Record<string, number>>) => void,
): HTMLElement[] {
  return coords.map(
    (c, j) => new SliderField(labels[j] ?? c, lo, hi, 0.1, op[c], (v) => patch({ [c]: v })).el,
  );
}

/** A titled panel. */
function panel(title: string, ...children: HTMLElement[]): HTMLElement {
  return h('section', { class: 'panel', 'aria-label': title }, h('h3', {}, title), ...children);
}

/** The stack editor: the list, the add row, the presets; `render` rebuilds the list only after a structural change. */
function stackPanel<T extends ParamTable, Op, Kind extends string, Preset extends string, M, F>(
  spec: ComposeViewSpec<T, Op, Kind, Preset, M, F>,
  io: ViewIO<ComposeState<T>, StackModelAction<Op, Kind, Preset>>,
) {
  const { t } = spec.shell;
  // Set by a field's edit: the list keeps its items (and the focused field) when only a value changed.
  let valueEdit = false;
  let focus: StackFocus | undefined;
  let built: readonly Op[] | null = null;
  const fieldsOf = (op: Op, i: number): HTMLElement[] =>
    spec.fields(op, {
      edit: (next) => {
        valueEdit = true;
        io.dispatch({ type: 'edit', index: i, op: next });
      },
      patch: (values) => {
        valueEdit = true;
        io.dispatch({ type: 'edit', index: i, op: { ...(built?.[i] ?? op), ...values } });
      },
      label: (key) => t('fieldOf', { field: spec.shell.label(key), i: i + 1 }),
    });
  const list = new OpStackList<Op>({
    label: t('stack'),
    empty: t('empty'),
    moveUp: (i) => t('moveUp', { i: i + 1 }),
    moveDown: (i) => t('moveDown', { i: i + 1 }),
    remove: (i) => t('remove', { i: i + 1 }),
    itemLabel: () => '',
    fields: fieldsOf,
    onMove: (from, to, f) => ((focus = f), io.dispatch({ type: 'move', from, to })),
    onRemove: (index, f) => ((focus = f), io.dispatch({ type: 'remove', index })),
  });
  const select = <V extends string>(
    label: 'addKind' | 'preset',
    values: readonly V[],
    text: (v: V) => string,
  ) => h('select', { 'aria-label': t(label) }, ...values.map((v) => h('option', { value: v }, text(v))));
  const kindSel = select('addKind', spec.shell.kinds, (k) => spec.shell.label(`k_${k}`));
  const addBtn = h('button', { type: 'button' }, t('add'));
  addBtn.addEventListener('click', () => io.dispatch({ type: 'add', kind: kindSel.value as Kind }));
  const presetSel = select('preset', spec.shell.presets, (p) => spec.shell.label(`p_${p}`));
  const presetBtn = h('button', { type: 'button', class: 'secondary' }, t('loadPreset'));
  presetBtn.addEventListener('click', () => io.dispatch({ type: 'preset', name: presetSel.value as Preset }));
  const clearBtn = h('button', { type: 'button', class: 'secondary' }, t('clear'));
  clearBtn.addEventListener('click', () => io.dispatch({ type: 'clear' }));
  const fullNote = h('p', { class: 'hint', 'aria-live': 'polite' });
  const el = panel(
    t('stack'),
    list.el,
    h('div', { class: 'button-row' }, kindSel, addBtn, clearBtn),
    fullNote,
    h('p', { class: 'hint' }, t('addHint')),
    ...(spec.stackNotes?.() ?? []),
    h('div', { class: 'button-row' }, presetSel, presetBtn),
  );

  function render(vm: ComposeView<Op, M, F>): void {
    const rebuild = built === null || (vm.ops !== built && !(valueEdit && vm.ops.length === built.length));
    built = vm.ops;
    if (rebuild) list.build(vm.ops, focus);
    valueEdit = false;
    focus = undefined;
    list.items.forEach((it, i) => {
      const item = vm.items[i];
      if (item === undefined) return;
      it.title.textContent = item.title;
      it.formula.set(item.tex);
      it.li.setAttribute('aria-label', item.label);
    });
    fullNote.textContent = vm.full ? t('full') : '';
    addBtn.disabled = vm.full;
  }

  return { el, render };
}

/** The product: its formula, its cells row by row and its determinant. */
function productPanel(t: ShellT) {
  const formula = new Formula('', true, t('product'));
  const cells = h('table', { class: 'matrix-cells', 'data-testid': 'product-cells' });
  const det = h('p', { class: 'det' });
  const el = panel(t('product'), formula.el, cells, det, h('p', { class: 'note' }, t('convention')));
  function render(vm: ComposeView<unknown, unknown, unknown>): void {
    formula.set(vm.productTex);
    replace(
      cells,
      h('caption', {}, t('cellsCaption')),
      ...vm.cells.map((r, ri) =>
        h(
          'tr',
          {},
          ...r.map((c, ci) => h('td', { 'aria-label': c.label, 'data-r': ri, 'data-c': ci }, c.text)),
        ),
      ),
    );
    det.textContent = vm.detText;
  }
  return { el, render };
}

/** The view of a composition widget, built once; `render` only writes. */
function composeView<T extends ParamTable, Op, Kind extends string, Preset extends string, M, F>(
  spec: ComposeViewSpec<T, Op, Kind, Preset, M, F>,
  host: HTMLElement,
  io: ViewIO<ComposeState<T>, StackModelAction<Op, Kind, Preset>>,
): WidgetView<ComposeState<T>, ComposeView<Op, M, F>> {
  const { t } = spec.shell;
  let shown: ComposeView<Op, M, F> | null = null;
  const scratch = spec.shell.matrix.create();
  const tween = new StepTween(() => figure.draw());
  /** Mid-animation the previous product with the added factor partly grown, else the step's product. */
  const current = (): M => {
    const vm = shown;
    if (vm === null) return scratch;
    const e = tween.progress();
    if (e === null || vm.prev === undefined || vm.added === undefined) return vm.step.product;
    const f = spec.shell.opAt(vm.added, e);
    // Fixed axes: the new factor multiplies from the left; moving axes: from the right.
    return vm.read === 'axes'
      ? spec.shell.matrix.multiply(scratch, vm.prev.product, f)
      : spec.shell.matrix.multiply(scratch, f, vm.prev.product);
  };
  const figure = spec.figure(current, io.message);
  const stepper = new Stepper(1, (k) => io.dispatch({ type: 'seek', to: k }));
  const controls = new ParamControls(
    spec.shell.model.params,
    (k) => t(k as 'reading'),
    io.state().p,
    (key, value) => {
      if (key === 'read') io.dispatch({ type: 'read', read: value === 'axes' ? 'axes' : 'object' });
    },
    (_k, c) => t(c === 'axes' ? 'read_axes' : 'read_object'),
  );
  const readNote = h('p', { class: 'note' });
  const stepText = h('p', { class: 'step-text' });
  const stepFormula = new Formula('', true, t('stepPanel'));
  const stack = stackPanel(spec, io);
  const product = productPanel(t);
  host.append(
    h(
      'div',
      { class: spec.bodyClass },
      h(
        'div',
        { class: 'widget-figure' },
        ...figure.nodes,
        stepper.el,
        controls.el,
        readNote,
        panel(t('stepPanel'), stepText, stepFormula.el),
      ),
      h('div', { class: 'widget-side' }, stack.el, product.el),
    ),
  );
  figure.attach?.();

  return {
    render(vm, s) {
      shown = vm;
      controls.set(s.p);
      readNote.textContent = vm.readNote;
      stack.render(vm);
      product.render(vm);
      if (vm.singular) io.message.show(t('singular'));
      stepper.setCount(vm.steps.length, vm.cur);
      stepText.textContent = vm.stepText;
      stepFormula.set(vm.stepTex);
      figure.show(vm);
      tween.moved(vm.cur);
    },
    announce: (vm) => vm.say,
    fail(s) {
      controls.set(s.p);
      tween.stop();
    },
    destroy() {
      tween.stop();
      stepper.destroy();
      figure.destroy();
    },
  };
}

/** A composition widget from its model and its specialisation (figure, fields, matrix type). */
export function defineComposeWidget<
  T extends ParamTable,
  Op,
  Kind extends string,
  Preset extends string,
  M,
  F,
>(spec: ComposeViewSpec<T, Op, Kind, Preset, M, F>): WidgetDef {
  const { t } = spec.shell;
  return defineModelWidget({
    model: spec.shell.model,
    liveLabel: () => t('stepPanel'),
    view: (host, io) => composeView(spec, host, io),
  });
}
