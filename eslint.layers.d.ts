// Types for eslint.layers.js (the layer rules, imported by the lint test).
import type { Linter } from 'eslint';

export declare const layers: Linter.Config[];
