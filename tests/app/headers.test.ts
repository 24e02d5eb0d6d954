// The headers the README tells a static host to send are the ones the preview server sends.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { CSP_HEADER } from '../../vite.config';

describe('hosting headers in the README', () => {
  const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');

  it('forbid framing, and the CSP of the sample configs is the server’s', () => {
    expect(CSP_HEADER).toContain("frame-ancestors 'none'");
    expect(readme).toContain(`  Content-Security-Policy: ${CSP_HEADER}\n`);
    expect(readme).toContain(`add_header Content-Security-Policy "${CSP_HEADER}" always;`);
    for (const h of [
      'X-Frame-Options',
      'Cross-Origin-Opener-Policy',
      'Cross-Origin-Embedder-Policy',
      'nosniff',
    ])
      expect(readme).toContain(h);
  });
});
