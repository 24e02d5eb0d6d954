// The lecture's chapters in order, with the widgets that exist: titles live here (small, in the first bundle);
// the intros and summaries (catalog-texts.ts) and the widgets themselves load lazily.
import { defineMessages } from '../services/i18n';
import type { catalogText } from './catalog-texts';
import type { WidgetDef } from '../widgets/types';

export const catalogMsg = defineMessages(
  {
    'colour.title': 'Farbmodelle',
    'colour.pickers.title': 'Verknüpfte Farbwähler',
    'colour.mixing.title': 'Additiv und subtraktiv mischen',
    'colour.solids.title': 'RGB-Würfel und HSV-Sechseckpyramide',
    'colour.interpolation.title': 'Interpolation hängt vom Farbmodell ab',
    'transform.title': 'Transformationen',
    'transform.homogeneous.title': 'Homogene Koordinaten',
    'transform.compose2d.title': 'Verkettung in 2D',
    'transform.compose3d.title': 'Verkettung in 3D',
    'transform.hierarchy.title': 'Transformationshierarchie',
    'transform.rotations.title': 'Drehungen im Vergleich',
    'transform.interpolate.title': 'Drehungen interpolieren',
    'raster.title': 'Rasterisierung',
    'raster.images.title': 'Rasterbilder',
    'raytrace.title': 'Raytracing',
    'raytrace.intersect.title': 'Strahlen und Schnittpunkte',
    'raytrace.sampling.title': 'Antialiasing durch Supersampling',
    'raytrace.accel.title': 'Beschleunigung: Brute Force, BVH, k-d-Baum',
    'raytrace.tracer.title': 'Der Raytracer',
    'raytrace.brdf.title': 'BRDFs: was fₛ bedeutet',
    'practice.title': 'Üben',
    'practice.exercise.title': 'Aufgaben',
    'practice.overview.title': 'Mein Fortschritt',
    'practice.exam.title': 'Prüfungsmodus',
    'practice.sets.title': 'Aufgabensätze für Lehrende',
    'viewing.title': 'Kamera und Projektion',
    'viewing.camera.title': 'Die Kamera',
    'viewing.simple.title': 'Einfache Projektionen: auf z = 0 und z = 1',
    'viewing.projection.title': 'Projektionen',
    'viewing.clipping.title': 'Clipping',
    'viewing.pipeline.title': 'Die Pipeline Stufe für Stufe',
    'texture.title': 'Texturen',
    'texture.param.title': 'Parametrisierung: von der Oberfläche ins Texturquadrat',
    'texture.magnify.title': 'Vergrößern: nächster Nachbar gegen bilinear',
    'texture.minify.title': 'Verkleinern: Aliasing und Pixel-Footprint',
    'texture.perspective.title': 'Perspektivisch korrekt gegen affin',
    'texture.mipmap.title': 'Die Mip-Map-Pyramide und trilineare Filterung',
    'visibility.title': 'Sichtbarkeit und Transparenz',
    'visibility.painter.title': 'Der Maleralgorithmus und wo er versagt',
    'visibility.zbuffer.title': 'Der Z-Buffer Schritt für Schritt',
    'visibility.depth.title': 'Tiefengenauigkeit und Z-Fighting',
    'visibility.backface.title': 'Back-Face-Culling',
    'visibility.blending.title': 'Alpha-Blending: die Reihenfolge zählt',
    'visibility.transparency.title': 'Verdeckung mit Transparenz',
    'tonemap.title': 'Tonemapping',
    'tonemap.problem.title': 'Das Problem: Dynamikumfang',
    'tonemap.global.title': 'Globale Operatoren und ihre Kurven',
    'tonemap.local.title': 'Lokale Operatoren',
    'tonemap.compare.title': 'Global gegen lokal',
    'vr.title': 'Virtuelle Realität und Stereo',
    'vr.stereo.title': 'Stereo-Rendering: zwei Kameras',
    'vr.methods.title': '3D-Brillen und andere Verfahren',
    'vr.hmd.title': 'HMD und AR',
    'vr.parallax.title': 'Parallaxe und Bildschirm',
    'vr.cues.title': 'Tiefenhinweise',
    'vr.latency.title': 'Tracking und Latenz',
    'shading.title': 'Beleuchtung und Schattierung',
    'shading.matter.title': 'Licht trifft Materie; lokale und globale Beleuchtung',
    'shading.phong.title': 'Das Phong-Modell an einem Punkt',
    'shading.terms.title': 'Die drei Terme auf einer Kugel',
    'shading.interp.title': 'Flat-, Gouraud- und Phong-Shading',
    'shading.torrance.title': 'Torrance-Sparrow (Cook-Torrance)',
    'raster.lines.title': 'Linien: Brute Force und Bresenham',
    'raster.bresenham.title': 'Bresenham Schritt für Schritt',
    'raster.gouraud.title': 'Gouraud entlang der Scanline',
    'raster.triangles.title': 'Dreiecke mit Kantenfunktionen',
    'raster.antialias.title': 'Kantenglättung bei Linien (Antialiasing)',
    'raster.scanline.title': 'Scanline-Füllung mit ET und AET',
  },
  {
    'colour.title': 'Colour models',
    'colour.pickers.title': 'Linked colour pickers',
    'colour.mixing.title': 'Additive and subtractive mixing',
    'colour.solids.title': 'The RGB cube and the HSV cone',
    'colour.interpolation.title': 'Interpolation depends on the colour model',
    'transform.title': 'Transformations',
    'transform.homogeneous.title': 'Homogeneous coordinates',
    'transform.compose2d.title': 'Composition in 2D',
    'transform.compose3d.title': 'Composition in 3D',
    'transform.hierarchy.title': 'Transformation hierarchy',
    'transform.rotations.title': 'Rotations compared',
    'transform.interpolate.title': 'Interpolating rotations',
    'raster.title': 'Rasterisation',
    'raster.images.title': 'Raster images',
    'raytrace.title': 'Ray tracing',
    'raytrace.intersect.title': 'Rays and intersections',
    'raytrace.sampling.title': 'Antialiasing by supersampling',
    'raytrace.accel.title': 'Acceleration: brute force, BVH, k-d tree',
    'raytrace.tracer.title': 'The ray tracer',
    'raytrace.brdf.title': 'BRDFs: what fₛ means',
    'practice.title': 'Practice',
    'practice.exercise.title': 'Exercises',
    'practice.overview.title': 'My progress',
    'practice.exam.title': 'Exam mode',
    'practice.sets.title': 'Exercise sets for lecturers',
    'viewing.title': 'Camera and projection',
    'viewing.camera.title': 'The camera',
    'viewing.simple.title': 'Simple projections: onto z = 0 and z = 1',
    'viewing.projection.title': 'Projections',
    'viewing.clipping.title': 'Clipping',
    'viewing.pipeline.title': 'The pipeline stage by stage',
    'texture.title': 'Textures',
    'texture.param.title': 'Parametrisation: from the surface to the texture square',
    'texture.magnify.title': 'Magnification: nearest vs bilinear',
    'texture.minify.title': 'Minification: aliasing and the pixel footprint',
    'texture.perspective.title': 'Perspective-correct vs affine',
    'texture.mipmap.title': 'The mip-map pyramid and trilinear filtering',
    'visibility.title': 'Visibility and transparency',
    'visibility.painter.title': 'The painter’s algorithm and where it fails',
    'visibility.zbuffer.title': 'The z-buffer step by step',
    'visibility.depth.title': 'Depth precision and z-fighting',
    'visibility.backface.title': 'Back-face culling',
    'visibility.blending.title': 'Alpha blending: the order matters',
    'visibility.transparency.title': 'Occlusion with transparency',
    'tonemap.title': 'Tone mapping',
    'tonemap.problem.title': 'The problem: dynamic range',
    'tonemap.global.title': 'Global operators and their curves',
    'tonemap.local.title': 'Local operators',
    'tonemap.compare.title': 'Global against local',
    'vr.title': 'Virtual reality and stereo',
    'vr.stereo.title': 'Stereo rendering: two cameras',
    'vr.methods.title': '3D glasses and other methods',
    'vr.hmd.title': 'HMD and AR',
    'vr.parallax.title': 'Parallax and the screen',
    'vr.cues.title': 'Depth cues',
    'vr.latency.title': 'Tracking and latency',
    'shading.title': 'Lighting and shading',
    'shading.matter.title': 'Light meeting matter; local and global illumination',
    'shading.phong.title': 'The Phong model at one point',
    'shading.terms.title': 'The three terms on a sphere',
    'shading.interp.title': 'Flat, Gouraud and Phong shading',
    'shading.torrance.title': 'Torrance-Sparrow (Cook-Torrance)',
    'raster.lines.title': 'Lines: brute force and Bresenham',
    'raster.bresenham.title': 'Bresenham step by step',
    'raster.gouraud.title': 'Gouraud along the scanline',
    'raster.triangles.title': 'Triangles with edge functions',
    'raster.antialias.title': 'Antialiased lines',
    'raster.scanline.title': 'Scanline fill with ET and AET',
  },
);

type CatalogKey = Parameters<typeof catalogMsg.t>[0];
export type TextKey = Parameters<typeof catalogText.t>[0];

export interface WidgetEntry {
  id: string;
  title: CatalogKey;
  summary: TextKey;
}

export interface ChapterEntry {
  id: string;
  title: CatalogKey;
  intro: TextKey;
  widgets: readonly WidgetEntry[];
  load: () => Promise<{ widgets: Readonly<Record<string, WidgetDef>> }>;
}

/** The chapters that have widgets, in the lecture's order (colour, transformations, rasterisation, …). */
export const CHAPTERS: readonly ChapterEntry[] = [
  {
    id: 'colour',
    title: 'colour.title',
    intro: 'colour.intro',
    widgets: [
      { id: 'pickers', title: 'colour.pickers.title', summary: 'colour.pickers.summary' },
      { id: 'mixing', title: 'colour.mixing.title', summary: 'colour.mixing.summary' },
      { id: 'solids', title: 'colour.solids.title', summary: 'colour.solids.summary' },
      { id: 'interpolation', title: 'colour.interpolation.title', summary: 'colour.interpolation.summary' },
    ],
    load: () => import('./colour'),
  },
  {
    id: 'transform',
    title: 'transform.title',
    intro: 'transform.intro',
    widgets: [
      { id: 'homogeneous', title: 'transform.homogeneous.title', summary: 'transform.homogeneous.summary' },
      { id: 'compose2d', title: 'transform.compose2d.title', summary: 'transform.compose2d.summary' },
      { id: 'compose3d', title: 'transform.compose3d.title', summary: 'transform.compose3d.summary' },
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
  {
    id: 'viewing',
    title: 'viewing.title',
    intro: 'viewing.intro',
    widgets: [
      { id: 'camera', title: 'viewing.camera.title', summary: 'viewing.camera.summary' },
      { id: 'simple', title: 'viewing.simple.title', summary: 'viewing.simple.summary' },
      { id: 'projection', title: 'viewing.projection.title', summary: 'viewing.projection.summary' },
      { id: 'clipping', title: 'viewing.clipping.title', summary: 'viewing.clipping.summary' },
      { id: 'pipeline', title: 'viewing.pipeline.title', summary: 'viewing.pipeline.summary' },
    ],
    load: () => import('./viewing'),
  },
  {
    id: 'texture',
    title: 'texture.title',
    intro: 'texture.intro',
    widgets: [
      { id: 'param', title: 'texture.param.title', summary: 'texture.param.summary' },
      { id: 'minify', title: 'texture.minify.title', summary: 'texture.minify.summary' },
      { id: 'magnify', title: 'texture.magnify.title', summary: 'texture.magnify.summary' },
      { id: 'perspective', title: 'texture.perspective.title', summary: 'texture.perspective.summary' },
      { id: 'mipmap', title: 'texture.mipmap.title', summary: 'texture.mipmap.summary' },
    ],
    load: () => import('./texture'),
  },
  {
    id: 'visibility',
    title: 'visibility.title',
    intro: 'visibility.intro',
    widgets: [
      { id: 'painter', title: 'visibility.painter.title', summary: 'visibility.painter.summary' },
      { id: 'zbuffer', title: 'visibility.zbuffer.title', summary: 'visibility.zbuffer.summary' },
      { id: 'depth', title: 'visibility.depth.title', summary: 'visibility.depth.summary' },
      { id: 'backface', title: 'visibility.backface.title', summary: 'visibility.backface.summary' },
      { id: 'blending', title: 'visibility.blending.title', summary: 'visibility.blending.summary' },
      {
        id: 'transparency',
        title: 'visibility.transparency.title',
        summary: 'visibility.transparency.summary',
      },
    ],
    load: () => import('./visibility'),
  },
  {
    id: 'tonemap',
    title: 'tonemap.title',
    intro: 'tonemap.intro',
    widgets: [
      { id: 'problem', title: 'tonemap.problem.title', summary: 'tonemap.problem.summary' },
      { id: 'global', title: 'tonemap.global.title', summary: 'tonemap.global.summary' },
      { id: 'local', title: 'tonemap.local.title', summary: 'tonemap.local.summary' },
      { id: 'compare', title: 'tonemap.compare.title', summary: 'tonemap.compare.summary' },
    ],
    load: () => import('./tonemap'),
  },
  {
    id: 'vr',
    title: 'vr.title',
    intro: 'vr.intro',
    widgets: [
      { id: 'stereo', title: 'vr.stereo.title', summary: 'vr.stereo.summary' },
      { id: 'methods', title: 'vr.methods.title', summary: 'vr.methods.summary' },
      { id: 'hmd', title: 'vr.hmd.title', summary: 'vr.hmd.summary' },
      { id: 'parallax', title: 'vr.parallax.title', summary: 'vr.parallax.summary' },
      { id: 'cues', title: 'vr.cues.title', summary: 'vr.cues.summary' },
      { id: 'latency', title: 'vr.latency.title', summary: 'vr.latency.summary' },
    ],
    load: () => import('./vr'),
  },
  {
    id: 'shading',
    title: 'shading.title',
    intro: 'shading.intro',
    widgets: [
      { id: 'matter', title: 'shading.matter.title', summary: 'shading.matter.summary' },
      { id: 'phong', title: 'shading.phong.title', summary: 'shading.phong.summary' },
      { id: 'terms', title: 'shading.terms.title', summary: 'shading.terms.summary' },
      { id: 'interp', title: 'shading.interp.title', summary: 'shading.interp.summary' },
      { id: 'torrance', title: 'shading.torrance.title', summary: 'shading.torrance.summary' },
    ],
    load: () => import('./shading'),
  },
  {
    id: 'raytrace',
    title: 'raytrace.title',
    intro: 'raytrace.intro',
    widgets: [
      { id: 'intersect', title: 'raytrace.intersect.title', summary: 'raytrace.intersect.summary' },
      { id: 'tracer', title: 'raytrace.tracer.title', summary: 'raytrace.tracer.summary' },
      { id: 'brdf', title: 'raytrace.brdf.title', summary: 'raytrace.brdf.summary' },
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
      { id: 'exam', title: 'practice.exam.title', summary: 'practice.exam.summary' },
      { id: 'sets', title: 'practice.sets.title', summary: 'practice.sets.summary' },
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
