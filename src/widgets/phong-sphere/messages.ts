// Strings of the "three terms on a sphere" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    lightKind: 'Lichtart',
    k_point: 'Punktlicht',
    k_directional: 'gerichtetes Licht',
    lightX: 'Licht x',
    lightY: 'Licht y',
    lightZ: 'Licht z (zum Betrachter hin positiv)',
    ns: 'Glanzexponent n_{s}',
    ka: 'k_{ambient} (Farbe)',
    kd: 'k_{diffuse} (Farbe)',
    ks: 'k_{specular} (Farbe)',
    ia: 'Umgebungslicht I_{ambient}',
    il: 'Lichtintensität I_{in}',
    ambient: 'nur ambient',
    diffuse: 'nur diffus',
    specular: 'nur spekular',
    sum: 'Summe',
    viewLabel: 'Kugel, {term}, beleuchtet von {kind} bei ({x}, {y}, {z})',
    lightHandle: '{kind} bei x = {x}, y = {y}',
    handleHelp:
      'Das Licht (Kreis in der Summen-Ansicht) ziehen oder mit den Pfeiltasten verschieben (0.05, mit Umschalt 0.25).',
    setup: 'Aufbau',
    setupText:
      'Orthografische Sicht auf die Einheitskugel: Für jedes Pixel (x, y) ist der Punkt p = n = (x, y, √(1 − x² − y²)) exakt bekannt, der Betrachter liegt in Richtung v = (0, 0, 1).',
    directional:
      'Gerichtetes Licht: l ist überall gleich, die halbe Kugel zum Licht ist beleuchtet. Das Glanzlicht liegt dort, wo n = h = (l + v)/|l + v|.',
    point:
      'Punktlicht: l = (L − p)/|L − p| ändert sich von Punkt zu Punkt; ein nahes Licht beleuchtet weniger als die halbe Kugel.',
    highlight: 'Hellstes Pixel der Summe',
    highlightAt: 'Spalte {col}, Zeile {row} (Kugelpunkt x = {x}, y = {y})',
    predicted: 'Vorhergesagtes Glanzlicht n = h',
    none: '—',
    say: '{kind} bei ({x}, {y}, {z}). Das hellste Pixel der Summe liegt bei x = {hx}, y = {hy} auf der Kugel.',
    watchAmbient:
      'Die Zusammenfassung schreibt L_{ambient} = k_{ambient} + I_{ambient}; richtig ist das Produkt k_{ambient} · I_{ambient}. Dass die ambiente Kugel gleichmäßig gefärbt ist, unterscheidet die beiden nicht (das wäre sie mit beiden). Aber die Summe kann über 1 steigen (k = 0.8 und I = 0.5 ergeben 1.3, das Produkt 0.4) und bliebe k_{ambient}, auch wenn I_{ambient} = 0 ist; das Produkt wächst mit dem Licht: halbes I_{ambient}, halb so helle ambiente Kugel.',
    presenter: 'Präsentationsmodus: → / ← drehen das Licht um die Blickachse, Pos1 setzt zurück.',
    resetAll: 'Alles zurücksetzen',
    behindNote: 'Das Licht liegt hinter der Kugel (z < 0).',
  },
  {
    lightKind: 'Light type',
    k_point: 'point light',
    k_directional: 'directional light',
    lightX: 'Light x',
    lightY: 'Light y',
    lightZ: 'Light z (positive towards the viewer)',
    ns: 'Shininess n_{s}',
    ka: 'k_{ambient} (colour)',
    kd: 'k_{diffuse} (colour)',
    ks: 'k_{specular} (colour)',
    ia: 'Ambient light I_{ambient}',
    il: 'Light intensity I_{in}',
    ambient: 'ambient only',
    diffuse: 'diffuse only',
    specular: 'specular only',
    sum: 'sum',
    viewLabel: 'Sphere, {term}, lit by a {kind} at ({x}, {y}, {z})',
    lightHandle: '{kind} at x = {x}, y = {y}',
    handleHelp:
      'Drag the light (the circle in the sum view) or move it with the arrow keys (0.05, with Shift 0.25).',
    setup: 'Set-up',
    setupText:
      'An orthographic view of the unit sphere: for every pixel (x, y) the point p = n = (x, y, √(1 − x² − y²)) is known exactly, and the viewer lies in the direction v = (0, 0, 1).',
    directional:
      'Directional light: l is the same everywhere, and the half of the sphere facing the light is lit. The highlight sits where n = h = (l + v)/|l + v|.',
    point:
      'Point light: l = (L − p)/|L − p| changes from point to point; a near light lights less than half the sphere.',
    highlight: 'Brightest pixel of the sum',
    highlightAt: 'column {col}, row {row} (sphere point x = {x}, y = {y})',
    predicted: 'Predicted highlight n = h',
    none: '—',
    say: '{kind} at ({x}, {y}, {z}). The brightest pixel of the sum is at x = {hx}, y = {hy} on the sphere.',
    watchAmbient:
      'The summary writes L_{ambient} = k_{ambient} + I_{ambient}; correct is the product k_{ambient} · I_{ambient}. That the ambient sphere is one flat colour does not tell them apart (it would be with either). But the sum can exceed 1 (k = 0.8 and I = 0.5 give 1.3, the product 0.4) and would stay k_{ambient} even with I_{ambient} = 0; the product scales with the light: halve I_{ambient} and the ambient sphere is half as bright.',
    presenter: 'Presenter mode: → / ← turn the light about the viewing axis, Home resets.',
    resetAll: 'Reset all',
    behindNote: 'The light is behind the sphere (z < 0).',
  },
);
