// Strings of the "Rotations compared" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    al: 'α um x (Grad)',
    be: 'β um y (Grad)',
    ga: 'γ um z (Grad)',
    nx: 'Achse n_{x}',
    ny: 'Achse n_{y}',
    nz: 'Achse n_{z}',
    th: 'Winkel α (Grad)',
    euler: 'Euler-Winkel',
    axisAngle: 'Achse und Winkel (Rodrigues)',
    quaternion: 'Quaternion',
    eulerCanvas:
      'Der Quader nach R = Rx(α)·Ry(β)·Rz(γ) mit den drei Kardanringen: rot um x, grün um die gedrehte y-Achse, blau um die zweimal gedrehte z-Achse.',
    axisCanvas: 'Der Quader nach der Drehung um die schwarze Achse n um den Winkel α.',
    gimbalBtn: 'Gimbal Lock zeigen (β = 90°)',
    gimbalBtnNeg: 'β = −90°',
    resetEuler: 'Euler-Winkel auf 0',
    locked:
      'Gimbal Lock: β = {beta}°. Der rote und der blaue Ring liegen in derselben Ebene, α und γ drehen um dieselbe Achse. Nur {combo} = {value}° zählt; ein Freiheitsgrad ist verloren.',
    free: 'Kein Gimbal Lock: die drei Ringe drehen um drei verschiedene Achsen.',
    eulerOrder:
      'Reihenfolge: R = Rx(α)·Ry(β)·Rz(γ). Auf einen Punkt angewandt wirkt Rz(γ) zuerst (Spaltenvektoren).',
    quatNote:
      'Die Vorlesung schreibt q = (cos(α/2), n·sin(α/2)) mit dem Skalar zuerst. gl-matrix speichert dieselbe Quaternion als [x, y, z, w], den Skalar zuletzt.',
    agree: 'R aus Rodrigues und R aus der Quaternion stimmen überein (größte Abweichung {d}).',
    lecture: 'Vorlesung (Skalar zuerst)',
    glm: 'gl-matrix-Speicher [x, y, z, w]',
    rodriguesWatch:
      'Die Zusammenfassung schreibt R = P + (1 − P)·cos α + Q·sin α. Gemeint ist I − P mit der Einheitsmatrix I; P = n·nᵀ, Q ist die Kreuzproduktmatrix von n.',
    sayEuler: 'Euler: α = {a}°, β = {b}°, γ = {c}°. {lock}',
    sayAxis: 'Drehung um n = ({x}, {y}, {z}) um {t}°; Quaternion (w; x, y, z) = ({qw}; {qx}, {qy}, {qz}).',
    colours: 'Farben: rot = x-Achse des Körpers, grün = y, blau = z; grau die festen Weltachsen.',
    storage: 'Matrizen zeilenweise wie in der Vorlesung; gl-matrix speichert spaltenweise.',
  },
  {
    al: 'α about x (degrees)',
    be: 'β about y (degrees)',
    ga: 'γ about z (degrees)',
    nx: 'Axis n_{x}',
    ny: 'Axis n_{y}',
    nz: 'Axis n_{z}',
    th: 'Angle α (degrees)',
    euler: 'Euler angles',
    axisAngle: 'Axis and angle (Rodrigues)',
    quaternion: 'Quaternion',
    eulerCanvas:
      'The box after R = Rx(α)·Ry(β)·Rz(γ) with the three gimbal rings: red about x, green about the turned y-axis, blue about the twice-turned z-axis.',
    axisCanvas: 'The box after the turn about the black axis n by the angle α.',
    gimbalBtn: 'Show gimbal lock (β = 90°)',
    gimbalBtnNeg: 'β = −90°',
    resetEuler: 'Euler angles to 0',
    locked:
      'Gimbal lock: β = {beta}°. The red and the blue ring lie in the same plane, α and γ turn about the same axis. Only {combo} = {value}° counts; one degree of freedom is lost.',
    free: 'No gimbal lock: the three rings turn about three different axes.',
    eulerOrder: 'Order: R = Rx(α)·Ry(β)·Rz(γ). Applied to a point, Rz(γ) acts first (column vectors).',
    quatNote:
      'The lecture writes q = (cos(α/2), n·sin(α/2)) with the scalar first. gl-matrix stores the same quaternion as [x, y, z, w], the scalar last.',
    agree: 'R from Rodrigues and R from the quaternion agree (largest difference {d}).',
    lecture: 'Lecture (scalar first)',
    glm: 'gl-matrix storage [x, y, z, w]',
    rodriguesWatch:
      'The summary writes R = P + (1 − P)·cos α + Q·sin α. It means I − P with the identity I; P = n·nᵀ, Q is the cross-product matrix of n.',
    sayEuler: 'Euler: α = {a}°, β = {b}°, γ = {c}°. {lock}',
    sayAxis: 'Turn about n = ({x}, {y}, {z}) by {t}°; quaternion (w; x, y, z) = ({qw}; {qx}, {qy}, {qz}).',
    colours: 'Colours: red = the body’s x-axis, green = y, blue = z; grey the fixed world axes.',
    storage: 'Matrices row by row as in the lecture; gl-matrix stores them column by column.',
  },
);
