// Strings of the "Interpolating rotations" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    a1: 'Start α (Grad)',
    b1: 'Start β (Grad)',
    c1: 'Start γ (Grad)',
    a2: 'Ziel α (Grad)',
    b2: 'Ziel β (Grad)',
    c2: 'Ziel γ (Grad)',
    t: 'Anteil t',
    start: 'Start-Orientierung (Euler XYZ)',
    end: 'Ziel-Orientierung (Euler XYZ)',
    swap: 'Start und Ziel tauschen',
    lerp: 'Lineare Interpolation der Euler-Winkel',
    slerp: 'Slerp der Quaternionen',
    lerpCanvas:
      'Der Quader bei t, wenn die drei Euler-Winkel linear interpoliert werden; die Kurve ist der Weg der Spitze seiner x-Achse.',
    slerpCanvas:
      'Der Quader bei t mit Slerp der Quaternionen; die Kurve ist der Weg der Spitze seiner x-Achse, ein Kreisbogen.',
    turned: 'Von der Start-Orientierung aus gedreht: {deg}°',
    uniform: 'Slerp dreht gleichmäßig: t·2θ = {deg}°.',
    flip: 'Schritt 1: q_A·q_B = {d} < 0, also q_B → −q_B: der kürzere Bogen. q und −q sind dieselbe Drehung; Slerp läuft zu −q_B = {qb}.',
    noFlip: 'Schritt 1: q_A·q_B = {d} ≥ 0: q_B bleibt, der Bogen zu q_B ist schon der kürzere.',
    angles:
      'Schritt 2: θ = arccos |q_A·q_B| = {theta}° ist der Winkel zwischen den Quaternionen auf der 4D-Einheitskugel; die Drehung selbst dreht um 2θ = {turn}°.',
    shorterArc: 'kürzerer Bogen',
    angle4d: '4D-Winkel',
    angleTurn: 'Drehwinkel',
    legend: 'Schwarz: der Weg dieser Methode; grau: der Weg der anderen. Blasse Pfeile: Start und Ziel.',
    why: 'Euler-Winkel lassen sich nicht sinnvoll interpolieren (Vorlesung: „keine Interpolation“): Die Drehung um die Mitte der Winkel ist nicht die Mitte der Drehung, der Weg ist krumm und die Geschwindigkeit ungleichmäßig. Slerp läuft auf dem kürzesten Bogen mit konstanter Winkelgeschwindigkeit.',
    say: 't = {t}: Lerp der Winkel hat {l}° gedreht, Slerp {s}° von {total}°.',
    convention: 'q = (w; x, y, z) wie in der Vorlesung (Skalar zuerst), gl-matrix speichert [x, y, z, w].',
  },
  {
    a1: 'Start α (degrees)',
    b1: 'Start β (degrees)',
    c1: 'Start γ (degrees)',
    a2: 'End α (degrees)',
    b2: 'End β (degrees)',
    c2: 'End γ (degrees)',
    t: 'Fraction t',
    start: 'Start orientation (Euler XYZ)',
    end: 'End orientation (Euler XYZ)',
    swap: 'Swap start and end',
    lerp: 'Linear interpolation of the Euler angles',
    slerp: 'Slerp of the quaternions',
    lerpCanvas:
      'The box at t when the three Euler angles are interpolated linearly; the curve is the path of the tip of its x-axis.',
    slerpCanvas:
      'The box at t with slerp of the quaternions; the curve is the path of the tip of its x-axis, an arc of a circle.',
    turned: 'Turned from the start orientation: {deg}°',
    uniform: 'Slerp turns evenly: t·2θ = {deg}°.',
    flip: 'Step 1: q_A·q_B = {d} < 0, so q_B → −q_B: the shorter arc. q and −q are the same rotation; slerp runs to −q_B = {qb}.',
    noFlip: 'Step 1: q_A·q_B = {d} ≥ 0: q_B stays, the arc to q_B is already the shorter one.',
    angles:
      'Step 2: θ = arccos |q_A·q_B| = {theta}° is the angle between the quaternions on the 4D unit sphere; the rotation itself turns by 2θ = {turn}°.',
    shorterArc: 'shorter arc',
    angle4d: '4D angle',
    angleTurn: 'rotation angle',
    legend: 'Black: this method’s path; grey: the other one’s. Faint arrows: start and end.',
    why: 'Euler angles do not interpolate well (the lecture: “no interpolation”): the turn by the mean of the angles is not the middle of the turn, the path bends and the speed varies. Slerp runs along the shortest arc at a constant angular speed.',
    say: 't = {t}: lerp of the angles has turned {l}°, slerp {s}° of {total}°.',
    convention: 'q = (w; x, y, z) as in the lecture (scalar first); gl-matrix stores [x, y, z, w].',
  },
);
