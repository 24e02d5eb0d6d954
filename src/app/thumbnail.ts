// The picture of a setup for the lecture sequence's handout, taken at once when the setup is added.

/** A small JPEG of the page's first figure, for the handout (empty when there is none or it is tainted). */
export function thumbnail(): string {
  const c = document.querySelector<HTMLCanvasElement>('.widget canvas[role="img"]');
  if (c === null || c.width === 0 || c.height === 0) return '';
  const scale = Math.min(1, 360 / Math.max(c.width, c.height));
  const t = document.createElement('canvas');
  t.width = Math.max(1, Math.round(c.width * scale));
  t.height = Math.max(1, Math.round(c.height * scale));
  const g = t.getContext('2d');
  if (g === null) return '';
  try {
    g.drawImage(c, 0, 0, t.width, t.height);
    return t.toDataURL('image/jpeg', 0.8);
  } catch {
    return '';
  }
}
