// App-wide notices raised below the shell (storage refusing writes, a stored record of another version); the shell shows them.

export interface Note {
  /** Each id is said once per page load, however often it is raised. */
  id: string;
  text: string;
  link?: { href: string; text: string };
}

const listeners = new Set<(n: Note) => void>();
const said = new Set<string>();
const pending: Note[] = [];

/** Raises `n` unless its id was raised before; kept until a listener is there. */
export function noteOnce(n: Note): void {
  if (said.has(n.id)) return;
  said.add(n.id);
  if (listeners.size === 0) pending.push(n);
  for (const l of listeners) l(n);
}

/** Listens for notes (the ones raised before come at once); returns the unsubscribe function. */
export function onNote(listener: (n: Note) => void): () => void {
  listeners.add(listener);
  for (const n of pending.splice(0)) listener(n);
  return () => listeners.delete(listener);
}
