// The layer rules fire on deliberately wrong code and stay quiet on the right imports.
import { ESLint } from 'eslint';
import tseslint from 'typescript-eslint';
import { describe, expect, it } from 'vitest';
import { layers } from '../../eslint.layers.js';

const eslint = new ESLint({
  overrideConfigFile: true,
  overrideConfig: [
    {
      files: ['**/*.ts'],
      languageOptions: { parser: tseslint.parser },
      plugins: { '@typescript-eslint': tseslint.plugin },
    },
    ...layers,
  ],
});

async function ruleIds(code: string, filePath: string): Promise<string[]> {
  const [result] = await eslint.lintText(code, { filePath });
  return (result?.messages ?? []).map((m) => m.ruleId ?? `fatal: ${m.message}`);
}

describe('layer rules', () => {
  it('reject an upward import from core/', async () => {
    expect(
      await ruleIds("import { h } from '../widgets/kit/dom';\nexport const x = h;\n", 'src/core/bad.ts'),
    ).toEqual(['no-restricted-imports']);
    expect(
      await ruleIds(
        "import { t } from '../../services/i18n';\nexport const x = t;\n",
        'src/core/raster/bad.ts',
      ),
    ).toEqual(['no-restricted-imports']);
  });

  it('reject DOM globals and DOM types in core/', async () => {
    expect(await ruleIds('export const w = window.innerWidth;\n', 'src/core/bad.ts')).toEqual([
      'no-restricted-globals',
    ]);
    expect(
      await ruleIds(
        'export function f(c: HTMLCanvasElement): number { return c.width; }\n',
        'src/core/bad.ts',
      ),
    ).toEqual(['@typescript-eslint/no-restricted-types']);
  });

  it('reject a widget importing a sibling widget, allow the kit, its own files and the layers below', async () => {
    expect(
      await ruleIds(
        "import { params } from '../colour-pickers/model';\nexport const p = params;\n",
        'src/widgets/colour-solids/model.ts',
      ),
    ).toEqual(['no-restricted-imports']);
    const good =
      "import { h } from '../kit/dom';\nimport { rgbToHsv } from '../../core';\nimport { msg } from './messages';\n" +
      "import type { WidgetDef } from '../types';\nexport const all = [h, rgbToHsv, msg] as const;\nexport type D = WidgetDef;\n";
    expect(await ruleIds(good, 'src/widgets/colour-solids/view.ts')).toEqual([]);
  });

  it('reject the kit importing a widget, and render/ importing the widgets or the shell', async () => {
    expect(
      await ruleIds(
        "import { params } from '../raster-lines/model';\nexport const p = params;\n",
        'src/widgets/kit/x.ts',
      ),
    ).toEqual(['no-restricted-imports']);
    expect(
      await ruleIds("import { h } from '../widgets/kit/dom';\nexport const x = h;\n", 'src/render/bad.ts'),
    ).toEqual(['no-restricted-imports']);
    expect(
      await ruleIds(
        "import { Shell } from '../../app/shell';\nexport const x = Shell;\n",
        'src/widgets/kit/x.ts',
      ),
    ).toEqual(['no-restricted-imports']);
  });

  it('reject services/ importing upward', async () => {
    expect(
      await ruleIds(
        "import { PixelGrid } from '../render/pixelgrid';\nexport const x = PixelGrid;\n",
        'src/services/bad.ts',
      ),
    ).toEqual(['no-restricted-imports']);
  });
});
