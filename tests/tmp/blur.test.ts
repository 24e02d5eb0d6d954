import { it } from 'vitest';
import { gaussianBlur, bilateralFast } from '../../src/core';
it('blur', { timeout: 60000 }, () => {
  const w = 256, h = 160; const a = new Float32Array(w * h).map((_, i) => Math.sin(i)); const b = new Float32Array(w * h);
  for (let rep = 0; rep < 3; rep++) {
    let t0 = performance.now(); for (let k = 0; k < 20; k++) gaussianBlur(b, a, w, h, 4); console.log('blur', (performance.now() - t0) / 20);
    t0 = performance.now(); bilateralFast(b, a, w, h, 4, 0.4); console.log('bil', performance.now() - t0);
  }
});
