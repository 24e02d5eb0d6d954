// Presenter mode: the key map (a pure function, so it can be tested without a DOM) and the switch itself.
import { storage } from '../services/storage';

type PresenterCommand =
  | 'toggle'
  | 'leave'
  | 'fullscreen'
  | 'forward'
  | 'back'
  | 'reset'
  | 'blackout'
  | 'help'
  | 'drawer'
  | 'draw'
  | 'undo';

/** Where the key was pressed: in a text-like field, on a button-like control, or elsewhere. */
type KeyTarget = 'field' | 'control' | 'other';

/**
 * What a key does. P toggles presenter mode anywhere outside a field; in presenter mode → / Space / PageDown
 * step forward, ← / PageUp step back, Home resets, F toggles fullscreen, B or . blacks the screen out (as
 * presentation software and remotes do), ? shows the keys, O opens or closes the side panels, D switches the
 * pen on or off, Z undoes the last stroke, Esc leaves (the shell first closes what is open: the help, the
 * black-out, the pen). Keys a focused control needs for itself (arrows and Home in fields, Space on buttons)
 * are left to it.
 */
export function presenterCommand(
  key: string,
  on: boolean,
  target: KeyTarget,
  mods: { ctrl: boolean; alt: boolean; meta: boolean },
): PresenterCommand | null {
  if (mods.ctrl || mods.alt || mods.meta || target === 'field') return null;
  if (key === 'p' || key === 'P') return 'toggle';
  if (!on) return null;
  switch (key) {
    case 'Escape':
      return 'leave';
    case 'f':
    case 'F':
      return 'fullscreen';
    case 'ArrowRight':
    case 'PageDown':
      return 'forward';
    case ' ':
      return target === 'control' ? null : 'forward';
    case 'ArrowLeft':
    case 'PageUp':
      return 'back';
    case 'Home':
      return 'reset';
    case 'b':
    case 'B':
    case '.':
      return 'blackout';
    case '?':
      return 'help';
    case 'o':
    case 'O':
      return 'drawer';
    case 'd':
    case 'D':
      return 'draw';
    case 'z':
    case 'Z':
      return 'undo';
    default:
      return null;
  }
}

export function keyTarget(el: EventTarget | null): KeyTarget {
  if (!(el instanceof HTMLElement)) return 'other';
  if (el.isContentEditable) return 'field';
  const tag = el.tagName;
  if (tag === 'INPUT' || tag === 'TEXTAREA' || tag === 'SELECT') return 'field';
  if (tag === 'BUTTON' || tag === 'A' || el.getAttribute('role') === 'button') return 'control';
  return 'other';
}

let on = false;

export function isPresenter(): boolean {
  return on;
}

/** Switches presenter mode: a class on <html> that scales the UI, hides the chrome and uses the projection theme. */
export function setPresenter(value: boolean): void {
  on = value;
  document.documentElement.classList.toggle('presenter', value);
  storage.set('presenter', value);
  if (!value && document.fullscreenElement !== null) void document.exitFullscreen().catch(() => undefined);
  // Canvases read their colours and line widths from CSS: tell them to redraw.
  window.dispatchEvent(new Event('cgc-theme'));
}

export function toggleFullscreen(): void {
  if (document.fullscreenElement !== null) {
    void document.exitFullscreen().catch(() => undefined);
  } else {
    void document.documentElement.requestFullscreen?.().catch(() => undefined);
  }
}
