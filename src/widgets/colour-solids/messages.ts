// Strings of the "RGB cube and HSV cone" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    colour: 'Farbe',
    systemPicker: 'Farbauswahl des Systems',
    hexBad: 'Bitte #rrggbb oder #rgb mit Hex-Ziffern 0–9, a–f eingeben.',
    yaw: 'Drehung um die senkrechte Achse (Grad)',
    pitch: 'Neigung (Grad)',
    cut: 'Beim Hellwert der Farbe aufschneiden',
    cubeTitle: 'RGB-Würfel: (R, G, B) sind die Koordinaten',
    texCube: 'Würfel',
    texCone: 'Pyramide',
    coneTitle: 'HSV-Sechseckpyramide: Höhe V, Winkel H, Abstand von der Achse S·V',
    cubeLabel:
      'RGB-Würfel{cut}, gedreht um {yaw}° und geneigt um {pitch}°, die Farbe {hex} markiert bei ({r}, {g}, {b}){hidden}',
    coneLabel:
      'HSV-Sechseckpyramide{cut}, gedreht um {yaw}° und geneigt um {pitch}°, die Farbe {hex} markiert bei Höhe {v}, Winkel {h}°, Radius {rho}{hidden}',
    cutText: ', aufgeschnitten beim Hellwert {v}',
    hiddenText: '; die Markierung liegt gerade auf der abgewandten Seite',
    help: 'Ziehen dreht beide Körper gemeinsam; mit der Tastatur ein Bild fokussieren und die Pfeiltasten nutzen (mit Umschalt 15°).',
    cutNote:
      'Aufgeschnitten zeigen beide Körper nur die Farben mit Hellwert ≤ V der gewählten Farbe. Im Würfel ist das der kleinere Würfel [0, V]³, denn V = max(R, G, B): die Farbe liegt auf seiner Oberfläche. In der Pyramide ist die Schnittfläche das Sechseck aller Farbtöne und Sättigungen zu diesem V, mit der Farbe darauf.',
    greyNote:
      'Grautöne liegen im Würfel auf der Diagonale von Schwarz nach Weiß und in der Pyramide auf der Achse: dort hat der Winkel (Farbton) keine Bedeutung.',
    say: 'Farbe {hex}: im Würfel bei ({r}, {g}, {b}); in der Pyramide bei Höhe V = {v}, Winkel H = {h}°, Abstand S·V = {rho}.',
    presetView: 'Ansicht',
    viewFront: 'Schräg von oben',
    viewTop: 'Von oben',
    viewSide: 'Von der Seite',
    k: 'Schwarz',
    w: 'Weiß',
  },
  {
    colour: 'Colour',
    systemPicker: 'System colour picker',
    hexBad: 'Please enter #rrggbb or #rgb with hex digits 0–9, a–f.',
    yaw: 'Turn about the vertical axis (degrees)',
    pitch: 'Tilt (degrees)',
    cut: 'Cut open at the colour’s value',
    cubeTitle: 'RGB cube: (R, G, B) are the coordinates',
    texCube: 'cube',
    texCone: 'cone',
    coneTitle: 'HSV hexcone: height V, angle H, distance from the axis S·V',
    cubeLabel:
      'RGB cube{cut}, turned by {yaw}° and tilted by {pitch}°, the colour {hex} marked at ({r}, {g}, {b}){hidden}',
    coneLabel:
      'HSV cone{cut}, turned by {yaw}° and tilted by {pitch}°, the colour {hex} marked at height {v}, angle {h}°, radius {rho}{hidden}',
    cutText: ', cut open at value {v}',
    hiddenText: '; the mark is on the far side just now',
    help: 'Dragging turns both solids together; with the keyboard, focus a picture and use the arrow keys (with Shift 15°).',
    cutNote:
      'Cut open, both solids show only the colours with value ≤ V of the chosen colour. In the cube that is the smaller cube [0, V]³, since V = max(R, G, B): the colour lies on its surface. In the cone the cut face is the hexagon of all hues and saturations at this V, with the colour on it.',
    greyNote:
      'Greys lie on the cube’s diagonal from black to white and on the cone’s axis: there the angle (the hue) means nothing.',
    say: 'Colour {hex}: in the cube at ({r}, {g}, {b}); in the cone at height V = {v}, angle H = {h}°, distance S·V = {rho}.',
    presetView: 'View',
    viewFront: 'Obliquely from above',
    viewTop: 'From above',
    viewSide: 'From the side',
    k: 'black',
    w: 'white',
  },
);
