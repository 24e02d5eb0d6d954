// Strings of the "painter's algorithm" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    scene: 'Szene',
    key: 'Sortieren nach',
    split: 'Polygone an den Ebenen der anderen teilen (BSP-Baum)',
    step: 'Schritt',
    layers: 'Getrennte Tiefenbereiche (funktioniert)',
    sticks: 'Zyklische Überlappung: drei Stäbe',
    pierce: 'Zwei Dreiecke durchdringen sich',
    long: 'Langes Polygon mit überlappendem Tiefenbereich',
    farthest: 'fernster Punkt',
    nearest: 'nächster Punkt',
    centroid: 'Mittelwert der Ecken',
    paintLabel:
      'Der Maleralgorithmus, 24 × 18 Pixel, y nach oben: das Bild nach jedem gemalten Polygon, falsche Pixel am Ende rot gekreuzt',
    zLabel: 'Das Bild des Z-Buffers derselben Polygone (die Referenz)',
    paintTitle: 'Maleralgorithmus',
    zTitle: 'Z-Buffer (Referenz)',
    orderTitle: 'Die Reihenfolge: von hinten nach vorn',
    colRank: 'Rang',
    colPoly: 'Polygon',
    colKey: 'Sortierwert (Abstand)',
    colPixels: 'Pixel',
    colPainted: 'gemalt',
    yes: 'ja',
    no: 'nein',
    wrongCount: 'Falsche Pixel gegenüber dem Z-Buffer: {w}.',
    rightCount: 'Falsche Pixel gegenüber dem Z-Buffer: 0 – das Bild stimmt.',
    costSort:
      'Aufwand: n = {n} Polygone sortieren, O(n log n), hier etwa {l} Vergleiche; dann jedes Polygon ganz malen (Überzeichnen).',
    costSplit:
      'Mit Teilen: {n} Polygone werden durch {c} Schnitte zu {m} Stücken; der BSP-Baum gibt für jeden Blickpunkt eine richtige Reihenfolge, kostet aber die Schnitte und mehr Polygone.',
    sayStart: 'Leeres Bild. {n} Polygone werden von hinten nach vorn gemalt.',
    sayStep: 'Schritt {k} von {n}: Polygon {p} (Sortierwert {d}) gemalt, {px} Pixel überschrieben.',
    sayDoneRight: 'Alle {n} gemalt: das Bild gleicht dem des Z-Buffers.',
    sayDoneWrong: 'Alle {n} gemalt: {w} Pixel zeigen ein anderes Polygon als der Z-Buffer (rot gekreuzt).',
    legend:
      'Rahmen: das zuletzt gemalte Polygon. Rote Kreuze (nach dem letzten Schritt): Pixel, die der Z-Buffer anders zeigt.',
    watchFail:
      'Der Maleralgorithmus sortiert ganze Polygone nach einem Abstand. Das versagt bei zyklischer Überlappung, bei sich durchdringenden Polygonen und wenn sich die Tiefenbereiche überlappen: kein Sortierwert ist immer richtig. Abhilfe: Polygone an den Ebenen der anderen teilen (BSP-Baum) – oder der Z-Buffer.',
  },
  {
    scene: 'Scene',
    key: 'Sort by',
    split: 'Split polygons along the others’ planes (BSP tree)',
    step: 'Step',
    layers: 'Separate depth ranges (works)',
    sticks: 'Cyclic overlap: three sticks',
    pierce: 'Two triangles pierce each other',
    long: 'Long polygon with an overlapping depth range',
    farthest: 'farthest point',
    nearest: 'nearest point',
    centroid: 'mean of the vertices',
    paintLabel:
      'The painter’s algorithm, 24 × 18 pixels, y up: the picture after each polygon painted, wrong pixels crossed in red at the end',
    zLabel: 'The z-buffer’s picture of the same polygons (the reference)',
    paintTitle: 'Painter’s algorithm',
    zTitle: 'Z-buffer (reference)',
    orderTitle: 'The order: back to front',
    colRank: 'Rank',
    colPoly: 'Polygon',
    colKey: 'Sort key (distance)',
    colPixels: 'Pixels',
    colPainted: 'painted',
    yes: 'yes',
    no: 'no',
    wrongCount: 'Wrong pixels against the z-buffer: {w}.',
    rightCount: 'Wrong pixels against the z-buffer: 0 – the picture is right.',
    costSort:
      'Cost: sorting n = {n} polygons, O(n log n), here about {l} comparisons; then painting every polygon whole (overdraw).',
    costSplit:
      'With splitting: {n} polygons become {m} pieces through {c} cuts; the BSP tree gives a right order from every viewpoint, at the cost of the cuts and more polygons.',
    sayStart: 'Empty picture. {n} polygons will be painted back to front.',
    sayStep: 'Step {k} of {n}: polygon {p} (sort key {d}) painted, {px} pixels overwritten.',
    sayDoneRight: 'All {n} painted: the picture equals the z-buffer’s.',
    sayDoneWrong: 'All {n} painted: {w} pixels show another polygon than the z-buffer (crossed in red).',
    legend:
      'Frame: the polygon painted last. Red crosses (after the last step): pixels the z-buffer shows differently.',
    watchFail:
      'The painter’s algorithm sorts whole polygons by one distance. That fails for cyclic overlap, for polygons that pierce each other and where depth ranges overlap: no sort key is always right. The remedy: split polygons along the others’ planes (BSP tree) – or the z-buffer.',
  },
);
