// The "Transformation hierarchy" widget: a robot arm as a scene graph, a tree to pick a node, its local matrix and
// the chain of products that gives its world matrix; turning a parent carries the children along.
import '../kit/transform.css';
import './style.css';
import type { mat3, ReadonlyMat3 } from 'gl-matrix';
import { mat3Rows, worldMatrices } from '../../core';
import { fmt } from '../../services/i18n';
import { withAlpha, type View2D } from '../../render/scene2d';
import { h, replace } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula, texMatrix, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { axisLabels, SceneCanvas, type ScenePalette } from '../kit/scene-canvas';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import {
  armNodes,
  NODE_IDS,
  params,
  reduce,
  SHAPES,
  subtree,
  type Action,
  type ArmNode,
  type NodeId,
  type NumKey,
  type State,
} from './model';

type MsgKey = Parameters<typeof msg.t>[0];
const MAXV = 8;
const px = new Float64Array(MAXV);
const py = new Float64Array(MAXV);

function factorTex(n: ArmNode): string {
  return n.factors
    .map((f) => (f.k === 'T' ? `T(${texNum(f.x)}, ${texNum(f.y)})` : `R(${texNum(f.deg)}^\\circ)`))
    .join('\\,');
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let state: State = { p: { ...ctx.values } };
  let nodes: ArmNode[] = armNodes(state.p);
  let worlds: mat3[] = worldMatrices(nodes.map((n) => ({ parent: n.parent, local: n.local })));
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('tree'));
  const scene = new SceneCanvas(msg.t('canvasLabel'), drawScene, {
    labels: (c, v, pal, dpr) => axisLabels(c, v, pal, dpr, 2),
    aspect: 0.7,
    maxHeight: 520,
    png: () => 'hierarchy.png',
  });

  const numTable = {
    bx: params.bx,
    th1: params.th1,
    th2: params.th2,
    th3: params.th3,
    grip: params.grip,
  } as const;
  const numVals = (): Record<NumKey, number> => ({
    bx: state.p.bx,
    th1: state.p.th1,
    th2: state.p.th2,
    th3: state.p.th3,
    grip: state.p.grip,
  });
  const controls = new ParamControls(
    numTable,
    (k) => msg.t(k as MsgKey),
    numVals(),
    (key, value) => dispatch({ type: 'set', key: key, value: Number(value) }),
  );

  const treeEl = h('ul', { class: 'scene-tree', 'aria-label': msg.t('tree') });
  const buttons = new Map<NodeId, HTMLButtonElement>();
  function buildTree(): void {
    const lists = new Map<number, HTMLUListElement>([[-1, treeEl]]);
    replace(treeEl);
    nodes.forEach((n, i) => {
      const name = msg.t(`n_${n.id}` as MsgKey);
      const b = h(
        'button',
        {
          type: 'button',
          class: 'tree-node',
          'aria-pressed': n.id === state.p.sel ? 'true' : 'false',
          'data-node': n.id,
        },
        name,
      );
      b.addEventListener('click', () => dispatch({ type: 'select', id: n.id }));
      buttons.set(n.id, b);
      const sub = h('ul');
      lists.set(i, sub);
      lists.get(n.parent)?.append(h('li', {}, b, sub));
    });
    // Empty child lists would be announced as empty groups.
    for (const ul of treeEl.querySelectorAll('ul')) if (ul.children.length === 0) ul.remove();
  }

  const fLocal = new Formula('', true, msg.t('local'));
  const fChain = new Formula('', true, msg.t('chain'));

  host.append(
    h(
      'div',
      { class: 'widget-body tf-widget' },
      h('div', { class: 'widget-figure' }, scene.el, controls.el),
      h(
        'div',
        { class: 'widget-side' },
        h('section', { class: 'panel', 'aria-label': msg.t('tree') }, h('h3', {}, msg.t('tree')), treeEl),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('local') },
          h('h3', {}, msg.t('local')),
          fLocal.el,
        ),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('chain') },
          h('h3', {}, msg.t('chain')),
          fChain.el,
        ),
        h('p', { class: 'note' }, msg.t('note')),
        h('p', { class: 'note' }, msg.t('order')),
      ),
    ),
    message.el,
    live.el,
  );

  function drawShape(
    view: View2D,
    m: ReadonlyMat3,
    id: NodeId,
    fill: ReturnType<typeof withAlpha>,
    edge: ReturnType<typeof withAlpha>,
  ): void {
    const shape = SHAPES[id];
    const n = Math.min(MAXV, shape.length);
    for (let i = 0; i < n; i++) {
      const p = shape[i] ?? [0, 0];
      px[i] = (m[0] ?? 0) * p[0] + (m[3] ?? 0) * p[1] + (m[6] ?? 0);
      py[i] = (m[1] ?? 0) * p[0] + (m[4] ?? 0) * p[1] + (m[7] ?? 0);
    }
    view.fillPolygon(px, py, n, fill);
    view.outline(px, py, n, edge, 1.5);
  }

  function drawScene(view: View2D, pal: ScenePalette): void {
    view.fit(-8, 8, -3, 8.5);
    view.clear(pal.bg);
    view.grid(1, withAlpha(pal.line, 0.45), withAlpha(pal.muted, 0.7), 1);
    const selIndex = NODE_IDS.indexOf(state.p.sel);
    const moving = subtree(nodes, selIndex);
    nodes.forEach((n, i) => {
      const w = worlds[i];
      if (w === undefined) return;
      const on = moving.has(i);
      drawShape(
        view,
        w,
        n.id,
        on ? (i === selIndex ? pal.accent : withAlpha(pal.accent, 0.55)) : withAlpha(pal.muted, 0.35),
        pal.fg,
      );
      view.dot(w[6] ?? 0, w[7] ?? 0, 4, pal.fg);
    });
    // The selected node's frame: its x and y axes in world coordinates (the columns of W).
    const w = worlds[selIndex];
    if (w !== undefined) {
      const ox = w[6] ?? 0;
      const oy = w[7] ?? 0;
      view.arrow(ox, oy, ox + 1.5 * (w[0] ?? 0), oy + 1.5 * (w[1] ?? 0), pal.accent2, 3, 12);
      view.arrow(ox, oy, ox + 1.5 * (w[3] ?? 0), oy + 1.5 * (w[4] ?? 0), pal.good, 3, 12);
    }
  }

  function refresh(): void {
    message.guard(() => {
      nodes = armNodes(state.p);
      worlds = worldMatrices(nodes.map((n) => ({ parent: n.parent, local: n.local })));
      const i = NODE_IDS.indexOf(state.p.sel);
      const node = nodes[i];
      const w = worlds[i];
      if (node === undefined || w === undefined) return;
      const chain: number[] = [];
      for (let k = i; k >= 0; k = nodes[k]?.parent ?? -1) chain.unshift(k);
      const sub = (id: NodeId): string => `M_{\\text{${msg.t(`n_${id}` as MsgKey)}}}`;
      fLocal.set(`${sub(node.id)} = ${factorTex(node)} = ${texMatrix(mat3Rows(node.local))}`);
      const names = chain.map((k) => sub(nodes[k]?.id ?? 'base')).join('\\,');
      fChain.set(
        `\\begin{aligned} W &= ${names} \\\\ &= ${chain.map((k) => texMatrix(mat3Rows(nodes[k]?.local ?? w), 2)).join('')} \\\\ &= ${texMatrix(mat3Rows(w))} \\end{aligned}`,
      );
      for (const [id, b] of buttons) b.setAttribute('aria-pressed', id === state.p.sel ? 'true' : 'false');
      const moves = [...subtree(nodes, i)]
        .filter((k) => k !== i)
        .map((k) => msg.t(`n_${nodes[k]?.id ?? 'base'}` as MsgKey));
      live.say(
        msg.t('say', {
          node: msg.t(`n_${node.id}` as MsgKey),
          x: fmt(w[6] ?? 0, 2),
          y: fmt(w[7] ?? 0, 2),
          chain: chain.map((k) => `M_${msg.t(`n_${nodes[k]?.id ?? 'base'}` as MsgKey)}`).join('·'),
          moves: moves.length === 0 ? '—' : moves.join(', '),
        }),
      );
    });
    scene.request();
  }

  function dispatch(a: Action): void {
    const before = state;
    state = reduce(state, a);
    if (state.p === before.p) return;
    ctx.setParams(state.p);
    controls.set(numVals());
    refresh();
  }

  buildTree();
  scene.attach();
  refresh();
  return {
    destroy: () => {
      scene.destroy();
      live.destroy();
    },
  };
}

export const transformHierarchy = defineWidget({ params, mount });
