// The layers of docs/architecture.md as ESLint rules: every import points down, no widget imports a sibling,
// and core/ stays free of the DOM. Used by eslint.config.js and by tests/lint/layers.test.ts.

/** A relative import that climbs out of its folder into one of `folders` (at any depth). */
const into = (folders) => `^(\\.\\./)+(${folders.join('|')})(/|$)`;

const restrict = (patterns) => [
  'error',
  { patterns: patterns.map(([regex, message]) => ({ regex, message })) },
];

/** Browser globals and types that have no place in pure code. */
const DOM_GLOBALS = [
  'window',
  'document',
  'navigator',
  'localStorage',
  'sessionStorage',
  'location',
  'history',
  'getComputedStyle',
  'requestAnimationFrame',
  'cancelAnimationFrame',
  'matchMedia',
  'HTMLElement',
  'HTMLCanvasElement',
  'ImageData',
  'Element',
  'Node',
  'Event',
];
const DOM_TYPES = [
  'HTMLElement',
  'HTMLCanvasElement',
  'HTMLInputElement',
  'HTMLButtonElement',
  'Element',
  'Document',
  'Window',
  'Event',
  'PointerEvent',
  'KeyboardEvent',
  'MouseEvent',
  'ImageData',
  'CanvasRenderingContext2D',
  'OffscreenCanvas',
  'ImageBitmap',
];

export const layers = [
  {
    name: 'layers/core',
    files: ['src/core/**/*.ts'],
    rules: {
      'no-restricted-imports': restrict([
        [
          into(['render', 'widgets', 'chapters', 'app', 'services', 'quiz', 'workers']),
          'core/ is the bottom layer: it imports nothing of the app (docs/architecture.md).',
        ],
      ]),
      'no-restricted-globals': [
        'error',
        ...DOM_GLOBALS.map((name) => ({ name, message: 'core/ has no DOM.' })),
      ],
      '@typescript-eslint/no-restricted-types': [
        'error',
        { types: Object.fromEntries(DOM_TYPES.map((t) => [t, { message: 'core/ has no DOM types.' }])) },
      ],
    },
  },
  {
    name: 'layers/services',
    files: ['src/services/**/*.ts'],
    rules: {
      'no-restricted-imports': restrict([
        [
          into(['render', 'widgets', 'chapters', 'app', 'quiz', 'workers']),
          'services/ sit below render/, quiz/ and the widgets: they import only core/.',
        ],
      ]),
    },
  },
  {
    name: 'layers/render',
    files: ['src/render/**/*.ts'],
    rules: {
      'no-restricted-imports': restrict([
        [
          into(['widgets', 'chapters', 'app', 'quiz', 'workers']),
          'render/ imports only core/ and services/.',
        ],
      ]),
    },
  },
  {
    name: 'layers/quiz',
    files: ['src/quiz/**/*.ts'],
    rules: {
      'no-restricted-imports': restrict([
        [into(['widgets', 'chapters', 'app', 'workers']), 'quiz/ imports only core/, services/ and render/.'],
      ]),
    },
  },
  {
    name: 'layers/workers',
    files: ['src/workers/**/*.ts'],
    rules: {
      'no-restricted-imports': restrict([
        [into(['widgets', 'chapters', 'app', 'quiz']), 'workers/ import only core/, services/ and render/.'],
      ]),
    },
  },
  {
    name: 'layers/kit',
    files: ['src/widgets/kit/**/*.ts'],
    rules: {
      'no-restricted-imports': restrict([
        [into(['chapters', 'app']), 'The widget kit sits below the chapters and the shell.'],
        ['^\\.\\./(?!\\.|types(\\.ts)?$)', 'The kit imports no widget: move what it needs into the kit.'],
      ]),
    },
  },
  {
    name: 'layers/widgets',
    files: ['src/widgets/*/**/*.ts'],
    ignores: ['src/widgets/kit/**'],
    rules: {
      'no-restricted-imports': restrict([
        [into(['chapters', 'app']), 'A widget sits below the chapters and the shell.'],
        [
          '^\\.\\./(?!\\.|kit(/|$)|types(\\.ts)?$)',
          'A widget imports no sibling widget: move what both need to widgets/kit, render/ or core/.',
        ],
      ]),
    },
  },
  {
    name: 'layers/chapters',
    files: ['src/chapters/**/*.ts'],
    rules: {
      'no-restricted-imports': restrict([[into(['app']), 'The chapters sit below the shell.']]),
    },
  },
];
