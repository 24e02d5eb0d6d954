// Strings of the "Local operators" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    method: 'Verfahren',
    'method.bilateral': 'Basis/Detail (Durand und Dorsey, bilateral)',
    'method.dodge': 'Abwedeln und Nachbelichten (Reinhard)',
    sigmaS: 'σ_s räumlich (Pixel)',
    sigmaR: 'σ_r Wertebereich (log₁₀-Einheiten)',
    contrast: 'Zielkontrast der Basis (… : 1)',
    key: 'Schlüssel a',
    eps: 'Schwelle ε (Abwedeln)',
    pu: 'Sonde x (Anteil der Breite)',
    pv: 'Sonde y (Anteil der Höhe, nach oben)',
    bilResult: 'Ergebnis mit bilateraler Basis',
    gauResult: 'Ergebnis mit Gauß-Basis (Halos)',
    baseTitle: 'Basisschicht (bilateral, log₁₀ L)',
    detailTitle: 'Detailschicht log₁₀ L − Basis',
    dodgeResult: 'Ergebnis: Abwedeln und Nachbelichten',
    scaleTitle: 'Gewählte Skala s_{m} je Pixel (dunkel: klein, hell: groß)',
    globalTitle: 'Zum Vergleich: Reinhard global',
    pictureLabel: '{title}, {w} × {h} Pixel; Sonde bei Pixel ({x}, {y}).',
    walk: 'An der Sonde',
    bilSay:
      'Basis/Detail: an der Sonde ({x}, {y}) log₁₀ L = {l}, Basis {b}, Detail {d}; Anzeige-Leuchtdichte {Ld}. Mit Gauß-Basis: Detail {dg}.',
    dodgeSay:
      'Abwedeln und Nachbelichten: an der Sonde ({x}, {y}) Skala s = {s} Pixel gewählt, L_{d} = {Ld} (global: {Lg}).',
    haloNote:
      'Der Gauß-Filter mittelt über Kanten hinweg: neben einer hellen Fläche ist die Basis zu hell, das Detail stark negativ – nach der Kompression ein dunkler Saum (Halo), neben dunklen Flächen ein heller. Der bilaterale Filter mittelt nur über ähnliche Werte (σ_r), darum bleibt die Kante in der Basis und das Detail klein.',
    dodgeNote:
      'Für jede Skala s_{i} = 1,6^{i} vergleicht V = (V₁ − V₂)/(2^{φ} a/s² + V₁) zwei Gauß-Mittel; die größte Skala, bei der |V| < ε bleibt, ist eine Umgebung ohne starke Kante. Durch sie wird geteilt: L_{d} = L_{m} / (1 + V₁(s_{m})).',
    working: 'Gerechnet auf {w} × {h} Pixeln.',
  },
  {
    method: 'Method',
    'method.bilateral': 'Base/detail (Durand and Dorsey, bilateral)',
    'method.dodge': 'Dodging and burning (Reinhard)',
    sigmaS: 'σ_s spatial (pixels)',
    sigmaR: 'σ_r range (log₁₀ units)',
    contrast: 'Target contrast of the base (… : 1)',
    key: 'Key a',
    eps: 'Threshold ε (dodging)',
    pu: 'Probe x (share of the width)',
    pv: 'Probe y (share of the height, upwards)',
    bilResult: 'Result with a bilateral base',
    gauResult: 'Result with a Gaussian base (halos)',
    baseTitle: 'Base layer (bilateral, log₁₀ L)',
    detailTitle: 'Detail layer log₁₀ L − base',
    dodgeResult: 'Result: dodging and burning',
    scaleTitle: 'Chosen scale s_{m} per pixel (dark: small, bright: large)',
    globalTitle: 'For comparison: Reinhard global',
    pictureLabel: '{title}, {w} × {h} pixels; probe at pixel ({x}, {y}).',
    walk: 'At the probe',
    bilSay:
      'Base/detail: at the probe ({x}, {y}) log₁₀ L = {l}, base {b}, detail {d}; display luminance {Ld}. With a Gaussian base: detail {dg}.',
    dodgeSay:
      'Dodging and burning: at the probe ({x}, {y}) the scale s = {s} pixels is chosen, L_{d} = {Ld} (global: {Lg}).',
    haloNote:
      'The Gaussian averages across edges: beside a bright area the base is too bright and the detail strongly negative – after compression a dark rim (halo), and a bright one beside dark areas. The bilateral filter averages only over similar values (σ_r), so the edge stays in the base and the detail stays small.',
    dodgeNote:
      'For each scale s_{i} = 1.6^{i}, V = (V₁ − V₂)/(2^{φ} a/s² + V₁) compares two Gaussian means; the largest scale where |V| < ε holds is a neighbourhood without a strong edge. It divides: L_{d} = L_{m} / (1 + V₁(s_{m})).',
    working: 'Computed on {w} × {h} pixels.',
  },
);
