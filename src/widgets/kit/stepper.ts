// Step controls for a trace: a pure cursor model (reduce) and its view (play/pause, back, step, reset, speed, scrubber).
import { h } from './dom';
import { shellMsg } from '../../services/messages';

export interface StepState {
  /** The current step, 0 … count − 1 (0 when there are no steps). */
  cursor: number;
  count: number;
  playing: boolean;
  /** Steps per second while playing. */
  speed: number;
}

type StepAction =
  | { type: 'forward' }
  | { type: 'back' }
  | { type: 'reset' }
  | { type: 'end' }
  | { type: 'seek'; to: number }
  | { type: 'toggle' }
  | { type: 'tick' }
  | { type: 'speed'; speed: number }
  | { type: 'count'; count: number };

const SPEEDS = [0.5, 1, 2, 4, 8, 16] as const;

function clampCursor(c: number, count: number): number {
  return Math.max(0, Math.min(Math.max(0, count - 1), Math.round(c)));
}

/** The step model as a pure function: every button and key is one action. */
export function reduceStep(s: StepState, a: StepAction): StepState {
  switch (a.type) {
    case 'forward':
      return { ...s, cursor: clampCursor(s.cursor + 1, s.count), playing: false };
    case 'back':
      return { ...s, cursor: clampCursor(s.cursor - 1, s.count), playing: false };
    case 'reset':
      return { ...s, cursor: 0, playing: false };
    case 'end':
      return { ...s, cursor: clampCursor(s.count - 1, s.count), playing: false };
    case 'seek':
      return { ...s, cursor: clampCursor(a.to, s.count), playing: false };
    case 'toggle': {
      // Play from the start again when the end was reached.
      const atEnd = s.cursor >= s.count - 1;
      return { ...s, playing: !s.playing && s.count > 1, cursor: !s.playing && atEnd ? 0 : s.cursor };
    }
    case 'tick': {
      if (!s.playing) return s;
      const next = clampCursor(s.cursor + 1, s.count);
      return { ...s, cursor: next, playing: next < s.count - 1 };
    }
    case 'speed':
      return { ...s, speed: Number.isFinite(a.speed) && a.speed > 0 ? a.speed : s.speed };
    case 'count':
      return { ...s, count: Math.max(0, a.count), cursor: clampCursor(s.cursor, a.count) };
  }
}

export class Stepper {
  readonly el: HTMLElement;
  private state: StepState;
  private timer: ReturnType<typeof setInterval> | null = null;
  private readonly playBtn: HTMLButtonElement;
  private readonly backBtn: HTMLButtonElement;
  private readonly fwdBtn: HTMLButtonElement;
  private readonly resetBtn: HTMLButtonElement;
  private readonly scrub: HTMLInputElement;
  private readonly speedSel: HTMLSelectElement;
  private readonly label: HTMLElement;

  /**
   * `setup`: frame 0 is the algorithm's set-up, not a step; the label then says "Set-up" there and counts
   * the steps from 1 on frame 1, so it uses the numbering of the trace and the solution (4 steps, not 5 frames).
   */
  constructor(
    count: number,
    private readonly onChange: (cursor: number) => void,
    initial = 0,
    private readonly numbering: 'frames' | 'setup' = 'frames',
  ) {
    this.state = { cursor: clampCursor(initial, count), count, playing: false, speed: 2 };
    const m = shellMsg;
    this.backBtn = h(
      'button',
      { type: 'button', 'aria-label': m.t('stepBack'), title: m.t('stepBack') },
      '◀',
    );
    this.playBtn = h('button', { type: 'button', 'aria-label': m.t('play'), title: m.t('play') }, '▶▶');
    this.fwdBtn = h(
      'button',
      { type: 'button', 'aria-label': m.t('stepForward'), title: m.t('stepForward') },
      '▶',
    );
    this.resetBtn = h('button', { type: 'button', 'aria-label': m.t('reset'), title: m.t('reset') }, '⟲');
    this.scrub = h('input', {
      type: 'range',
      min: 0,
      max: Math.max(0, count - 1),
      step: 1,
      'aria-label': m.t('scrubber'),
    });
    this.speedSel = h(
      'select',
      { 'aria-label': m.t('speed') },
      ...SPEEDS.map((v) => h('option', { value: v, selected: v === 2 }, String(v))),
    );
    this.label = h('span', { class: 'step-label', 'aria-live': 'off' });
    this.el = h(
      'div',
      { class: 'stepper', role: 'group', 'aria-label': m.t('scrubber') },
      this.resetBtn,
      this.backBtn,
      this.playBtn,
      this.fwdBtn,
      this.scrub,
      this.label,
      h('label', { class: 'speed' }, `${m.t('speed')} `, this.speedSel),
    );
    this.backBtn.addEventListener('click', () => this.dispatch({ type: 'back' }));
    this.fwdBtn.addEventListener('click', () => this.dispatch({ type: 'forward' }));
    this.resetBtn.addEventListener('click', () => this.dispatch({ type: 'reset' }));
    this.playBtn.addEventListener('click', () => this.dispatch({ type: 'toggle' }));
    this.scrub.addEventListener('input', () => this.dispatch({ type: 'seek', to: Number(this.scrub.value) }));
    this.speedSel.addEventListener('change', () =>
      this.dispatch({ type: 'speed', speed: Number(this.speedSel.value) }),
    );
    this.sync();
  }

  get cursor(): number {
    return this.state.cursor;
  }

  get count(): number {
    return this.state.count;
  }

  dispatch(a: StepAction): void {
    const before = this.state;
    this.state = reduceStep(before, a);
    if (this.state.playing !== before.playing || this.state.speed !== before.speed) this.schedule();
    this.sync();
    if (this.state.cursor !== before.cursor || a.type === 'count') this.onChange(this.state.cursor);
  }

  /** A new trace length (the inputs changed); keeps the cursor where it still fits. */
  setCount(count: number, cursor?: number): void {
    this.state = reduceStep(this.state, { type: 'count', count });
    if (cursor !== undefined) this.state = { ...this.state, cursor: clampCursor(cursor, count) };
    this.scrub.max = String(Math.max(0, count - 1));
    this.schedule();
    this.sync();
  }

  private schedule(): void {
    if (this.timer !== null) clearInterval(this.timer);
    this.timer = null;
    if (this.state.playing)
      this.timer = setInterval(() => this.dispatch({ type: 'tick' }), 1000 / this.state.speed);
  }

  private sync(): void {
    const s = this.state;
    const m = shellMsg;
    this.scrub.value = String(s.cursor);
    const text =
      this.numbering === 'setup'
        ? s.cursor === 0
          ? m.t('stepSetup', { n: Math.max(0, s.count - 1) })
          : m.t('stepOf', { i: s.cursor, n: s.count - 1 })
        : m.t('stepOf', { i: s.count === 0 ? 0 : s.cursor + 1, n: s.count });
    this.scrub.setAttribute('aria-valuetext', text);
    this.label.textContent = text;
    const playLabel = s.playing ? m.t('pause') : m.t('play');
    this.playBtn.textContent = s.playing ? '❚❚' : '▶▶';
    this.playBtn.setAttribute('aria-label', playLabel);
    this.playBtn.title = playLabel;
    this.playBtn.setAttribute('aria-pressed', String(s.playing));
    this.backBtn.disabled = s.cursor <= 0;
    this.fwdBtn.disabled = s.cursor >= s.count - 1;
    this.playBtn.disabled = s.count <= 1;
  }

  destroy(): void {
    if (this.timer !== null) clearInterval(this.timer);
    this.timer = null;
  }
}
