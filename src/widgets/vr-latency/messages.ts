// Strings of the "tracking and latency" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    track: 'Tracking (ms)',
    render: 'Rendering (ms)',
    display: 'Display (ms)',
    amp: 'Kopfdrehung: Amplitude (°)',
    freq: 'Kopfdrehung: Frequenz (Hz)',
    fps: 'Bildrate (Hz)',
    pred: 'Vorhersage',
    bias: 'Beschleunigungssensor: Fehler (Bias, m/s²)',
    time: 'Zeit',
    'pred.none': 'keine',
    'pred.omega': 'mit ω',
    'pred.omega-alpha': 'mit ω und α',
    headLabel:
      'Der Kopf von oben zur gewählten Zeit: die Blickrichtung des Kopfes und die, für die das gezeigte Bild gerendert wurde; dazwischen der Fehler',
    headCaption: 'Von oben: Kopf (schwarz) und gezeigtes Bild (rot) zur Zeit t',
    chartLabel: 'Der Winkelfehler über der Zeit ohne Vorhersage, mit ω und mit ω und α',
    chartX: 'Zeit t (s)',
    chartY: 'Fehler θ − θ̂ (°)',
    head: 'Kopf {a}°',
    shown: 'Bild {a}°',
    error: 'Fehler {e}°',
    latencyTitle: 'Motion-to-Photon-Latenz',
    lagText: 'Bei der schnellsten Drehung (ω = {w} °/s) hängt das Bild um {lag}° hinterher.',
    predictTitle: 'Vorhersage zur Zeit t',
    nowText:
      'Zur Zeit t = {t} s zeigt die Anzeige das Bild, dessen Pose bei t = {s} s gemessen wurde: Kopf {h}°, Bild {b}°, Fehler {e}°.',
    peaksTitle: 'Spitzenfehler',
    predictor: 'Vorhersage',
    peak: 'Spitze (°)',
    at: 'bei t (s)',
    judder:
      'Jedes Bild steht 1/{fps} s = {ms} ms still, während sich der Kopf weiterdreht: das Sägezahnmuster (Judder), das keine Vorhersage ganz beseitigt.',
    sensorsTitle: 'Sensoren',
    accel:
      'Beschleunigungssensor: misst lineare Beschleunigung. Die Position entsteht durch zweifaches Integrieren, ein kleiner Fehler wächst wie ½·b·t²: mit {b} m/s² nach 10 s {x} m (geschlossen {c} m).',
    gyro: 'Gyroskop: misst die Winkelgeschwindigkeit ω (Drehrate, °/s); einmal integriert ergibt sie die Ausrichtung.',
    optical:
      'Optisches Tracking: Sensoren oder Kameras im Raum bestimmen die Position über Laser oder Marker, ohne Drift.',
    gyroWatch:
      'Die Zusammenfassung sagt, das Gyroskop messe „Rotationsbeschleunigung“. Es misst die Winkelgeschwindigkeit (Drehrate); die Vorhersage mit ω nutzt genau diesen Wert.',
    reset: 'Zurücksetzen',
    say: 'Zur Zeit {t} s: Fehler {e}° ({pred}), Spitze {peak}° bei {ms} ms Latenz.',
  },
  {
    track: 'Tracking (ms)',
    render: 'Rendering (ms)',
    display: 'Display (ms)',
    amp: 'Head turn: amplitude (°)',
    freq: 'Head turn: frequency (Hz)',
    fps: 'Frame rate (Hz)',
    pred: 'Prediction',
    bias: 'Accelerometer: error (bias, m/s²)',
    time: 'Time',
    'pred.none': 'none',
    'pred.omega': 'with ω',
    'pred.omega-alpha': 'with ω and α',
    headLabel:
      'The head from above at the chosen time: the direction the head faces and the one the shown image was rendered for; between them the error',
    headCaption: 'From above: the head (black) and the shown image (red) at time t',
    chartLabel: 'The angular error over time without prediction, with ω and with ω and α',
    chartX: 'Time t (s)',
    chartY: 'Error θ − θ̂ (°)',
    head: 'head {a}°',
    shown: 'image {a}°',
    error: 'error {e}°',
    latencyTitle: 'Motion-to-photon latency',
    lagText: 'At the fastest moment of the turn (ω = {w} °/s) the image lags by {lag}°.',
    predictTitle: 'Prediction at time t',
    nowText:
      'At t = {t} s the display shows the frame whose pose was measured at t = {s} s: head {h}°, image {b}°, error {e}°.',
    peaksTitle: 'Peak errors',
    predictor: 'Prediction',
    peak: 'peak (°)',
    at: 'at t (s)',
    judder:
      'Each frame stands still for 1/{fps} s = {ms} ms while the head turns on: the saw-tooth (judder) that no prediction removes completely.',
    sensorsTitle: 'Sensors',
    accel:
      'Accelerometer: measures linear acceleration. Position comes from integrating twice, so a small error grows like ½·b·t²: with {b} m/s², {x} m after 10 s (closed form {c} m).',
    gyro: 'Gyroscope: measures the angular velocity ω (rate of turn, °/s); integrated once it gives the orientation.',
    optical:
      'Optical tracking: sensors or cameras in the room find the position from lasers or markers, without drift.',
    gyroWatch:
      'The summary says the gyroscope measures "rotational acceleration". It measures angular velocity (rate of turn); the prediction with ω uses exactly that value.',
    reset: 'Reset',
    say: 'At {t} s: error {e}° ({pred}), peak {peak}° at {ms} ms latency.',
  },
);
