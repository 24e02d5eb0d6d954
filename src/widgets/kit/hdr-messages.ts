// Strings the tone-mapping widgets share: the HDR sources, the file input and its messages, the probe.
import { defineMessages } from '../../services/i18n';

export const hdrMsg = defineMessages(
  {
    source: 'HDR-Bild',
    sun: 'Sonnenstärke (10^…)',
    'source.ramp': 'Leuchtdichte-Rampe über sechs Dekaden',
    'source.card': 'Graukarte neben einer Lampe',
    'source.room': 'Raum mit Fenster (Raytracer, lineare Strahldichte)',
    'source.file': 'Eigene .hdr- oder .exr-Datei',
    fileLabel: 'Eigene .hdr- oder .exr-Datei laden',
    fileHint:
      'Radiance .hdr (RGBE, auch lauflängenkodiert) oder OpenEXR .exr: Scanlines, unkomprimiert, RLE, ZIPS oder ZIP, half oder float, Kanäle R, G, B oder Y (nicht gekachelt, nicht PIZ, PXR24, B44 oder DWA). Die Datei bleibt im Browser.',
    fileLoaded: '„{name}“ geladen: {w} × {h} Pixel.',
    fileScaled: '„{name}“ ({W} × {H}) war größer als 2048 × 2048 und wurde auf {w} × {h} verkleinert.',
    fileFailed: '„{name}“ ließ sich nicht lesen: {reason}. Das vorige Bild bleibt.',
    fileReading: '„{name}“ wird gelesen …',
    noFile:
      'Noch keine Datei geladen: gezeigt wird der Raum. Eine .hdr- oder .exr-Datei mit dem Dateifeld laden.',
    workingSize: 'Für die lokalen Operatoren auf {w} × {h} Pixel verkleinert (von {W} × {H}).',
    probe: 'Sonde bei Pixel ({x}, {y})',
    probeHelp: 'Die Sonde im Bild ziehen oder mit den Pfeiltasten bewegen (Umschalt: größere Schritte).',
    primaries:
      'Leuchtdichte L = 0,2126 R + 0,7152 G + 0,0722 B: lineare Werte mit den sRGB-Primärvalenzen (Rec. 709), nicht die gamma-kodierten Bytes.',
    histTitle: 'Histogramm der Leuchtdichte (log₁₀-Achse)',
    histLabel:
      'Histogramm: log₁₀ L von {lo} bis {hi}; der darstellbare Bereich von {dlo} bis {dhi} ist markiert, die Sonde bei {p}.',
    histAxis: 'log₁₀ L',
    displayBand: 'darstellbar',
    curveAxisX: 'log₁₀ L (Welt)',
    curveAxisY: 'Anzeigewert',
  },
  {
    source: 'HDR image',
    sun: 'Sun strength (10^…)',
    'source.ramp': 'Luminance ramp over six decades',
    'source.card': 'Grey card beside a lamp',
    'source.room': 'Room with a window (ray tracer, linear radiance)',
    'source.file': 'Your own .hdr or .exr file',
    fileLabel: 'Load your own .hdr or .exr file',
    fileHint:
      'Radiance .hdr (RGBE, run-length encoded too) or OpenEXR .exr: scanlines, uncompressed, RLE, ZIPS or ZIP, half or float, channels R, G, B or Y (not tiled, not PIZ, PXR24, B44 or DWA). The file stays in the browser.',
    fileLoaded: '“{name}” loaded: {w} × {h} pixels.',
    fileScaled: '“{name}” ({W} × {H}) was larger than 2048 × 2048 and was scaled down to {w} × {h}.',
    fileFailed: '“{name}” could not be read: {reason}. The previous image is kept.',
    fileReading: 'Reading “{name}” …',
    noFile: 'No file loaded yet: the room is shown. Load a .hdr or .exr file with the file field.',
    workingSize: 'Scaled down to {w} × {h} pixels for the local operators (from {W} × {H}).',
    probe: 'Probe at pixel ({x}, {y})',
    probeHelp: 'Drag the probe in the picture or move it with the arrow keys (Shift: larger steps).',
    primaries:
      'Luminance L = 0.2126 R + 0.7152 G + 0.0722 B: linear values with the sRGB primaries (Rec. 709), not the gamma-encoded bytes.',
    histTitle: 'Luminance histogram (log₁₀ axis)',
    histLabel:
      'Histogram: log₁₀ L from {lo} to {hi}; the displayable range from {dlo} to {dhi} is marked, the probe at {p}.',
    histAxis: 'log₁₀ L',
    displayBand: 'displayable',
    curveAxisX: 'log₁₀ L (world)',
    curveAxisY: 'display value',
  },
);
