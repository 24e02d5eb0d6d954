// Strings of the "pipeline stage by stage" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    rot: 'Drehung des Modells um y (Grad)',
    tz: 'Verschiebung des Modells in z',
    stage: 'Stufe',
    s_model: 'Modellkoordinaten',
    s_world: 'Weltkoordinaten: M · p',
    s_camera: 'Kamerakoordinaten: V · M · p',
    s_clip: 'Clip-Koordinaten: P · V · M · p',
    s_clipping: 'Clipping an der Near-Ebene (z ≥ −w)',
    s_ndc: 'NDC: Division durch w',
    s_screen: 'Bildschirm: Viewport (y nach unten, Tiefe in [0, 1])',
    s_raster: 'Rasterisierung mit Tiefenpuffer',
    space: 'Raum',
    model: 'Modell',
    world: 'Welt',
    camera: 'Kamera',
    clip: 'Clip',
    ndc: 'NDC',
    screen: 'Bildschirm',
    clipped: 'geclippt',
    tableCaption:
      'Jede Ecke in jedem Raum, die Räume in der Reihenfolge der Pipeline (bis zur aktuellen Stufe)',
    viewLabel: 'Ansicht des Raums der aktuellen Stufe',
    lighting:
      'Hier wird beleuchtet, in Welt- bzw. Kamerakoordinaten: die Zusammenfassung sagt „vor der projektiven Transformation die Beleuchtung“; diese Pipeline beleuchtet pro Ecke (Gouraud; Normalen werden mit der inversen Transponierten transformiert).',
    polygon: 'Nach dem Clipping: {n} Ecken (ein Fächer aus {t} {t|Dreieck|Dreiecken}).',
    convention:
      'Kamera bei (0, 1, 4) mit Blick auf den Ursprung, perspektivisch mit fovy 60°, n = 1, f = 20, Bild {w} × {h}. Spaltenvektoren; der letzte Faktor wirkt zuerst.',
    say: 'Stufe {k} von {n}: {stage}. {detail}',
  },
  {
    rot: 'Model rotation about y (degrees)',
    tz: 'Model translation in z',
    stage: 'Stage',
    s_model: 'Model coordinates',
    s_world: 'World coordinates: M · p',
    s_camera: 'Camera coordinates: V · M · p',
    s_clip: 'Clip coordinates: P · V · M · p',
    s_clipping: 'Clipping against the near plane (z ≥ −w)',
    s_ndc: 'NDC: divide by w',
    s_screen: 'Screen: viewport (y down, depth in [0, 1])',
    s_raster: 'Rasterisation with a depth buffer',
    space: 'Space',
    model: 'Model',
    world: 'World',
    camera: 'Camera',
    clip: 'Clip',
    ndc: 'NDC',
    screen: 'Screen',
    clipped: 'clipped',
    tableCaption:
      'Every vertex in every space, the spaces in the order of the pipeline (up to the current stage)',
    viewLabel: 'View of the current stage’s space',
    lighting:
      'Lighting happens here, in world or camera coordinates: the summary says “lighting before the projective transformation”; this pipeline lights per vertex (Gouraud; normals transform with the inverse transpose).',
    polygon: 'After clipping: {n} vertices (a fan of {t} {t|triangle|triangles}).',
    convention:
      'Camera at (0, 1, 4) looking at the origin, perspective with fovy 60°, n = 1, f = 20, image {w} × {h}. Column vectors; the last factor acts first.',
    say: 'Stage {k} of {n}: {stage}. {detail}',
  },
);
