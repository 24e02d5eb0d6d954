// Strings of the "depth precision" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    format: 'Tiefenformat',
    near: 'Near-Ebene n',
    far: 'Far-Ebene f',
    dist: 'Abstand der Wand in der Bildmitte d',
    sep: 'Abstand Plakat–Wand (Einheiten)',
    tilt: 'Neigung des Plakats gegen die Wand (°)',
    mark: 'Kämpfende Pixel gelb markieren',
    unorm16: '16 Bit Festkomma',
    unorm24: '24 Bit Festkomma',
    float32: '32 Bit Gleitkomma',
    float32rev: '32 Bit Gleitkomma, Reversed-Z',
    short_unorm16: '16 Bit',
    short_unorm24: '24 Bit',
    short_float32: 'float',
    short_float32rev: 'reversed',
    gapLabel: 'Abstand Plakat–Wand',
    errRange: 'Far ({f}) muss größer als near ({n}) sein.',
    imageTitle: 'Wand und Plakat durch einen kleinen Z-Buffer',
    imageLabel:
      'Gerendertes Bild, 192 × 120 Pixel: eine rote Wand, die nach rechts in die Tiefe läuft, und ein blaues Plakat knapp davor. Wo die gespeicherten Tiefen gleich sind, scheint die Wand durch (Z-Fighting).',
    legend:
      'Rot: die Wand (zuerst gezeichnet); blau: das Plakat davor. Bei gleicher gespeicherter Tiefe besteht das Plakat den strengen Test nicht und die Wand bleibt: rote Streifen. Die gestrichelte Linie ist der Abstand d.',
    marker: 'd = {d}',
    countTitle: 'Kämpfende Pixel',
    count:
      '{k} von {n} Pixeln, in denen Wand und Plakat übereinanderliegen, kämpfen ({p} %): gleiche gespeicherte Tiefe; {w} davon zeigen die Wand statt des Plakats.',
    depthChartLabel:
      'Diagramm: gespeicherte Tiefe gegen den Abstand zum Auge d (logarithmisch) für das gewählte Format, mit dem Abstand d der Wand markiert',
    depthChartX: 'Abstand zum Auge d (log)',
    depthChartY: 'gespeicherte Tiefe',
    stepChartLabel:
      'Diagramm, beide Achsen logarithmisch: der kleinste auflösbare Abstand Δd gegen den Abstand zum Auge d für alle vier Formate, dazu der Abstand zwischen Wand und Plakat',
    stepChartX: 'Abstand zum Auge d (log)',
    stepChartY: 'kleinstes Δd (log)',
    stepLegend:
      'Dick: das gewählte Format; gestrichelt: die anderen drei. Grün: wie weit Plakat und Wand entlang des Sehstrahls auseinanderliegen. Wo die Kurve des Formats über der grünen liegt, kämpfen die Pixel.',
    formulaTitle: 'Am Abstand d der Wand',
    depthTitle: 'Die Fenstertiefe',
    storedTitle: 'Der gespeicherte Wert',
    stepTitle: 'Der kleinste auflösbare Abstand',
    formulaNote:
      'd ist der Abstand entlang der Blickrichtung (−z im Kamerasystem), Tiefe wie OpenGL mit glDepthRange(0, 1): 0 an der Near-, 1 an der Far-Ebene. Reversed-Z speichert 1 − z_{w} und testet „größer“. Die Tiefe wird hier exakt berechnet und erst beim Speichern gerundet.',
    outside: 'Der Abstand d = {d} liegt außerhalb von [n, f] = [{n}, {f}]: dort wird geclippt.',
    resolved:
      'Bei d = {d} löst das Format {step} auf; Plakat und Wand liegen {gap} auseinander: unterscheidbar.',
    unresolved:
      'Bei d = {d} löst das Format nur {step} auf; Plakat und Wand liegen nur {gap} auseinander, weniger als ein Schritt: der Tiefentest kann sie nicht immer unterscheiden, sie kämpfen.',
    say: '{format}, near {n}, far {f}. {count} {verdict}',
    watch:
      'Die Genauigkeit liegt fast ganz bei der Near-Ebene: Δd wächst mit d²/n. Near zehnmal weiter hinaus macht Δd überall zehnmal kleiner; far hereinzuholen hilft kaum. 32-Bit-Gleitkomma allein hilft wenig (nahe 1 sind Floats so grob wie 24 Bit Festkomma); erst Reversed-Z legt die feinen Floats nahe 0 in die Ferne.',
  },
  {
    format: 'Depth format',
    near: 'Near plane n',
    far: 'Far plane f',
    dist: 'Distance of the wall at the centre d',
    sep: 'Poster–wall offset (units)',
    tilt: 'Poster’s tilt against the wall (°)',
    mark: 'Mark fighting pixels in yellow',
    unorm16: '16-bit fixed point',
    unorm24: '24-bit fixed point',
    float32: '32-bit float',
    float32rev: '32-bit float, reversed-Z',
    short_unorm16: '16-bit',
    short_unorm24: '24-bit',
    short_float32: 'float',
    short_float32rev: 'reversed',
    gapLabel: 'poster–wall gap',
    errRange: 'Far ({f}) must be greater than near ({n}).',
    imageTitle: 'Wall and poster through a small z-buffer',
    imageLabel:
      'Rendered image, 192 × 120 pixels: a red wall receding to the right and a blue poster just in front of it. Where the stored depths are equal the wall shows through (z-fighting).',
    legend:
      'Red: the wall (drawn first); blue: the poster in front of it. On an equal stored depth the poster fails the strict test and the wall stays: red stripes. The dashed line is the distance d.',
    marker: 'd = {d}',
    countTitle: 'Fighting pixels',
    count:
      '{k} of {n} pixels where wall and poster overlap fight ({p} %): equal stored depth; {w} of them show the wall instead of the poster.',
    depthChartLabel:
      'Chart: stored depth against the eye distance d (logarithmic) for the chosen format, with the wall’s distance d marked',
    depthChartX: 'eye distance d (log)',
    depthChartY: 'stored depth',
    stepChartLabel:
      'Chart, both axes logarithmic: the smallest resolvable distance Δd against the eye distance d for all four formats, and the gap between wall and poster',
    stepChartX: 'eye distance d (log)',
    stepChartY: 'smallest Δd (log)',
    stepLegend:
      'Thick: the chosen format; dashed: the other three. Green: how far poster and wall lie apart along the line of sight. Where the format’s curve is above the green one, the pixels fight.',
    formulaTitle: 'At the wall’s distance d',
    depthTitle: 'The window depth',
    storedTitle: 'The stored value',
    stepTitle: 'The smallest resolvable distance',
    formulaNote:
      'd is the distance along the viewing direction (−z in camera space), depth as in OpenGL with glDepthRange(0, 1): 0 at the near plane, 1 at the far plane. Reversed-Z stores 1 − z_{w} and tests “greater”. The depth is computed exactly here and rounded only when stored.',
    outside: 'The distance d = {d} lies outside [n, f] = [{n}, {f}]: it is clipped there.',
    resolved:
      'At d = {d} the format resolves {step}; poster and wall are {gap} apart: they can be told apart.',
    unresolved:
      'At d = {d} the format resolves only {step}; poster and wall are only {gap} apart, less than one step: the depth test cannot always tell them apart, they fight.',
    say: '{format}, near {n}, far {f}. {count} {verdict}',
    watch:
      'Nearly all precision sits at the near plane: Δd grows with d²/n. Moving near out ten times makes Δd ten times smaller everywhere; pulling far in hardly helps. A 32-bit float alone helps little (near 1 floats are as coarse as 24-bit fixed point); only reversed-Z puts the fine floats near 0 into the distance.',
  },
);
