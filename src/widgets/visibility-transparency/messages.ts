// Strings of the "occlusion with transparency" widget.
import { defineMessages } from '../../services/i18n';
import { ORDER_LABELS } from '../kit/orders';

export const msg = defineMessages(
  {
    strategy: 'Strategie',
    painter: 'Maleralgorithmus für alles',
    sorted: 'Z-Buffer, dann transparente sortiert',
    unsorted: 'Z-Buffer, dann transparente unsortiert',
    peeling: 'Depth Peeling',
    wboit: 'Weighted Blended OIT',
    layout: 'Szene',
    pierce: 'A, B, C durchdringen sich',
    apart: 'A, B, C hintereinander',
    view: 'Kamera',
    front: 'von vorn',
    side: 'von der Seite',
    top: 'von oben',
    alpha: 'Deckkraft α der transparenten Objekte',
    order: 'Reihenfolge der transparenten Objekte beim Zeichnen',
    ...ORDER_LABELS,
    layers: 'Schichten beim Depth Peeling (k)',
    imgStrategy: 'Gewählte Strategie',
    imgReference: 'Exakte Referenz',
    imgDiff: 'Differenz (|Δ| × 4)',
    labelStrategy:
      'Die Szene mit {s}: ein grauer Boden und eine orange Kiste (deckend), eine rote Kugel A, ein grüner Würfel B und ein blaues Quadrat C (transparent)',
    labelReference:
      'Dieselbe Szene exakt: die Fragmente jedes Pixels nach Tiefe sortiert und von hinten nach vorn überblendet',
    labelDiff:
      'Die Differenz der beiden Bilder je Kanal, 4-fach verstärkt: schwarz, wo sie übereinstimmen, hell, wo sie abweichen',
    result: '{s}: RMS-Fehler {e} (von 255), Zeit {t} ms.',
    needed:
      'Diese Ansicht hat bis zu {m} transparente Schichten vor dem Deckenden; Depth Peeling braucht so viele Durchgänge.',
    peeled: 'Depth Peeling: {k} von {m} nötigen Schichten gezeichnet.',
    tableCaption: 'Alle Strategien gegen die exakte Referenz (Zeit gemessen: der Median wiederholter Läufe)',
    colStrategy: 'Strategie',
    colRms: 'RMS-Fehler',
    colTime: 'Zeit (ms)',
    colRatio: 'Zeit / deckender Z-Buffer',
    say: '{s}. RMS-Fehler gegen die exakte Referenz {e} von 255, Zeit {t} ms. Unsortiert {u}, sortiert {o}, Depth Peeling {p}, WBOIT {w}, Maleralgorithmus {m}.',
    formulaTitle: 'Was die Strategie rechnet',
    texPainter:
      '\\text{Objekte nach Abstand sortiert, hinten zuerst:}\\; P \\leftarrow (1-\\alpha)\\,P + \\alpha\\,O \\;\\text{ohne Tiefentest}',
    texSorted:
      '\\text{Z-Buffer für Deckendes, dann hinten zuerst:}\\; P \\leftarrow (1-\\alpha)\\,P + \\alpha\\,O,\\;\\text{Tiefe nur testen, nicht schreiben}',
    texUnsorted:
      '\\text{Z-Buffer für Deckendes, dann in Zeichenreihenfolge:}\\; P \\leftarrow (1-\\alpha)\\,P + \\alpha\\,O',
    texPeeling:
      '\\text{Schicht } k\\text{: nächstes Fragment hinter Schicht } k-1;\\; C \\mathrel{+}= T\\,\\alpha_k c_k,\\; T \\leftarrow T\\,(1-\\alpha_k);\\; P = C + T\\,B',
    texWboit:
      '\\begin{aligned} P &= \\frac{\\sum_i \\alpha_i c_i\\, w_i}{\\sum_i \\alpha_i w_i}\\Bigl(1-\\prod_i (1-\\alpha_i)\\Bigr) + B \\prod_i (1-\\alpha_i) \\\\ w_i &= \\alpha_i \\max\\bigl(10^{-2},\\, 3\\cdot 10^{3}\\,(1-d_i)^3\\bigr) \\end{aligned}',
    noteWboit:
      'Gewicht nach McGuire und Bavoil (2013) mit der Tiefe d ∈ [0, 1] aus dem Tiefenpuffer: w = α · max(10⁻², 3·10³ · (1 − d)³). Bei einer einzigen transparenten Schicht ist das Ergebnis genau „over“; bei mehreren ein gewichtetes Mittel, unabhängig von der Reihenfolge.',
    watchOrder:
      'Die Zusammenfassung nennt drei Wege. Nur „sortiert“ ist richtig, solange sich transparente Objekte nicht durchdringen: eine Reihenfolge der Objekte gibt es dann je Pixel nicht (Szene „durchdringen sich“). Unsortiert hängt das Bild von der Zeichenreihenfolge ab, der Maleralgorithmus scheitert schon an Boden und Kiste.',
    watchExact:
      'Die Referenz sortiert alle Fragmente jedes Pixels (A-Buffer): exakt, aber Speicher und Zeit wachsen mit der Tiefenkomplexität. Depth Peeling mit genug Schichten erreicht sie bis auf die 8-Bit-Rundung.',
  },
  {
    strategy: 'Strategy',
    painter: 'Painter’s algorithm for everything',
    sorted: 'Z-buffer, then transparent ones sorted',
    unsorted: 'Z-buffer, then transparent ones unsorted',
    peeling: 'Depth peeling',
    wboit: 'Weighted blended OIT',
    layout: 'Scene',
    pierce: 'A, B, C interpenetrate',
    apart: 'A, B, C one behind the other',
    view: 'Camera',
    front: 'from the front',
    side: 'from the side',
    top: 'from above',
    alpha: 'Opacity α of the transparent objects',
    order: 'Order in which the transparent objects are drawn',
    ...ORDER_LABELS,
    layers: 'Depth peeling layers (k)',
    imgStrategy: 'Chosen strategy',
    imgReference: 'Exact reference',
    imgDiff: 'Difference (|Δ| × 4)',
    labelStrategy:
      'The scene with {s}: a grey floor and an orange box (opaque), a red sphere A, a green cube B and a blue square C (transparent)',
    labelReference:
      'The same scene exactly: each pixel’s fragments sorted by depth and blended back to front',
    labelDiff:
      'The difference of the two pictures per channel, amplified 4 times: black where they agree, bright where they differ',
    result: '{s}: RMS error {e} (of 255), time {t} ms.',
    needed:
      'This view has up to {m} transparent layers in front of the opaque; depth peeling needs that many passes.',
    peeled: 'Depth peeling: {k} of the {m} layers needed drawn.',
    tableCaption: 'All strategies against the exact reference (time measured: the median of repeated runs)',
    colStrategy: 'Strategy',
    colRms: 'RMS error',
    colTime: 'Time (ms)',
    colRatio: 'Time / opaque z-buffer',
    say: '{s}. RMS error against the exact reference {e} of 255, time {t} ms. Unsorted {u}, sorted {o}, depth peeling {p}, WBOIT {w}, painter’s {m}.',
    formulaTitle: 'What the strategy computes',
    texPainter:
      '\\text{objects sorted by distance, farthest first:}\\; P \\leftarrow (1-\\alpha)\\,P + \\alpha\\,O \\;\\text{with no depth test}',
    texSorted:
      '\\text{z-buffer for the opaque, then farthest first:}\\; P \\leftarrow (1-\\alpha)\\,P + \\alpha\\,O,\\;\\text{depth tested, not written}',
    texUnsorted:
      '\\text{z-buffer for the opaque, then in drawing order:}\\; P \\leftarrow (1-\\alpha)\\,P + \\alpha\\,O',
    texPeeling:
      '\\text{layer } k\\text{: the nearest fragment behind layer } k-1;\\; C \\mathrel{+}= T\\,\\alpha_k c_k,\\; T \\leftarrow T\\,(1-\\alpha_k);\\; P = C + T\\,B',
    texWboit:
      '\\begin{aligned} P &= \\frac{\\sum_i \\alpha_i c_i\\, w_i}{\\sum_i \\alpha_i w_i}\\Bigl(1-\\prod_i (1-\\alpha_i)\\Bigr) + B \\prod_i (1-\\alpha_i) \\\\ w_i &= \\alpha_i \\max\\bigl(10^{-2},\\, 3\\cdot 10^{3}\\,(1-d_i)^3\\bigr) \\end{aligned}',
    noteWboit:
      'Weight after McGuire and Bavoil (2013) with the depth-buffer depth d ∈ [0, 1]: w = α · max(10⁻², 3·10³ · (1 − d)³). With a single transparent layer the result is exactly “over”; with more it is a weighted mean, independent of the order.',
    watchOrder:
      'The summary names three ways. Only “sorted” is right, and only as long as transparent objects do not interpenetrate: then no order of the objects holds at every pixel (scene “interpenetrate”). Unsorted, the picture depends on the drawing order; the painter’s algorithm already fails on the floor and the box.',
    watchExact:
      'The reference sorts all fragments of every pixel (an A-buffer): exact, but memory and time grow with the depth complexity. Depth peeling with enough layers reaches it up to the 8-bit rounding.',
  },
);
