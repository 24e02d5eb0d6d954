// Strings of the "BRDF" widget (what fₛ means; Lambert, Phong and Torrance-Sparrow as BRDFs; reciprocity).
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    kind: 'BRDF',
    lambert: 'Lambert (ideal diffus)',
    phong: 'Phong, wie in der Vorlesung',
    mphong: 'modifiziertes Phong (normiert)',
    torrance: 'Torrance-Sparrow',
    light: 'Richtung zum Licht θₗ (Grad zur Normalen)',
    viewer: 'Richtung zum Betrachter θᵥ (Grad zur Normalen)',
    kd: 'diffuse Albedo ρ_{d}',
    ks: 'spekularer Koeffizient k_{s}',
    ns: 'Phong-Exponent n_{s}',
    rough: 'Rauheit m (rms-Steigung)',
    ior: 'Brechungsindex n (Fresnel)',
    plotLabel:
      'Einfallsebene: Oberfläche, Normale, Licht- und Blickrichtung und die Keule des reflektierten Lichts über alle Ausfallsrichtungen',
    plot: 'Die Keule: fₛ(l → v) · cos θₗ für jede Ausfallsrichtung v (Länge ∝ Wert, auf die Spitze skaliert)',
    handleHelp: 'Ziehen dreht die Richtung; Pfeiltasten verschieben den Griff.',
    hLight: 'Licht, θₗ = {a}°',
    hViewer: 'Betrachter, θᵥ = {a}°',
    scale: 'Spitze der Keule: {p} pro sr',
    meaning: 'Was fₛ bedeutet',
    meaningText:
      'Die BRDF fₛ(l → v) sagt, welcher Anteil des aus Richtung l einfallenden Lichts (Bestrahlungsstärke) in Richtung v wieder austritt (Strahldichte), je Raumwinkel: Einheit 1/sr. Eine Punktlichtquelle der Stärke I ergibt Lₒᵤₜ = fₛ · I · cos θₗ; der Raytracer summiert das über die Lichter. Die Zusammenfassung: die BRDF „definiert Oberflächeneigenschaften für die Anzahl der emittierten Rays, deren Richtung und Einberechnungsfaktoren“ — ein Path Tracer wählt nach ihr, wohin er weitere Strahlen schickt.',
    formula: 'Die gewählte BRDF mit den Zahlen',
    outFormula: 'Reflektiertes Licht je Lichtstärke',
    reciprocal: 'reziprok: Licht und Betrachter vertauscht ergibt denselben Wert (Helmholtz)',
    notReciprocal:
      'nicht reziprok: vertauscht man Licht und Betrachter, ändert sich der Wert — die Division durch n · l im Phong-Modell der Vorlesung verletzt Helmholtz’ Reziprozität',
    units:
      'Hier in physikalischen Einheiten: ein Lambert-Strahler der Albedo ρ_{d} hat fₛ = ρ_{d}/π. Das Phong-Modell der Vorlesung schreibt k_{d} ohne das 1/π; als BRDF steht es hier mit 1/π, damit die Modelle vergleichbar sind.',
    say: '{kind}: Licht bei {l}°, Betrachter bei {v}°; fₛ(l → v) = {f} pro sr, fₛ(v → l) = {s} pro sr: {rec}.',
  },
  {
    kind: 'BRDF',
    lambert: 'Lambert (ideally diffuse)',
    phong: 'Phong, as in the lecture',
    mphong: 'modified Phong (normalised)',
    torrance: 'Torrance-Sparrow',
    light: 'Direction to the light θₗ (degrees from the normal)',
    viewer: 'Direction to the viewer θᵥ (degrees from the normal)',
    kd: 'diffuse albedo ρ_{d}',
    ks: 'specular coefficient k_{s}',
    ns: 'Phong exponent n_{s}',
    rough: 'Roughness m (rms slope)',
    ior: 'Index of refraction n (Fresnel)',
    plotLabel:
      'Plane of incidence: the surface, the normal, the light and view directions and the lobe of reflected light over every outgoing direction',
    plot: 'The lobe: fₛ(l → v) · cos θₗ for every outgoing direction v (length ∝ value, scaled to the peak)',
    handleHelp: 'Drag to turn the direction; arrow keys move the handle.',
    hLight: 'Light, θₗ = {a}°',
    hViewer: 'Viewer, θᵥ = {a}°',
    scale: 'Peak of the lobe: {p} per sr',
    meaning: 'What fₛ means',
    meaningText:
      'The BRDF fₛ(l → v) says which share of the light arriving from direction l (irradiance) leaves towards v (radiance), per solid angle: unit 1/sr. A point light of intensity I gives Lₒᵤₜ = fₛ · I · cos θₗ; the ray tracer sums that over the lights. The summary: the BRDF “defines surface properties for the number of emitted rays, their direction and weighting factors” — a path tracer picks by it where to send further rays.',
    formula: 'The chosen BRDF with the numbers',
    outFormula: 'Reflected light per light intensity',
    reciprocal: 'reciprocal: swapping the light and the viewer gives the same value (Helmholtz)',
    notReciprocal:
      'not reciprocal: swapping the light and the viewer changes the value — the division by n · l in the lecture’s Phong model breaks Helmholtz reciprocity',
    units:
      'In physical units here: a Lambert surface of albedo ρ_{d} has fₛ = ρ_{d}/π. The lecture’s Phong model writes k_{d} without the 1/π; as a BRDF it carries the 1/π here so that the models compare.',
    say: '{kind}: light at {l}°, viewer at {v}°; fₛ(l → v) = {f} per sr, fₛ(v → l) = {s} per sr: {rec}.',
  },
);
