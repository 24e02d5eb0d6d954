// Strings of the "viewing methods" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    method: 'Verfahren',
    kind: 'Anaglyphen-Matrizen',
    leak: 'Durchlass der Filter für die falsche Farbe (Leck)',
    hz: 'Bilder je Auge und Sekunde (Hz)',
    ipd: 'Augenabstand IPD (mm)',
    frame: 'Shutter-Bild',
    'method.anaglyph': 'Rot-Cyan-Brille (Anaglyph)',
    'method.polarised': 'Polarisationsbrille (Zeilen verschränkt)',
    'method.shutter': 'Shutter-Brille (abwechselnd)',
    'method.hmd': 'HMD (ein Bildschirm pro Auge)',
    'method.parallel': 'Nebeneinander, Parallelblick',
    'method.cross': 'Nebeneinander, Kreuzblick',
    'kind.colour': 'Farb-Anaglyph',
    'kind.half': 'Halbfarb-Anaglyph',
    'kind.dubois': 'Dubois (kleinste Quadrate)',
    display: 'Anzeige',
    leftEye: 'linkes Auge',
    rightEye: 'rechtes Auge',
    figureLabel:
      'Oben die Bilder beider Augen, darunter was die Anzeige zeigt, unten was jedes Auge davon bekommt ({method})',
    sources: 'Gerendert: linkes Auge | rechtes Auge',
    displayShows: 'Die Anzeige zeigt',
    receives: 'Das linke Auge bekommt | das rechte Auge bekommt',
    ghosts: 'Geisterbild (Übersprechen) je Auge, vierfach aufgehellt',
    timeline: 'Zeitachse: Bild k auf der Anzeige, welches Glas offen ist',
    open: 'offen',
    closed: 'dunkel',
    mixTitle: 'Die Mischung der Anaglyphe',
    filtersTitle: 'Filter und Übersprechen',
    crosstalk:
      'Übersprechen links: {l} %, rechts: {r} % (Licht aus dem Bild des anderen Auges, bezogen auf das eigene, für Weiß).',
    duboisNote:
      'Negativ bei Dubois: seine Matrizen ziehen etwas vom anderen Bild ab, um das Leck echter Filter auszugleichen; mit idealen Filtern zieht es zu viel ab.',
    framesTitle: 'Shutter-Bilder',
    frameCol: 'Bild',
    eyeCol: 'Auge',
    fromCol: 'von (ms)',
    toCol: 'bis (ms)',
    lecture:
      'Die Zusammenfassung: Polarisation zeigt zwei Bilder gleichzeitig; Shutter abwechselnd (doppelte Bildrate nötig); Rot-Blau „ähnlich wie Polarisierung“ (beide Bilder gleichzeitig, nach Farbe getrennt); HMD ein Bildschirm pro Auge.',
    explainAnaglyph:
      'Beide Bilder gleichzeitig, nach Farbe getrennt: das rote Glas lässt Rot durch (linkes Bild), das cyanfarbene Grün und Blau (rechtes Bild). Übersprechen links {l} %, rechts {r} %.',
    explainPolarised:
      'Beide Bilder gleichzeitig: gerade Zeilen links, ungerade rechts polarisiert. Jedes Auge sieht nur seine Zeilen: 540 der 1080 Zeilen, die halbe vertikale Auflösung.',
    explainShutter:
      'Ein Bild nach dem anderen: links, rechts, links, … Das jeweils andere Glas wird dunkel. Für {hz} Hz je Auge muss die Anzeige {d} Hz zeigen (doppelte Bildrate), jedes Bild {ms} ms.',
    explainHmd:
      'Ein Bildschirm (oder eine Hälfte) pro Auge, durch je eine Linse: kein Filter, kein Übersprechen.',
    explainParallel:
      'Linkes Bild links, rechtes rechts: die Augen blicken parallel (jedes auf sein Bild), wie beim Stereoskop.',
    explainCross:
      'Rechtes Bild links, linkes rechts: die Augen kreuzen sich vor dem Bildschirm, so blickt das rechte Auge auf die linke Hälfte, wo sein Bild steht.',
    sayAnaglyph:
      '{kind}: das linke Auge sieht den Rotkanal, das rechte Grün und Blau; Übersprechen {l} % und {r} %.',
    sayShutter: 'Shutter-Bild {k} von {n}: {eye} offen, von {t0} bis {t1} ms; die Anzeige läuft mit {d} Hz.',
    sayOther: '{method}: oben die Anzeige, darunter was jedes Auge bekommt.',
    reset: 'Zurücksetzen',
  },
  {
    method: 'Method',
    kind: 'Anaglyph matrices',
    leak: "The filters' transmission of the wrong colour (leak)",
    hz: 'Images per eye and second (Hz)',
    ipd: 'Interocular distance IPD (mm)',
    frame: 'Shutter frame',
    'method.anaglyph': 'Red–cyan glasses (anaglyph)',
    'method.polarised': 'Polarised glasses (rows interleaved)',
    'method.shutter': 'Shutter glasses (alternating)',
    'method.hmd': 'HMD (one screen per eye)',
    'method.parallel': 'Side by side, parallel view',
    'method.cross': 'Side by side, cross-eyed view',
    'kind.colour': 'Colour anaglyph',
    'kind.half': 'Half-colour anaglyph',
    'kind.dubois': 'Dubois (least squares)',
    display: 'display',
    leftEye: 'left eye',
    rightEye: 'right eye',
    figureLabel:
      "At the top both eyes' images, below them what the display shows, at the bottom what each eye gets of it ({method})",
    sources: 'Rendered: left eye | right eye',
    displayShows: 'The display shows',
    receives: 'The left eye gets | the right eye gets',
    ghosts: 'Ghost image (crosstalk) per eye, brightened four times',
    timeline: 'Timeline: frame k on the display, which glass is open',
    open: 'open',
    closed: 'dark',
    mixTitle: 'The anaglyph mix',
    filtersTitle: 'Filters and crosstalk',
    crosstalk:
      "Crosstalk left: {l} %, right: {r} % (light from the other eye's image relative to its own, for white).",
    duboisNote:
      'Negative for Dubois: its matrices subtract a little of the other image to make up for the leak of real filters; with ideal filters they subtract too much.',
    framesTitle: 'Shutter frames',
    frameCol: 'Frame',
    eyeCol: 'Eye',
    fromCol: 'from (ms)',
    toCol: 'to (ms)',
    lecture:
      'The summary: polarisation shows two images at once; shutter one after the other (double frame rate needed); red–blue "like polarisation" (both images at once, separated by colour); HMD one screen per eye.',
    explainAnaglyph:
      'Both images at once, separated by colour: the red glass passes red (the left image), the cyan one green and blue (the right image). Crosstalk left {l} %, right {r} %.',
    explainPolarised:
      'Both images at once: even rows polarised for the left eye, odd rows for the right. Each eye sees only its rows: 540 of the 1080, half the vertical resolution.',
    explainShutter:
      'One image after the other: left, right, left, … The other glass goes dark. For {hz} Hz per eye the display must show {d} Hz (double the frame rate), each frame {ms} ms.',
    explainHmd: 'One screen (or one half) per eye, each through its own lens: no filter, no crosstalk.',
    explainParallel:
      'Left image on the left, right on the right: the eyes look in parallel (each at its own image), as in a stereoscope.',
    explainCross:
      'Right image on the left, left on the right: the eyes cross in front of the screen, so the right eye looks at the left half, where its image is.',
    sayAnaglyph:
      '{kind}: the left eye sees the red channel, the right one green and blue; crosstalk {l} % and {r} %.',
    sayShutter: 'Shutter frame {k} of {n}: {eye} open, from {t0} to {t1} ms; the display runs at {d} Hz.',
    sayOther: '{method}: the display at the top, below it what each eye gets.',
    reset: 'Reset',
  },
);
