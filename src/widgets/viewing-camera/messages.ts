// Strings of the "camera" widget (viewing transformation: e, g, t → u, v, w).
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    ex: 'Auge e, x',
    ey: 'Auge e, y',
    ez: 'Auge e, z',
    tx: 'Ziel, x',
    ty: 'Ziel, y',
    tz: 'Ziel, z',
    upx: 'Oben t, x',
    upy: 'Oben t, y',
    upz: 'Oben t, z',
    worldLabel: 'Weltansicht: Szene, Kamera im Punkt e mit Blickrichtung g und der Basis u, v, w',
    imageLabel: 'Das Bild der Kamera',
    world: 'Welt (ziehen dreht die Ansicht, + und − oder zwei Finger zoomen)',
    image: 'Bild der Kamera',
    handleHelp:
      'Ziehen verschiebt den Punkt; Pfeiltasten in x und z, Bild auf/ab in y, mit Umschalt zehnfach.',
    eye: 'Auge e ({x}, {y}, {z})',
    target: 'Ziel ({x}, {y}, {z})',
    up: 'Spitze des Oben-Vektors t',
    basis: 'Kamerabasis',
    matrix: 'Viewing-Matrix (Welt → Kamera)',
    convention:
      'Spaltenvektoren, p′ = V·p. Die Kamera blickt entlang −w, d. h. im Kamerasystem entlang −z (OpenGL). Die Zeilen der Matrix sind u, v, w.',
    watch:
      'Die Zusammenfassung schreibt die letzte Spalte als −uᵀe_{x}, −vᵀe_{y}, −wᵀe_{z}. Richtig sind Skalarprodukte mit dem ganzen Augpunkt: −u·e, −v·e, −w·e.',
    degenerate: 'Keine Kamera möglich: {why}',
    degEye: 'Auge und Ziel fallen zusammen, die Blickrichtung g ist null.',
    degUp: 'Der Oben-Vektor t ist null oder parallel zu g; dann ist t × w = 0 und u nicht definiert.',
    say: 'Auge ({e}), Ziel ({t}). u = ({u}), v = ({v}), w = ({w}). Das Bild zeigt die Szene aus dieser Kamera.',
    sayBad: 'Keine gültige Kamera: {why}',
    reset: 'Kamera zurücksetzen',
  },
  {
    ex: 'Eye e, x',
    ey: 'Eye e, y',
    ez: 'Eye e, z',
    tx: 'Target, x',
    ty: 'Target, y',
    tz: 'Target, z',
    upx: 'Up t, x',
    upy: 'Up t, y',
    upz: 'Up t, z',
    worldLabel: 'World view: the scene, the camera at e with gaze g and the basis u, v, w',
    imageLabel: 'The camera’s image',
    world: 'World (drag to orbit the view, + and − or two fingers to zoom)',
    image: 'Camera image',
    handleHelp:
      'Drag to move the point; arrow keys in x and z, Page Up/Down in y, Shift for ten times as far.',
    eye: 'Eye e ({x}, {y}, {z})',
    target: 'Target ({x}, {y}, {z})',
    up: 'Tip of the up vector t',
    basis: 'Camera basis',
    matrix: 'Viewing matrix (world → camera)',
    convention:
      'Column vectors, p′ = V·p. The camera looks along −w, i.e. down −z in camera space (OpenGL). The rows of the matrix are u, v, w.',
    watch:
      'The summary writes the last column as −uᵀe_{x}, −vᵀe_{y}, −wᵀe_{z}. Correct are dot products with the whole eye point: −u·e, −v·e, −w·e.',
    degenerate: 'No camera possible: {why}',
    degEye: 'Eye and target coincide, so the gaze g is zero.',
    degUp: 'The up vector t is zero or parallel to g; then t × w = 0 and u is undefined.',
    say: 'Eye ({e}), target ({t}). u = ({u}), v = ({v}), w = ({w}). The image shows the scene from this camera.',
    sayBad: 'No valid camera: {why}',
    reset: 'Reset the camera',
  },
);
