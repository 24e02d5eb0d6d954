// Strings of the "simple projections" widget (onto the plane z = 0 along z, through the origin onto z = 1).
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    show: 'Gezeigte Projektion',
    both: 'beide',
    z0: 'orthogonal auf z = 0',
    z1: 'durch den Ursprung auf z = 1',
    px: 'Punkt p, x',
    py: 'Punkt p, y',
    pz: 'Punkt p, z (Tiefe)',
    size: 'Kantenlänge des Würfels',
    depth: 'Tiefe der Würfel-Vorderseite (z)',
    sideLabel:
      'Seitenansicht (z nach rechts, y nach oben): das Auge im Ursprung, die Ebenen z = 0 und z = 1, der Würfel und der Punkt p mit seinen Projektionsstrahlen',
    side: 'Von der Seite: z nach rechts, y nach oben; das Auge blickt entlang +z',
    handleHelp: 'Ziehen verschiebt p in z und y; Pfeiltasten um 0,05, mit Umschalt um 0,5.',
    handle: 'Punkt p (z = {z}, y = {y})',
    imgZ0: 'Bild auf der Ebene z = 0 (x nach rechts, y nach oben)',
    imgZ1: 'Bild auf der Ebene z = 1 (x nach rechts, y nach oben)',
    imgZ0Label: 'Das Bild der orthogonalen Projektion auf z = 0: Würfel und Punkt',
    imgZ1Label: 'Das Bild der Projektion durch den Ursprung auf z = 1: Würfel und Punkt',
    ratio: 'Vorderseite : Rückseite = {r} : 1',
    formulaZ0: 'Orthogonal auf die Ebene z = 0: z weglassen',
    formulaZ1: 'Durch den Ursprung auf die Ebene z = 1: durch z teilen',
    texNoDivide: '\\text{keine Division}',
    case_front: 'p liegt vor dem Auge (z > 0): sein Bild auf z = 1 ist (x/z, y/z, 1).',
    case_eye:
      'p liegt in der Ebene des Auges (z = 0): w = 0, die Division ist nicht möglich, p hat kein Bild auf z = 1.',
    case_behind:
      'p liegt hinter dem Auge (z < 0): w < 0, das Bild landet gespiegelt auf z = 1; das Clipping entfernt solche Punkte vor der Division.',
    none: 'keines',
    noFrustum:
      'Diese beiden Matrizen kennen noch kein Frustum: weder Öffnungswinkel noch Seitenverhältnis, weder Near noch Far. Die Projektionsmatrizen (nächstes Widget) bilden den sichtbaren Bereich auf den Einheitswürfel ab; deren perspektivische Matrix enthält dieselbe Idee, w = ±z.',
    direction:
      'Hier blickt das Auge entlang +z, wie die 1 in der letzten Zeile der Zusammenfassung sagt. In OpenGL blickt die Kamera entlang −z; dann steht dort −1 (w = −z).',
    size3:
      'Orthogonal bleibt die Größe gleich, egal wie tief der Würfel liegt; perspektivisch schrumpft alles mit 1/z: die Rückseite (z = {back}) erscheint kleiner als die Vorderseite (z = {front}).',
    say: 'p = {p}: orthogonal auf z = 0 bei {z0}; durch den Ursprung auf z = 1 bei {z1}. {status} Im perspektivischen Bild ist die Vorderseite des Würfels {ratio}-mal so groß wie die Rückseite, im orthogonalen gleich groß.',
  },
  {
    show: 'Projection shown',
    both: 'both',
    z0: 'orthographic onto z = 0',
    z1: 'through the origin onto z = 1',
    px: 'Point p, x',
    py: 'Point p, y',
    pz: 'Point p, z (depth)',
    size: 'Edge length of the cube',
    depth: 'Depth of the cube’s front face (z)',
    sideLabel:
      'Side view (z to the right, y up): the eye at the origin, the planes z = 0 and z = 1, the cube and the point p with its projection rays',
    side: 'From the side: z to the right, y up; the eye looks along +z',
    handleHelp: 'Drag to move p in z and y; arrow keys by 0.05, with Shift by 0.5.',
    handle: 'Point p (z = {z}, y = {y})',
    imgZ0: 'Image on the plane z = 0 (x to the right, y up)',
    imgZ1: 'Image on the plane z = 1 (x to the right, y up)',
    imgZ0Label: 'The image of the orthographic projection onto z = 0: cube and point',
    imgZ1Label: 'The image of the projection through the origin onto z = 1: cube and point',
    ratio: 'front face : back face = {r} : 1',
    formulaZ0: 'Orthographic onto the plane z = 0: drop z',
    formulaZ1: 'Through the origin onto the plane z = 1: divide by z',
    texNoDivide: '\\text{no divide}',
    case_front: 'p lies in front of the eye (z > 0): its image on z = 1 is (x/z, y/z, 1).',
    case_eye: 'p lies in the eye’s plane (z = 0): w = 0, the divide is impossible, p has no image on z = 1.',
    case_behind:
      'p lies behind the eye (z < 0): w < 0, its image lands mirrored on z = 1; clipping removes such points before the divide.',
    none: 'none',
    noFrustum:
      'These two matrices know no frustum yet: neither field of view nor aspect, neither near nor far. The projection matrices (the next widget) map the visible region onto the unit cube; their perspective matrix holds the same idea, w = ±z.',
    direction:
      'Here the eye looks along +z, as the 1 in the summary’s last row says. In OpenGL the camera looks down −z; then that entry is −1 (w = −z).',
    size3:
      'Orthographically the size stays the same however deep the cube lies; in perspective everything shrinks with 1/z: the back face (z = {back}) appears smaller than the front face (z = {front}).',
    say: 'p = {p}: orthographic onto z = 0 at {z0}; through the origin onto z = 1 at {z1}. {status} In the perspective image the cube’s front face is {ratio} times the size of its back face, in the orthographic one the same size.',
  },
);
