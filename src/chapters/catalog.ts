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
    'shading.title': 'Beleuchtung und Schattierung',
    'shading.intro':
      'Lokale Beleuchtung: das Phong-Modell mit seinen drei Termen, gerichtetes Licht und Punktlicht, Flat-, Gouraud- und Phong-Shading und das Mikrofacetten-Modell von Torrance und Sparrow. Alle Vektoren zeigen vom Oberflächenpunkt weg.',
    'shading.phong.title': 'Das Phong-Modell an einem Punkt',
    'shading.phong.summary':
      'l und v an einem Oberflächenpunkt mit Normale n ziehen, r folgt: ambienter, diffuser und spekularer Term mit Formel und Zahlen, das Abschneiden bei 0 und warum nur der Glanzpunkt vom Betrachter abhängt.',
    'shading.terms.title': 'Die drei Terme auf einer Kugel',
    'shading.terms.summary':
      'Nur ambient, nur diffus, nur spekular und die Summe nebeneinander; gerichtetes Licht oder Punktlicht, das Licht zum Ziehen.',
    'shading.interp.title': 'Flat-, Gouraud- und Phong-Shading',
    'shading.interp.summary':
      'Dasselbe Netz (Kugel, Torus, Ikosaeder) dreimal nebeneinander: eine Farbe je Fläche, interpolierte Farben, interpolierte Normalen; Normalen sichtbar, der verlorene Glanzpunkt und ein Differenzbild.',
    'shading.torrance.title': 'Torrance-Sparrow (Cook-Torrance)',
    'shading.torrance.summary':
      'Das Mikrofacetten-Modell mit seinen drei Faktoren: Verteilung D (Rauheit), Fresnel-Term F und geometrische Abschwächung G, jeweils über dem Winkel, und eine Kugel neben Phong mit angepasstem Glanzpunkt.',
  },
  {
    'raster.title': 'Rasterisation',
    'raster.intro':
      'How geometry becomes pixels: the raster image in memory, lines, polygons and triangles. Pixel (x, y) is the cell around the integer point (x, y); the grids draw y pointing up as the lecture’s figures do.',
    'raster.images.title': 'Raster images',
    'raster.images.summary':
      'A framebuffer to paint: every cell’s coordinates, its RGBA value and its place in the ImageData array, y up versus y down.',
    'shading.title': 'Lighting and shading',
    'shading.intro':
      'Local illumination: the Phong model with its three terms, directional and point lights, flat, Gouraud and Phong shading, and Torrance and Sparrow’s microfacet model. All vectors point away from the surface point.',
    'shading.phong.title': 'The Phong model at one point',
    'shading.phong.summary':
      'Drag l and v at a surface point with normal n, r follows: the ambient, diffuse and specular terms with formula and numbers, the clamping at 0, and why only the highlight depends on the viewer.',
    'shading.terms.title': 'The three terms on a sphere',
    'shading.terms.summary':
      'Ambient only, diffuse only, specular only and the sum side by side; a directional or a point light, the light draggable.',
    'shading.interp.title': 'Flat, Gouraud and Phong shading',
    'shading.interp.summary':
      'The same mesh (sphere, torus, icosahedron) three times side by side: one colour per face, interpolated colours, interpolated normals; the normals shown, the lost highlight, and a difference image.',
    'shading.torrance.title': 'Torrance-Sparrow (Cook-Torrance)',
    'shading.torrance.summary':
      'The microfacet model with its three factors: the slope distribution D (roughness), the Fresnel term F and the geometric attenuation G, each over the angle, and a sphere beside Phong with a matched highlight.',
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
    widgets: [{ id: 'images', title: 'raster.images.title', summary: 'raster.images.summary' }],
    load: () => import('./raster'),
  },
  {
    id: 'shading',
    title: 'shading.title',
    intro: 'shading.intro',
    widgets: [
      { id: 'phong', title: 'shading.phong.title', summary: 'shading.phong.summary' },
      { id: 'terms', title: 'shading.terms.title', summary: 'shading.terms.summary' },
      { id: 'interp', title: 'shading.interp.title', summary: 'shading.interp.summary' },
      { id: 'torrance', title: 'shading.torrance.title', summary: 'shading.torrance.summary' },
    ],
    load: () => import('./shading'),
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
