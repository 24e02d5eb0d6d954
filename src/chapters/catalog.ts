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
    'viewing.title': 'Kamera und Projektion',
    'viewing.intro':
      'Von der Welt auf den Bildschirm: die Kamera (e, g, t → u, v, w), orthografische und perspektivische Projektion, Clipping und die Viewing-Pipeline Stufe für Stufe. Die Kamera blickt entlang −z (OpenGL), NDC ist [−1, 1]³.',
    'viewing.camera.title': 'Die Kamera',
    'viewing.camera.summary': 'Auge, Ziel und Oben-Vektor ziehen; die Basis u, v, w, die Viewing-Matrix mit Zahlen und das Bild der Kamera.',
    'viewing.projection.title': 'Projektionen',
    'viewing.projection.summary': 'Orthografisch und perspektivisch: Sichtvolumen, Matrizen mit Zahlen und ein Punkt durch Clip-, NDC- und Bildschirmkoordinaten.',
    'viewing.clipping.title': 'Clipping',
    'viewing.clipping.summary': 'Cohen-Sutherland für Linien, Sutherland-Hodgman für Polygone Schritt für Schritt, dann an der Near-Ebene in 3D.',
    'viewing.pipeline.title': 'Die Pipeline Stufe für Stufe',
    'viewing.pipeline.summary': 'Ein Dreieck durch Modell-, Welt-, Kamera-, Clip-, NDC- und Bildschirmkoordinaten, mit Tabelle und Ansicht jeder Stufe.',
  },
  {
    'raster.title': 'Rasterisation',
    'raster.intro':
      'How geometry becomes pixels: the raster image in memory, lines, polygons and triangles. Pixel (x, y) is the cell around the integer point (x, y); the grids draw y pointing up as the lecture’s figures do.',
    'raster.images.title': 'Raster images',
    'raster.images.summary':
      'A framebuffer to paint: every cell’s coordinates, its RGBA value and its place in the ImageData array, y up versus y down.',
    'viewing.title': 'Camera and projection',
    'viewing.intro':
      'From the world to the screen: the camera (e, g, t → u, v, w), orthographic and perspective projection, clipping and the viewing pipeline stage by stage. The camera looks down −z (OpenGL), NDC is [−1, 1]³.',
    'viewing.camera.title': 'The camera',
    'viewing.camera.summary': 'Drag eye, target and up; the basis u, v, w, the viewing matrix with numbers and the camera’s image.',
    'viewing.projection.title': 'Projections',
    'viewing.projection.summary': 'Orthographic and perspective: the view volume, the matrices with numbers and a point through clip, NDC and screen coordinates.',
    'viewing.clipping.title': 'Clipping',
    'viewing.clipping.summary': 'Cohen-Sutherland for lines and Sutherland-Hodgman for polygons step by step, then against the near plane in 3D.',
    'viewing.pipeline.title': 'The pipeline stage by stage',
    'viewing.pipeline.summary': 'One triangle through model, world, camera, clip, NDC and screen coordinates, with a table and a view of each stage.',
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
    id: 'viewing',
    title: 'viewing.title',
    intro: 'viewing.intro',
    widgets: [
      { id: 'camera', title: 'viewing.camera.title', summary: 'viewing.camera.summary' },
      { id: 'projection', title: 'viewing.projection.title', summary: 'viewing.projection.summary' },
      { id: 'clipping', title: 'viewing.clipping.title', summary: 'viewing.clipping.summary' },
      { id: 'pipeline', title: 'viewing.pipeline.title', summary: 'viewing.pipeline.summary' },
    ],
    load: () => import('./viewing'),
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
