// The "Transformation hierarchy" widget: a robot arm as a scene graph, a tree to pick a node, its local matrix and
// the chain of products that gives its world matrix; turning a parent carries the children along.
import '../kit/transform.css';
import './style.css';
import { withAlpha, type View2D } from '../../render/scene2d';
import { h } from '../kit/dom';
import { rich } from '../kit/richtext';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { axisLabels, modelScene, type ScenePalette } from '../kit/scene-canvas';
import { msg } from './messages';
import {
  armNodes,
  model,
  params,
  type Action,
  type NodeId,
  type NumKey,
  type State,
  type View,
} from './model';

type IO = ViewIO<State, Action>;
const nodeName = (id: NodeId): string => msg.t(`n_${id}`);

function drawScene(view: View2D, pal: ScenePalette, v: View): void {
  view.fit(-8, 8, -3, 8.5);
  view.clear(pal.bg);
  view.grid(1, withAlpha(pal.line, 0.45), withAlpha(pal.muted, 0.7), 1);
  for (const part of v.parts) {
    const fill =
      part.role === 'selected'
        ? pal.accent
        : part.role === 'moves'
          ? withAlpha(pal.accent, 0.55)
          : withAlpha(pal.muted, 0.35);
    view.fillPolygon(part.xs, part.ys, part.xs.length, fill);
    view.outline(part.xs, part.ys, part.xs.length, pal.fg, 1.5);
    view.dot(part.origin[0], part.origin[1], 4, pal.fg);
  }
  // The selected node's frame: its x and y axes in world coordinates (the columns of W), 1.5 long.
  const { o, x, y } = v.frame;
  const at = (q: [number, number], k: 0 | 1): number => o[k] + 1.5 * (q[k] - o[k]);
  view.arrow(o[0], o[1], at(x, 0), at(x, 1), pal.accent2, 3, 12);
  view.arrow(o[0], o[1], at(y, 0), at(y, 1), pal.good, 3, 12);
}

/** The arm and the sliders of the joints. */
function figure(io: IO) {
  const { scene, show } = modelScene<View>(msg.t('canvasLabel'), drawScene, {
    labels: (c, v, pal, dpr) => axisLabels(c, v, pal, dpr, 2),
    aspect: 0.7,
    maxHeight: 520,
    png: () => 'hierarchy.png',
  });
  const table = {
    bx: params.bx,
    th1: params.th1,
    th2: params.th2,
    th3: params.th3,
    grip: params.grip,
  } as const;
  const vals = (s: State): Record<NumKey, number> => ({
    bx: s.p.bx,
    th1: s.p.th1,
    th2: s.p.th2,
    th3: s.p.th3,
    grip: s.p.grip,
  });
  const controls = new ParamControls(
    table,
    (k) => msg.t(k as NumKey),
    vals(io.state()),
    (key, value) => io.dispatch({ type: 'set', key, value: Number(value) }),
  );
  const el = h('div', { class: 'widget-figure' }, scene.el, controls.el);
  return {
    el,
    render(v: View, s: State): void {
      show(v);
      controls.set(vals(s));
      scene.request();
    },
    fail: (s: State) => controls.set(vals(s)),
    attach: () => scene.attach(),
    destroy: () => scene.destroy(),
  };
}

/** The scene graph as nested lists of node buttons (the structure is fixed; only the pressed node changes). */
function tree(io: IO) {
  const el = h('ul', { class: 'scene-tree', 'aria-label': msg.t('tree') });
  const buttons = new Map<NodeId, HTMLButtonElement>();
  const lists = new Map<number, HTMLUListElement>([[-1, el]]);
  armNodes(io.state().p).forEach((n, i) => {
    const b = h('button', { type: 'button', class: 'tree-node', 'data-node': n.id }, nodeName(n.id));
    b.addEventListener('click', () => io.dispatch({ type: 'select', id: n.id }));
    buttons.set(n.id, b);
    const sub = h('ul');
    lists.set(i, sub);
    lists.get(n.parent)?.append(h('li', {}, b, sub));
  });
  // Empty child lists would be announced as empty groups.
  for (const ul of el.querySelectorAll('ul')) if (ul.children.length === 0) ul.remove();
  return {
    el,
    render(s: State): void {
      for (const [id, b] of buttons) b.setAttribute('aria-pressed', id === s.p.sel ? 'true' : 'false');
    },
  };
}

/** The tree, the local matrix, the chain to the world matrix and the notes. */
function side(io: IO) {
  const nodes = tree(io);
  const fLocal = new Formula('', true, msg.t('local'));
  const fChain = new Formula('', true, msg.t('chain'));
  const panel = (key: 'tree' | 'local' | 'chain', body: HTMLElement): HTMLElement =>
    h('section', { class: 'panel', 'aria-label': msg.t(key) }, h('h3', {}, msg.t(key)), body);
  const el = h(
    'div',
    { class: 'widget-side' },
    panel('tree', nodes.el),
    panel('local', fLocal.el),
    panel('chain', fChain.el),
    h('p', { class: 'note' }, ...rich(msg.t('note'))),
    h('p', { class: 'note' }, msg.t('order')),
  );
  return {
    el,
    render(v: View, s: State): void {
      nodes.render(s);
      fLocal.set(v.texLocal);
      fChain.set(v.texChain);
    },
    fail: (s: State) => nodes.render(s),
  };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  const fig = figure(io);
  const v = twoColumns(host, fig, side(io), (vm) => vm.say, 'widget-body tf-widget');
  fig.attach();
  return v;
}

export const transformHierarchy = defineModelWidget({ model, liveLabel: () => msg.t('tree'), view });
