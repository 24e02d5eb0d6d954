// Service-worker updates as the page sees them: say which build this page runs (so the worker keeps its
// cache while it is open), and offer a reload when a new build is installed and waiting.

/** Registers sw.js; `offer(reload)` is called when a new build waits, `reload` switches to it. */
export function watchUpdates(offer: (reload: () => void) => void): void {
  const sw = navigator.serviceWorker;
  sw.addEventListener('message', (e: MessageEvent) => {
    // This module is in the entry chunk, so its URL names the build (its file name carries the hash).
    if (e.data === 'cgc-which-build') e.ports[0]?.postMessage({ script: import.meta.url });
  });
  sw.startMessages();
  sw.register('./sw.js')
    .then((reg) => {
      const waiting = (): void =>
        offer(() => {
          const w = reg.waiting;
          // Another tab may have switched already: then a reload is all it takes.
          if (w === null) return location.reload();
          sw.addEventListener('controllerchange', () => location.reload());
          w.postMessage('cgc-skip-waiting');
        });
      if (reg.waiting !== null && sw.controller !== null) waiting();
      reg.addEventListener('updatefound', () => {
        const w = reg.installing;
        w?.addEventListener('statechange', () => {
          if (w.state === 'installed' && sw.controller !== null) waiting();
        });
      });
    })
    .catch(() => undefined);
}

/** A dynamic import that failed to fetch its module: after a deploy, the page's chunk is gone. */
export function isChunkFailure(e: unknown): boolean {
  const text = e instanceof Error ? `${e.name} ${e.message}` : String(e);
  return /dynamically imported module|Importing a module script failed|error loading dynamically|module script/i.test(
    text,
  );
}
