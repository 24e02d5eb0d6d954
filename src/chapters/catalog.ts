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
    'raytrace.title': 'Raytracing',
    'raytrace.intro':
      'Ein Strahl p(t) = e + t·d je Pixel: Schnitte mit Kugel, Dreieck und Ebene, Schatten, Spiegelung, Brechung und Fresnel, Antialiasing durch mehrere Strahlen je Pixel und die Beschleunigung mit BVH und k-d-Baum.',
    'raytrace.intersect.title': 'Strahlen und Schnittpunkte',
    'raytrace.sampling.title': 'Antialiasing durch Supersampling',
    'raytrace.sampling.summary': 'Die Abtastmuster (Gitter, zufällig, gejittert, gedrehtes Gitter, Poisson) in einem Pixel und ihre Wirkung auf eine treppige Kante, neben einem Strahl je Pixel.',
    'raytrace.accel.title': 'Beschleunigung: Brute Force, BVH, k-d-Baum',
    'raytrace.accel.summary': 'Dieselbe Szene mit und ohne BVH oder k-d-Baum: Renderzeit, Strahlen pro Sekunde, Knotenbesuche und Dreieckstests je Strahl, die Boxen Ebene für Ebene, O(p·n) gegen O(p·log n).',
    'raytrace.tracer.title': 'Der Raytracer',
    'raytrace.tracer.summary': 'Kugeln, Ebenen und ein Dreiecksnetz mit Schatten (und Akne), Spiegelung, Brechung, Fresnel und Flächenlicht; ein Klick zeigt den Strahlbaum eines Pixels.',
    'raytrace.intersect.summary': 'Auge, Strahl und Objekt ziehen; Kugel (Diskriminante, Wurzeln), Dreieck (Cramersche Regel) und Ebene, dann Innen-Test, mit den aktuellen Zahlen.',
    'practice.title': 'Üben',
    'practice.intro':
      'Aufgaben wie in der Klausur, aus einer Nummer erzeugt: dieselbe Nummer gibt dieselbe Aufgabe, ein Link teilt sie. Die Prüfung markiert falsche Felder und zeigt den ersten falschen Schritt der Musterlösung.',
    'practice.exercise.title': 'Aufgaben',
    'practice.exercise.summary': 'Eine Aufgabe je Thema und Schwierigkeit, mit Prüfung, Teilpunkten und Musterlösung Schritt für Schritt.',
    'practice.overview.title': 'Mein Fortschritt',
    'practice.overview.summary': 'Was geübt ist, was noch schwach ist, der Vorschlag für die nächste Aufgabe; Export und Import.',
  },
  {
    'raster.title': 'Rasterisation',
    'raster.intro':
      'How geometry becomes pixels: the raster image in memory, lines, polygons and triangles. Pixel (x, y) is the cell around the integer point (x, y); the grids draw y pointing up as the lecture’s figures do.',
    'raster.images.title': 'Raster images',
    'raster.images.summary':
      'A framebuffer to paint: every cell’s coordinates, its RGBA value and its place in the ImageData array, y up versus y down.',
    'raytrace.title': 'Ray tracing',
    'raytrace.intro':
      'One ray p(t) = e + t·d per pixel: intersections with sphere, triangle and plane, shadows, reflection, refraction and Fresnel, antialiasing with several rays per pixel, and acceleration with a BVH and a k-d tree.',
    'raytrace.intersect.title': 'Rays and intersections',
    'raytrace.sampling.title': 'Antialiasing by supersampling',
    'raytrace.sampling.summary': 'The sampling patterns (grid, random, jittered, rotated grid, Poisson) inside one pixel and their effect on a jagged edge, beside one ray per pixel.',
    'raytrace.accel.title': 'Acceleration: brute force, BVH, k-d tree',
    'raytrace.accel.summary': 'The same scene with and without a BVH or k-d tree: render time, rays per second, node visits and triangle tests per ray, the boxes level by level, O(p·n) against O(p·log n).',
    'raytrace.tracer.title': 'The ray tracer',
    'raytrace.tracer.summary': 'Spheres, planes and a triangle mesh with shadows (and acne), reflection, refraction, Fresnel and area light; a click shows a pixel’s ray tree.',
    'raytrace.intersect.summary': 'Drag eye, ray and object; sphere (discriminant, roots), triangle (Cramer’s rule) and plane, then inside test, with the current numbers.',
    'practice.title': 'Practice',
    'practice.intro':
      'Exam-style exercises made from a number: the same number gives the same exercise, a link shares it. Checking marks the wrong fields and points at the first wrong step of the worked solution.',
    'practice.exercise.title': 'Exercises',
    'practice.exercise.summary': 'One exercise per topic and difficulty, with checking, partial credit and a step-by-step worked solution.',
    'practice.overview.title': 'My progress',
    'practice.overview.summary': 'What is practised, what is still weak, the suggested next exercise; export and import.',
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
    id: 'raytrace',
    title: 'raytrace.title',
    intro: 'raytrace.intro',
    widgets: [
      { id: 'intersect', title: 'raytrace.intersect.title', summary: 'raytrace.intersect.summary' },
      { id: 'tracer', title: 'raytrace.tracer.title', summary: 'raytrace.tracer.summary' },
      { id: 'sampling', title: 'raytrace.sampling.title', summary: 'raytrace.sampling.summary' },
      { id: 'accel', title: 'raytrace.accel.title', summary: 'raytrace.accel.summary' },
    ],
    load: () => import('./raytrace'),
  },
  // Not a lecture chapter: self-study across all of them, always last.
  {
    id: 'practice',
    title: 'practice.title',
    intro: 'practice.intro',
    widgets: [
      { id: 'exercise', title: 'practice.exercise.title', summary: 'practice.exercise.summary' },
      { id: 'overview', title: 'practice.overview.title', summary: 'practice.overview.summary' },
    ],
    load: () => import('./practice'),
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
