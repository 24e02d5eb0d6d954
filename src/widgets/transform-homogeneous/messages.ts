// Strings of the "Homogeneous coordinates" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    a11: 'A₁₁',
    a12: 'A₁₂',
    a21: 'A₂₁',
    a22: 'A₂₂',
    t1: 't₁',
    t2: 't₂',
    px: 'Punkt p: x',
    py: 'Punkt p: y',
    map: 'Abbildung',
    map_affine: 'affin: x ↦ A·x + t (eine Matrix)',
    map_square: '(x, y) ↦ (x², y²) (keine Matrix)',
    linear: 'Nur den 2×2-Teil A zeigen (ohne Verschiebung)',
    matrix: 'Matrix M (die letzte Zeile bleibt 0 0 1)',
    cell: 'Zeile {r}, Spalte {c}',
    lastRow: 'Letzte Zeile: 0 0 1 (fest, damit w = 1 bleibt)',
    canvasLabel:
      'Das Gitter und das F vor (grau) und nach der Abbildung (farbig), der Punkt p und sein Bild.',
    handle: 'Punkt p bei ({x}, {y}); Pfeiltasten verschieben um 0.1, mit Umschalt um 1',
    dragHint: 'p auf der Zeichenfläche ziehen oder mit dem Knopf und den Pfeiltasten bewegen.',
    homTitle: 'Homogene Koordinaten',
    readOff: 'Abgelesen: x ↦ A·x + t',
    whyTitle: 'Warum die dritte Koordinate?',
    why: 'Eine 2×2-Matrix lässt den Ursprung fest: A·0 = 0. Eine Verschiebung bewegt ihn aber, also kann keine 2×2-Matrix verschieben. Mit (x, y, 1) wird die dritte Spalte t mit 1 multipliziert und addiert: M·(0, 0, 1) = (t₁, t₂, 1). Die gestrichelte Figur zeigt A allein: Sie hängt immer am Ursprung.',
    squareTitle: 'Warum (x², y²) keine Matrix ist',
    square:
      'Jede affine Abbildung ist durch die Bilder von (0, 0), (1, 0) und (0, 1) festgelegt. Für (x², y²) sind das (0, 0), (1, 0), (0, 1): Die einzige mögliche Matrix wäre die Einheitsmatrix. Sie bildet p aber auf p ab, nicht auf (x², y²). Gerade Gitterlinien werden zu Kurven; eine Matrix bildet Geraden immer auf Geraden ab.',
    linearity: 'Linearität verletzt: f(2p) = ({a}, {b}), aber 2·f(p) = ({c}, {d}).',
    sayAffine: 'p = ({x}, {y}) geht nach p′ = ({u}, {v}); der Ursprung geht nach t = ({t1}, {t2}).',
    saySquare:
      'f(p) = ({u}, {v}), die einzige passende Matrix ergäbe ({cx}, {cy}): (x², y²) ist keine Matrix.',
    sayFits:
      'Hier stimmen f(p) und die Matrix zufällig überein (x und y sind 0 oder 1); andere Punkte zeigen den Unterschied.',
    convention: 'Spaltenvektoren, p′ = M·p; gl-matrix speichert M spaltenweise, t steht in m[6], m[7].',
    notAffine: 'Keine Matrix passt: f(p) ≠ M·p.',
    everyMatrix: 'für jede Matrix M',
    legendAffine:
      'Grau: vorher; blau: nach M, mit dem abgebildeten Gitter; rot gestrichelt: A allein; roter Pfeil: wohin der Ursprung geht (t); schwarzer Punkt p, grüner Punkt p′ = M·p.',
    legendSquare:
      'Grau: vorher; blau: nach (x², y²), das Gitter wird krumm; schwarzer Punkt p, grüner Punkt f(p); roter Kreis: M·p mit der einzigen passenden Matrix M.',
  },
  {
    a11: 'A₁₁',
    a12: 'A₁₂',
    a21: 'A₂₁',
    a22: 'A₂₂',
    t1: 't₁',
    t2: 't₂',
    px: 'Point p: x',
    py: 'Point p: y',
    map: 'Map',
    map_affine: 'affine: x ↦ A·x + t (a matrix)',
    map_square: '(x, y) ↦ (x², y²) (no matrix)',
    linear: 'Show the 2×2 part A alone (no translation)',
    matrix: 'Matrix M (the last row stays 0 0 1)',
    cell: 'row {r}, column {c}',
    lastRow: 'Last row: 0 0 1 (fixed, so that w stays 1)',
    canvasLabel: 'The grid and the F before (grey) and after the map (coloured), the point p and its image.',
    handle: 'Point p at ({x}, {y}); arrow keys move it by 0.1, with Shift by 1',
    dragHint: 'Drag p on the drawing, or move it with the button and the arrow keys.',
    homTitle: 'Homogeneous coordinates',
    readOff: 'Read off: x ↦ A·x + t',
    whyTitle: 'Why the third coordinate?',
    why: 'A 2×2 matrix keeps the origin fixed: A·0 = 0. A translation moves it, so no 2×2 matrix can translate. With (x, y, 1) the third column t is multiplied by 1 and added: M·(0, 0, 1) = (t₁, t₂, 1). The dashed figure shows A alone: it always hangs on the origin.',
    squareTitle: 'Why (x², y²) is no matrix',
    square:
      'Every affine map is fixed by the images of (0, 0), (1, 0) and (0, 1). For (x², y²) these are (0, 0), (1, 0), (0, 1): the only possible matrix would be the identity. But it maps p to p, not to (x², y²). Straight grid lines become curves; a matrix always maps lines to lines.',
    linearity: 'Linearity fails: f(2p) = ({a}, {b}), but 2·f(p) = ({c}, {d}).',
    sayAffine: 'p = ({x}, {y}) goes to p′ = ({u}, {v}); the origin goes to t = ({t1}, {t2}).',
    saySquare: 'f(p) = ({u}, {v}), the only fitting matrix would give ({cx}, {cy}): (x², y²) is no matrix.',
    sayFits:
      'Here f(p) and the matrix happen to agree (x and y are 0 or 1); other points show the difference.',
    convention: 'Column vectors, p′ = M·p; gl-matrix stores M column by column, t sits in m[6], m[7].',
    notAffine: 'No matrix fits: f(p) ≠ M·p.',
    everyMatrix: 'for every matrix M',
    legendAffine:
      'Grey: before; blue: after M, with the mapped grid; red dashes: A alone; red arrow: where the origin goes (t); black dot p, green dot p′ = M·p.',
    legendSquare:
      'Grey: before; blue: after (x², y²), the grid bends; black dot p, green dot f(p); red ring: M·p with the only fitting matrix M.',
  },
);
