// Strings of the "Matrix composition in 3D" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    k_T: 'Translation',
    k_S: 'Skalierung',
    k_Rx: 'Rotation um die x-Achse',
    k_Ry: 'Rotation um die y-Achse',
    k_Rz: 'Rotation um die z-Achse',
    k_Mxy: 'Spiegelung an der xy-Ebene',
    k_Myz: 'Spiegelung an der yz-Ebene',
    k_Mxz: 'Spiegelung an der xz-Ebene',
    k_Hx: 'Scherung der x-Achse',
    k_Hy: 'Scherung der y-Achse',
    k_Hz: 'Scherung der z-Achse',
    f_tx: 'tx',
    f_ty: 'ty',
    f_tz: 'tz',
    f_sx: 'sx',
    f_sy: 'sy',
    f_sz: 'sz',
    f_deg: 'Winkel φ (Grad)',
    f_nx: 'n_x',
    f_ny: 'n_y',
    f_nz: 'n_z',
    shearHint:
      'Scherung wie in der Vorlesung: Die Spalte der genannten Achse kippt. Hx(n_y, n_z): y′ = y + n_y·x, z′ = z + n_z·x; Hy(n_x, n_z): x′ = x + n_x·y, z′ = z + n_z·y; Hz(n_x, n_y): x′ = x + n_x·z, y′ = y + n_y·z.',
    watchRy:
      'In der Zusammenfassung ist die Matrix der Rotation um die y-Achse über mehrere Zeilen zerrissen. Richtig ist R_y(φ) = [[cos φ, 0, sin φ, 0], [0, 1, 0, 0], [−sin φ, 0, cos φ, 0], [0, 0, 0, 1]]: Das Minus steht hier unten links, anders als bei R_x und R_z, weil z × x = y gilt.',
    p_pivot: 'Rotation um die senkrechte Achse durch (1, 0, 1): T·R·T⁻¹',
    p_corner: 'Skalierung um die Ecke (1.2, 2, 0.4)',
    p_plane: 'Spiegelung an der Ebene x = y',
    p_tr: 'T·R: erst drehen, dann verschieben',
    p_rt: 'R·T: erst verschieben, dann drehen',
    convention:
      'Konvention: Spaltenvektoren, p′ = M·p. Im Produkt M = M₁·M₂·…·Mₖ wirkt der letzte Faktor zuerst. gl-matrix speichert spaltenweise: m[0] … m[3] ist die erste Spalte, die Verschiebung steht in m[12], m[13], m[14].',
    readAxesNote:
      'Bewegte Achsen: Dasselbe Produkt von links nach rechts gelesen. M₁ bewegt das Koordinatensystem (x′, y′, z′), M₂ wirkt in den schon bewegten Achsen, und so weiter; am Ende wird das F in die letzten Achsen gezeichnet. Beide Lesarten enden im selben Bild.',
    singular: 'det M = 0: Das F fällt in eine Ebene, eine Gerade oder einen Punkt, M hat keine Inverse.',
    canvasLabel:
      'Das F nach dem aktuellen Teilprodukt, vom Software-Renderer gezeichnet, mit den Weltachsen x (rot), y (grün), z (blau); gestrichelte Geister zeigen die vorigen Schritte. Ziehen oder Pfeiltasten drehen die Ansicht.',
    viewHint:
      'Ansicht drehen: ziehen, oder die Zeichnung fokussieren und die Pfeiltasten drücken (mit Umschalt schneller); zoomen mit + und −, Strg + Mausrad oder zwei Fingern.',
    legendFront: 'Vorderseite des F (z = 0.4)',
    legendBack: 'Rückseite (z = 0)',
    legendNote: 'Nach einer Spiegelung zeigt das F die Rückseite oder liest sich verkehrt herum.',
    say: '{step} Fuß des F (0, 0, 0) bei ({x0}, {y0}, {z0}), Spitze (0, 2, 0) bei ({x1}, {y1}, {z1}).',
    presetNote: 'Vorlagen zeigen typische Produkte; danach lässt sich alles weiter bearbeiten.',
  },
  {
    k_T: 'Translation',
    k_S: 'Scaling',
    k_Rx: 'Rotation about the x-axis',
    k_Ry: 'Rotation about the y-axis',
    k_Rz: 'Rotation about the z-axis',
    k_Mxy: 'Reflection across the xy-plane',
    k_Myz: 'Reflection across the yz-plane',
    k_Mxz: 'Reflection across the xz-plane',
    k_Hx: 'Shear of the x-axis',
    k_Hy: 'Shear of the y-axis',
    k_Hz: 'Shear of the z-axis',
    f_tx: 'tx',
    f_ty: 'ty',
    f_tz: 'tz',
    f_sx: 'sx',
    f_sy: 'sy',
    f_sz: 'sz',
    f_deg: 'Angle φ (degrees)',
    f_nx: 'n_x',
    f_ny: 'n_y',
    f_nz: 'n_z',
    shearHint:
      'Shear as in the lecture: the named axis’s column tilts. Hx(n_y, n_z): y′ = y + n_y·x, z′ = z + n_z·x; Hy(n_x, n_z): x′ = x + n_x·y, z′ = z + n_z·y; Hz(n_x, n_y): x′ = x + n_x·z, y′ = y + n_y·z.',
    watchRy:
      'In the lecture summary the matrix of the rotation about the y-axis is split over several lines. It is R_y(φ) = [[cos φ, 0, sin φ, 0], [0, 1, 0, 0], [−sin φ, 0, cos φ, 0], [0, 0, 0, 1]]: the minus sits in the lower left here, unlike R_x and R_z, because z × x = y.',
    p_pivot: 'Rotation about the vertical axis through (1, 0, 1): T·R·T⁻¹',
    p_corner: 'Scaling about the corner (1.2, 2, 0.4)',
    p_plane: 'Reflection across the plane x = y',
    p_tr: 'T·R: rotate first, then translate',
    p_rt: 'R·T: translate first, then rotate',
    convention:
      'Convention: column vectors, p′ = M·p. In the product M = M₁·M₂·…·Mₖ the last factor acts first. gl-matrix stores column by column: m[0] … m[3] is the first column, the translation sits in m[12], m[13], m[14].',
    readAxesNote:
      'Moving axes: the same product read left to right. M₁ moves the coordinate frame (x′, y′, z′), M₂ acts in the frame already moved, and so on; at the end the F is drawn in the last frame. Both readings end in the same picture.',
    singular: 'det M = 0: the F collapses into a plane, a line or a point, and M has no inverse.',
    canvasLabel:
      'The F after the current partial product, drawn by the software renderer, with the world axes x (red), y (green), z (blue); dashed ghosts show the earlier steps. Drag or use the arrow keys to turn the view.',
    viewHint:
      'Turn the view: drag, or focus the picture and press the arrow keys (with Shift for larger steps); zoom with + and −, Ctrl + wheel or two fingers.',
    legendFront: 'Front of the F (z = 0.4)',
    legendBack: 'Back (z = 0)',
    legendNote: 'After a reflection the F shows its back or reads backwards.',
    say: '{step} Foot of the F (0, 0, 0) at ({x0}, {y0}, {z0}), top (0, 2, 0) at ({x1}, {y1}, {z1}).',
    presetNote: 'Presets show typical products; everything stays editable afterwards.',
  },
);
