// The lecture's chapters in order, with the widgets that exist: titles live here (small, in the first bundle),
// the widgets themselves load lazily per chapter.
import { defineMessages } from '../app/i18n';
import type { WidgetDef } from '../widgets/types';

export const catalogMsg = defineMessages(
  {
    'transform.title': 'Transformationen',
    'transform.intro':
      'Affine Abbildungen in homogenen Koordinaten: Translation, Skalierung, Spiegelung, Rotation und Scherung in 2D und 3D, ihre Verkettung, die Transformationshierarchie und drei Arten, eine Drehung zu beschreiben. Überall gilt: Spaltenvektoren, p′ = M·p, im Produkt wirkt der letzte Faktor zuerst.',
    'transform.homogeneous.title': 'Homogene Koordinaten',
    'transform.homogeneous.summary':
      'Der Punkt (x, y) als (x, y, 1), eine 3×3-Matrix darauf und x ↦ A·x + t aus ihr abgelesen; warum eine Verschiebung die dritte Koordinate braucht und warum (x², y²) keine Matrix ist.',
    'transform.compose2d.title': 'Verkettung in 2D',
    'transform.compose2d.summary':
      'Ein Stapel von Operationen, ihre Matrizen, das laufende Produkt und das F nach jedem Teilprodukt, Schritt für Schritt von rechts nach links, als bewegtes Objekt oder als bewegte Achsen gelesen.',
    'transform.hierarchy.title': 'Transformationshierarchie',
    'transform.hierarchy.summary':
      'Ein Roboterarm als Szenengraph: lokale Matrix jedes Knotens, die Kette der Produkte bis zur Weltmatrix; wer den Elternknoten dreht, nimmt die Kinder mit.',
    'transform.rotations.title': 'Drehungen im Vergleich',
    'transform.rotations.summary':
      'Euler-Winkel R = Rx(α)·Ry(β)·Rz(γ) mit Kardanringen und Gimbal Lock; Achse und Winkel mit P, I − P und Q nach Rodrigues; dieselbe Drehung als Quaternion, mit dem Skalar zuerst wie in der Vorlesung und als [x, y, z, w] wie in gl-matrix.',
    'transform.interpolate.title': 'Drehungen interpolieren',
    'transform.interpolate.summary':
      'Zwischen zwei Orientierungen: lineare Interpolation der Euler-Winkel neben Slerp der Quaternionen, mit dem Weg der Körperachse und dem gedrehten Winkel.',
    'raster.title': 'Rasterisierung',
    'raster.intro':
      'Wie aus Geometrie Pixel werden: das Rasterbild im Speicher, Linien, Polygone und Dreiecke. Pixel (x, y) ist die Zelle um den ganzzahligen Punkt (x, y); die Gitter zeichnen y nach oben wie die Abbildungen der Vorlesung.',
    'raster.images.title': 'Rasterbilder',
    'raster.images.summary':
      'Ein Bildspeicher zum Bemalen: Koordinaten jeder Zelle, ihr RGBA-Wert und ihr Platz im ImageData-Array, y nach oben gegenüber y nach unten.',
  },
  {
    'transform.title': 'Transformations',
    'transform.intro':
      'Affine maps in homogeneous coordinates: translation, scaling, reflection, rotation and shear in 2D and 3D, their composition, the transformation hierarchy and three ways to describe a rotation. Everywhere: column vectors, p′ = M·p, the last factor of a product acts first.',
    'transform.homogeneous.title': 'Homogeneous coordinates',
    'transform.homogeneous.summary':
      'The point (x, y) as (x, y, 1), a 3×3 matrix acting on it and x ↦ A·x + t read off it; why a translation needs the third coordinate, and why (x², y²) is no matrix.',
    'transform.compose2d.title': 'Composition in 2D',
    'transform.compose2d.summary':
      'A stack of operations, their matrices, the running product and the F after every partial product, step by step right to left, read as a moving object or as moving axes.',
    'transform.hierarchy.title': 'Transformation hierarchy',
    'transform.hierarchy.summary':
      'A robot arm as a scene graph: each node’s local matrix, the chain of products up to the world matrix; turning a parent carries its children along.',
    'transform.rotations.title': 'Rotations compared',
    'transform.rotations.summary':
      'Euler angles R = Rx(α)·Ry(β)·Rz(γ) with gimbal rings and gimbal lock; axis and angle with Rodrigues’ P, I − P and Q; the same turn as a quaternion, scalar first as in the lecture and as [x, y, z, w] as in gl-matrix.',
    'transform.interpolate.title': 'Interpolating rotations',
    'transform.interpolate.summary':
      'Between two orientations: linear interpolation of the Euler angles beside slerp of the quaternions, with the path of the body axis and the angle turned.',
    'raster.title': 'Rasterisation',
    'raster.intro':
      'How geometry becomes pixels: the raster image in memory, lines, polygons and triangles. Pixel (x, y) is the cell around the integer point (x, y); the grids draw y pointing up as the lecture’s figures do.',
    'raster.images.title': 'Raster images',
    'raster.images.summary':
      'A framebuffer to paint: every cell’s coordinates, its RGBA value and its place in the ImageData array, y up versus y down.',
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
    id: 'transform',
    title: 'transform.title',
    intro: 'transform.intro',
    widgets: [
      { id: 'homogeneous', title: 'transform.homogeneous.title', summary: 'transform.homogeneous.summary' },
      { id: 'compose2d', title: 'transform.compose2d.title', summary: 'transform.compose2d.summary' },
      { id: 'hierarchy', title: 'transform.hierarchy.title', summary: 'transform.hierarchy.summary' },
      { id: 'rotations', title: 'transform.rotations.title', summary: 'transform.rotations.summary' },
      { id: 'interpolate', title: 'transform.interpolate.title', summary: 'transform.interpolate.summary' },
    ],
    load: () => import('./transform'),
  },
  {
    id: 'raster',
    title: 'raster.title',
    intro: 'raster.intro',
    widgets: [{ id: 'images', title: 'raster.images.title', summary: 'raster.images.summary' }],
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
