// The lecture's chapters in order, with the widgets that exist: titles live here (small, in the first bundle),
// the widgets themselves load lazily per chapter.
import { defineMessages } from '../app/i18n';
import type { WidgetDef } from '../widgets/types';

export const catalogMsg = defineMessages(
  {
    'raster.title': 'Rasterisierung',
    'raster.intro':
      'Wie aus Geometrie Pixel werden: das Rasterbild im Speicher, Linien, Polygone und Dreiecke. Pixel (x, y) ist die Zelle um den ganzzahligen Punkt (x, y); die Gitter zeichnen y nach oben wie die Abbildungen der Vorlesung.',
    'raster.images.title': 'Rasterbilder',
    'raster.images.summary':
      'Ein Bildspeicher zum Bemalen: Koordinaten jeder Zelle, ihr RGBA-Wert und ihr Platz im ImageData-Array, y nach oben gegenüber y nach unten.',
    'raster.lines.title': 'Linien: Brute Force und Bresenham',
    'raster.lines.summary':
      'Beide Endpunkte ziehen: die Brute-Force-Linie (pro Spalte der nächste Pixel, Rundung genannt) neben Bresenham, Unterschiede markiert, und warum es keine gibt.',
    'raster.bresenham.title': 'Bresenham Schritt für Schritt',
    'raster.bresenham.summary':
      'Eine Linie in jedem der acht Oktanten: die Normalisierung der Vorlesung, D, dDE und dDNE mit Zahlen, die Spur als Tabelle und der Pseudo-Code mit der aktuellen Zeile.',
    'raster.gouraud.title': 'Gouraud entlang der Scanline',
    'raster.gouraud.summary':
      'Farben an den Ecken, interpoliert entlang der Kanten und über jede Spanne; für den aktuellen Pixel alle Zwischenwerte als Zahlen.',
    'raster.triangles.title': 'Dreiecke mit Kantenfunktionen',
    'raster.triangles.summary':
      'Der Dreiecksrasterer der 3D-Pipeline: Kantenfunktionen, die Füllregel an zwei Dreiecken mit gemeinsamer Kante (kein Pixel doppelt, keiner vergessen) und baryzentrische Koordinaten unter dem Zeiger.',
    'raster.antialias.title': 'Antialiasierte Linien',
    'raster.antialias.summary':
      'Dieselbe Linie ohne und mit Antialiasing (Xiaolin Wu): die Intensität jedes Pixels, vergrößert und in echter Größe, und warum jede Spalte zusammen so stark ist wie ein Pixel.',
    'raster.scanline.title': 'Scanline-Füllung mit ET und AET',
    'raster.scanline.summary':
      'Ein Polygon bearbeiten (auch konkav oder selbstüberschneidend) und Scanline für Scanline verfolgen: Kantentabelle, aktive Kantentabelle, x_inters += 1/m und die Pixelregel.',
  },
  {
    'raster.title': 'Rasterisation',
    'raster.intro':
      'How geometry becomes pixels: the raster image in memory, lines, polygons and triangles. Pixel (x, y) is the cell around the integer point (x, y); the grids draw y pointing up as the lecture’s figures do.',
    'raster.images.title': 'Raster images',
    'raster.images.summary':
      'A framebuffer to paint: every cell’s coordinates, its RGBA value and its place in the ImageData array, y up versus y down.',
    'raster.lines.title': 'Lines: brute force and Bresenham',
    'raster.lines.summary':
      'Drag both end points: the brute-force line (per column the nearest pixel, rounding stated) beside Bresenham, differences marked, and why there are none.',
    'raster.bresenham.title': 'Bresenham step by step',
    'raster.bresenham.summary':
      'A line in any of the eight octants: the lecture’s normalisation, D, dDE and dDNE with numbers, the trace as a table and the pseudo-code with the current line.',
    'raster.gouraud.title': 'Gouraud along the scanline',
    'raster.gouraud.summary':
      'Colours at the vertices, interpolated down the edges and across each span; for the current pixel every intermediate value as numbers.',
    'raster.triangles.title': 'Triangles with edge functions',
    'raster.triangles.summary':
      'The 3D pipeline’s triangle rasteriser: edge functions, the fill rule on two triangles sharing an edge (no pixel twice, none missed) and barycentric coordinates under the pointer.',
    'raster.antialias.title': 'Antialiased lines',
    'raster.antialias.summary':
      'The same line aliased and antialiased (Xiaolin Wu): every pixel’s intensity, zoomed and at real size, and why each column together is as strong as one pixel.',
    'raster.scanline.title': 'Scanline fill with ET and AET',
    'raster.scanline.summary':
      'Edit a polygon (concave or self-intersecting too) and follow it scanline by scanline: edge table, active edge table, x_inters += 1/m and the pixel rule.',
  },
);

type CatalogKey = Parameters<typeof catalogMsg.t>[0];

export interface WidgetEntry {
  id: string;
  title: CatalogKey;
  summary: CatalogKey;
}

export interface ChapterEntry {
  id: string;
  title: CatalogKey;
  intro: CatalogKey;
  widgets: readonly WidgetEntry[];
  load: () => Promise<{ widgets: Readonly<Record<string, WidgetDef>> }>;
}

/** The chapters that have widgets, in the lecture's order (colour, transformations, rasterisation, …). */
export const CHAPTERS: readonly ChapterEntry[] = [
  {
    id: 'raster',
    title: 'raster.title',
    intro: 'raster.intro',
    widgets: [
      { id: 'images', title: 'raster.images.title', summary: 'raster.images.summary' },
      { id: 'lines', title: 'raster.lines.title', summary: 'raster.lines.summary' },
      { id: 'bresenham', title: 'raster.bresenham.title', summary: 'raster.bresenham.summary' },
      { id: 'antialias', title: 'raster.antialias.title', summary: 'raster.antialias.summary' },
      { id: 'scanline', title: 'raster.scanline.title', summary: 'raster.scanline.summary' },
      { id: 'gouraud', title: 'raster.gouraud.title', summary: 'raster.gouraud.summary' },
      { id: 'triangles', title: 'raster.triangles.title', summary: 'raster.triangles.summary' },
    ],
    load: () => import('./raster'),
  },
];

/** The chapter and widget a path names, looked up in the lists above only. */
export function findRoute(path: string): { chapter: ChapterEntry; widget?: WidgetEntry } | null {
  const parts = path.split('/').filter((p) => p !== '');
  if (parts.length < 1 || parts.length > 2) return null;
  const chapter = CHAPTERS.find((c) => c.id === parts[0]);
  if (chapter === undefined) return null;
  if (parts.length === 1) return { chapter };
  const widget = chapter.widgets.find((w) => w.id === parts[1]);
  return widget === undefined ? null : { chapter, widget };
}
