// Strings of the "The dynamic-range problem" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    ev: 'Belichtung EV (Faktor k = 2^{EV})',
    pu: 'Sonde x (Anteil der Breite)',
    pv: 'Sonde y (Anteil der Höhe, nach oben)',
    pictureTitle: 'Lineare Skalierung mit k, bei 1 abgeschnitten, sRGB-kodiert',
    pictureLabel:
      '{source}, {w} × {h} Pixel, linear mal k = {k} skaliert und bei 1 abgeschnitten; Sonde bei Pixel ({x}, {y}).',
    numbers: 'Zahlen',
    sceneRange: 'Umfang der Szene',
    sceneRangeValue: '{lo} … {hi} (relative Einheiten): {dec} Dekaden ({ratio} : 1)',
    displayRange: 'Darstellbarer Bereich bei diesem k',
    displayRangeValue: '{lo} … {hi}: {dec} Dekaden',
    clipped: 'abgeschnitten (k·L ≥ 1, weiß)',
    crushed: 'im Schwarz verloren (Byte 0)',
    probeTitle: 'An der Sonde',
    say: 'Belichtung EV {ev} (k = {k}): {clipped} der Pixel abgeschnitten, {crushed} schwarz. Sonde bei ({x}, {y}): L = {L}, Anzeigewert {d} (Byte {byte}).',
    why: 'Ein Bildschirm zeigt etwa zwei bis drei Dekaden (8 Bit, sRGB: vom ersten Schritt über Schwarz bis Weiß rund 3,8 Dekaden); eine Szene mit Sonne und Schatten hat fünf oder mehr. Lineares Skalieren kann den Bereich nur verschieben: mehr Belichtung holt die Schatten, schneidet aber die Lichter ab.',
    unit: 'Die Werte sind lineare Strahldichten in relativen Einheiten; nur Verhältnisse zählen.',
  },
  {
    ev: 'Exposure EV (factor k = 2^{EV})',
    pu: 'Probe x (share of the width)',
    pv: 'Probe y (share of the height, upwards)',
    pictureTitle: 'Linear scaling by k, clipped at 1, sRGB-encoded',
    pictureLabel:
      '{source}, {w} × {h} pixels, scaled linearly by k = {k} and clipped at 1; probe at pixel ({x}, {y}).',
    numbers: 'Numbers',
    sceneRange: 'Range of the scene',
    sceneRangeValue: '{lo} … {hi} (relative units): {dec} decades ({ratio} : 1)',
    displayRange: 'Displayable range at this k',
    displayRangeValue: '{lo} … {hi}: {dec} decades',
    clipped: 'clipped (k·L ≥ 1, white)',
    crushed: 'crushed to black (byte 0)',
    probeTitle: 'At the probe',
    say: 'Exposure EV {ev} (k = {k}): {clipped} of the pixels clipped, {crushed} black. Probe at ({x}, {y}): L = {L}, display value {d} (byte {byte}).',
    why: 'A screen shows about two to three decades (8 bits, sRGB: from the first step above black to white about 3.8 decades); a scene with sun and shadow has five or more. Linear scaling can only shift the window: more exposure brings out the shadows but clips the highlights.',
    unit: 'The values are linear radiances in relative units; only ratios matter.',
  },
);
