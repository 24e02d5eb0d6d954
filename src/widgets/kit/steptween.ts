// The step animation of the composition widgets: one step forward grows the added factor from the identity to itself.

/** The time a forward step takes to grow in. */
const STEP_TWEEN_MS = 320;

/**
 * Tracks the shown step and animates a single step forward (unless the user asked for reduced motion):
 * `draw` runs every animation frame and once more at the end; any other move draws once, at once.
 */
export class StepTween {
  private anim: { start: number; frame: number } | null = null;
  private shown = -1;

  constructor(private readonly draw: () => void) {}

  /** The stepper now shows `cursor`. */
  moved(cursor: number): void {
    const forward = cursor === this.shown + 1 && this.shown >= 0;
    this.shown = cursor;
    this.stop();
    if (!forward || matchMedia('(prefers-reduced-motion: reduce)').matches) {
      this.draw();
      return;
    }
    const tick = (): void => {
      if (this.anim === null) return;
      if (performance.now() - this.anim.start < STEP_TWEEN_MS) {
        this.draw();
        this.anim.frame = requestAnimationFrame(tick);
      } else {
        this.anim = null;
        this.draw();
      }
    };
    this.anim = { start: performance.now(), frame: requestAnimationFrame(tick) };
  }

  stop(): void {
    if (this.anim !== null) cancelAnimationFrame(this.anim.frame);
    this.anim = null;
  }

  /** How far the running animation is, eased (smoothstep) into [0, 1]; null when none runs. */
  progress(): number | null {
    if (this.anim === null) return null;
    const t = Math.min(1, (performance.now() - this.anim.start) / STEP_TWEEN_MS);
    return t * t * (3 - 2 * t);
  }
}
