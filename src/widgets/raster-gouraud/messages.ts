// Strings of the "Gouraud along the scanline" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    ax: 'A x',
    ay: 'A y',
    bx: 'B x',
    by: 'B y',
    cx: 'C x',
    cy: 'C y',
    ca: 'Farbe bei A',
    cb: 'Farbe bei B',
    cc: 'Farbe bei C',
    pixel: 'Pixel',
    c_red: 'Rot',
    c_green: 'Grün',
    c_blue: 'Blau',
    c_yellow: 'Gelb',
    c_cyan: 'Cyan',
    c_magenta: 'Magenta',
    c_white: 'Weiß',
    c_black: 'Schwarz',
    gridLabel:
      'Dreieck A({ax}, {ay}) B({bx}, {by}) C({cx}, {cy}) mit Gouraud-Schattierung; aktueller Pixel ({x}, {y})',
    handle: 'Ecke {v} ({x}, {y})',
    dragHelp:
      'Ecken ziehen oder mit den Pfeiltasten bewegen; ein Klick auf einen Pixel macht ihn zum aktuellen.',
    edges: 'Entlang der Kanten',
    span: 'Entlang der Spanne',
    current: 'Pixel ({x}, {y}): RGB ({r}, {g}, {b})',
    endText: 'Kante {e} bei y = {y}: x = {x}, s = {s}, RGB ({r}, {g}, {b})',
    degenerate:
      'Die Ecken liegen auf einer Geraden: das Dreieck hat keine Fläche, es gibt keinen Pixel zu schattieren.',
    none: 'Das Dreieck überdeckt keine Pixelmitte.',
    explain:
      'Gouraud: die Farben der Ecken werden zuerst entlang der Kanten linear interpoliert (auf der Scanline y mit s = (y − y_{a})/(y_{b} − y_{a})), dann entlang der Spanne zwischen den beiden Schnittpunkten (mit u = (x − x_{links})/(x_{rechts} − x_{links})). Die Scanline liefert die Schnittpunkte; zusätzlich werden die Farben mitgeführt.',
    legend:
      'Rote Rahmen: aktueller Pixel; gestrichelt: seine Scanline; Punkte: die Schnittpunkte mit den Kanten, deren Farben interpoliert werden.',
  },
  {
    ax: 'A x',
    ay: 'A y',
    bx: 'B x',
    by: 'B y',
    cx: 'C x',
    cy: 'C y',
    ca: 'Colour at A',
    cb: 'Colour at B',
    cc: 'Colour at C',
    pixel: 'Pixel',
    c_red: 'red',
    c_green: 'green',
    c_blue: 'blue',
    c_yellow: 'yellow',
    c_cyan: 'cyan',
    c_magenta: 'magenta',
    c_white: 'white',
    c_black: 'black',
    gridLabel:
      'Triangle A({ax}, {ay}) B({bx}, {by}) C({cx}, {cy}) with Gouraud shading; current pixel ({x}, {y})',
    handle: 'Vertex {v} ({x}, {y})',
    dragHelp:
      'Drag the vertices or move them with the arrow keys; a click on a pixel makes it the current one.',
    edges: 'Down the edges',
    span: 'Across the span',
    current: 'Pixel ({x}, {y}): RGB ({r}, {g}, {b})',
    endText: 'Edge {e} at y = {y}: x = {x}, s = {s}, RGB ({r}, {g}, {b})',
    degenerate: 'The vertices lie on one line: the triangle has no area, there is no pixel to shade.',
    none: 'The triangle covers no pixel centre.',
    explain:
      'Gouraud: the vertex colours are first interpolated linearly down the edges (on scanline y with s = (y − y_{a})/(y_{b} − y_{a})), then across the span between the two intersections (with u = (x − x_{left})/(x_{right} − x_{left})). The scanline gives the intersections; the colours are carried along.',
    legend:
      'Red frame: the current pixel; dashed: its scanline; dots: the intersections with the edges whose colours are interpolated.',
  },
);
