import { describe, expect, it } from 'vitest';
import { presenterCommand } from '../../src/app/presenter';
import { reduceStep, type StepState } from '../../src/widgets/kit/stepper';

const none = { ctrl: false, alt: false, meta: false };

describe('presenter keys', () => {
  it('maps the remote keys in presenter mode', () => {
    expect(presenterCommand('ArrowRight', true, 'other', none)).toBe('forward');
    expect(presenterCommand('PageDown', true, 'other', none)).toBe('forward');
    expect(presenterCommand(' ', true, 'other', none)).toBe('forward');
    expect(presenterCommand('ArrowLeft', true, 'other', none)).toBe('back');
    expect(presenterCommand('PageUp', true, 'other', none)).toBe('back');
    expect(presenterCommand('Home', true, 'other', none)).toBe('reset');
    expect(presenterCommand('f', true, 'other', none)).toBe('fullscreen');
    expect(presenterCommand('Escape', true, 'other', none)).toBe('leave');
    expect(presenterCommand('p', false, 'other', none)).toBe('toggle');
  });

  it('leaves keys to fields, to buttons (Space) and to shortcuts with modifiers', () => {
    expect(presenterCommand('ArrowRight', true, 'field', none)).toBeNull();
    expect(presenterCommand('p', false, 'field', none)).toBeNull();
    expect(presenterCommand(' ', true, 'control', none)).toBeNull();
    expect(presenterCommand('p', false, 'other', { ...none, ctrl: true })).toBeNull();
    expect(presenterCommand('ArrowRight', false, 'other', none)).toBeNull();
  });
});

describe('step model', () => {
  const s: StepState = { cursor: 0, count: 5, playing: false, speed: 2 };

  it('stays within 0 … count − 1', () => {
    expect(reduceStep(s, { type: 'back' }).cursor).toBe(0);
    expect(reduceStep({ ...s, cursor: 4 }, { type: 'forward' }).cursor).toBe(4);
    expect(reduceStep(s, { type: 'seek', to: 99 }).cursor).toBe(4);
    expect(reduceStep({ ...s, cursor: 4 }, { type: 'count', count: 2 }).cursor).toBe(1);
  });

  it('plays to the end and stops there; play at the end starts over', () => {
    let t = reduceStep(s, { type: 'toggle' });
    expect(t.playing).toBe(true);
    for (let i = 0; i < 10; i++) t = reduceStep(t, { type: 'tick' });
    expect(t).toMatchObject({ cursor: 4, playing: false });
    expect(reduceStep(t, { type: 'toggle' })).toMatchObject({ cursor: 0, playing: true });
  });

  it('a single step cannot play; bad speeds are ignored', () => {
    expect(reduceStep({ ...s, count: 1 }, { type: 'toggle' }).playing).toBe(false);
    expect(reduceStep(s, { type: 'speed', speed: NaN }).speed).toBe(2);
    expect(reduceStep(s, { type: 'speed', speed: 8 }).speed).toBe(8);
  });
});
