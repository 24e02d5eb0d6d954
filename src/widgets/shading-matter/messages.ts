// Strings of the "light meeting matter" widget (what becomes of a ray at a surface, local against global
// illumination, and why the vectors are normalised first).
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    angle: 'Einfallswinkel θᵢ zur Normalen (Grad)',
    refl: 'reflektiert ρᵣ (Spiegelung)',
    scat: 'gestreut ρₛ (diffus)',
    trans: 'gebrochen und weitergeleitet τ',
    ior: 'Brechungsindex n₂ des Materials (Luft: n₁ = 1)',
    radius: 'Kugelradius r (die Länge von n = p − c)',
    dist: 'Abstand des Lichts von der Kugelmitte',
    presets: 'Material',
    mirror: 'Spiegel',
    chalk: 'Kreide',
    glass: 'Klarglas',
    tinted: 'getöntes Glas',
    velvet: 'schwarzer Samt',
    crossLabel:
      'Querschnitt: ein Lichtstrahl trifft eine Materialplatte; Spiegelung, Streuung, Brechung mit Weiterleitung, Absorption, jeweils mit ihrem Anteil',
    cross: 'Ein Strahl trifft Materie (Strichstärke ∝ Anteil)',
    handleHelp: 'Ziehen dreht den Einfallswinkel; Pfeiltasten verschieben das Licht.',
    handle: 'Lichtquelle, Einfallswinkel {a}°',
    lReflected: 'reflektiert {p}',
    lScattered: 'gestreut {p}',
    lTransmitted: 'weitergeleitet {p}',
    lAbsorbed: 'absorbiert {p}',
    energy: 'Energieerhaltung: jeder Anteil bleibt erhalten',
    snell: 'Reflexion und Brechung (Snellius)',
    localLabel: 'Lokale Beleuchtung (Phong): dieselbe Szene ohne Schatten, Spiegelbilder und Brechung',
    globalLabel: 'Globale Beleuchtung (Raytracing): dieselbe Szene mit Schatten, Spiegelbildern und Brechung',
    local: 'Lokal (Phong): nur Punkt und Licht',
    global: 'Global (Raytracing): auch die anderen Objekte',
    localText:
      'Jeder Punkt sieht nur die Lichtquelle: kein Schatten (nichts verdeckt das Licht), keine Spiegelbilder, die Glaskugel wirkt undurchsichtig. Der ambiente Term ersetzt alles indirekte Licht durch eine Konstante.',
    globalText:
      'Schattenstrahlen fragen, ob etwas das Licht verdeckt; Reflexions- und Brechungsstrahlen holen die Farbe anderer Objekte. Whitted-Raytracing folgt dabei nur Spiegel- und Brechungswegen: diffus von Fläche zu Fläche gestreutes Licht braucht Path Tracing oder Radiosity.',
    noImage: 'Das Bild konnte nicht berechnet werden.',
    normalise: 'Erst normieren: dieselbe Kugel mit normierten und mit rohen Vektoren',
    okLabel: 'Kugel mit normierten Vektoren: max(0, cos φ)',
    rawLabel: 'Kugel mit rohen Vektoren n = p − c und l = L − p: max(0, n · l)',
    ok: 'normiert: cos φ',
    raw: 'nicht normiert: n · l',
    clipped: '{p} der Kugelfläche über 1 (abgeschnitten, weiß)',
    normaliseText:
      'Die Zusammenfassung: „Vektoren sollten vor dem Einsetzen in die Formeln normiert werden!“ Ohne Normierung hängt n · l von |n| (dem Radius) und |l| (dem Abstand zum Licht) ab: die Kugel wird zu hell und abgeschnitten oder zu dunkel, je nach Maßstab der Szene. Der Messpunkt ist der Punkt p = (0, 0, r), der zum Betrachter zeigt.',
    tooMuch:
      'reflektiert + gestreut + weitergeleitet = {sum}: mehr als das ganze Licht. Die Anteile dürfen zusammen höchstens 100 % sein; der Rest wird absorbiert.',
    say: 'Einfall unter {angle}°: {r} reflektiert, {s} gestreut, {t} gebrochen (θₜ = {tt}°) und weitergeleitet, {a} absorbiert. Erst normieren: n = {n}, l = {l}, n · l = {raw}, normiert cos φ = {cos}.',
  },
  {
    angle: 'Angle of incidence θᵢ from the normal (degrees)',
    refl: 'reflected ρᵣ (mirror)',
    scat: 'scattered ρₛ (diffuse)',
    trans: 'refracted and transmitted τ',
    ior: 'Index of refraction n₂ of the material (air: n₁ = 1)',
    radius: 'Sphere radius r (the length of n = p − c)',
    dist: 'Distance of the light from the sphere’s centre',
    presets: 'Material',
    mirror: 'mirror',
    chalk: 'chalk',
    glass: 'clear glass',
    tinted: 'tinted glass',
    velvet: 'black velvet',
    crossLabel:
      'Cross-section: a ray of light hits a slab of material; mirror reflection, scattering, refraction and transmission, absorption, each with its share',
    cross: 'A ray meets matter (line width ∝ share)',
    handleHelp: 'Drag to turn the angle of incidence; arrow keys move the light.',
    handle: 'Light source, angle of incidence {a}°',
    lReflected: 'reflected {p}',
    lScattered: 'scattered {p}',
    lTransmitted: 'transmitted {p}',
    lAbsorbed: 'absorbed {p}',
    energy: 'Energy is conserved: every share is accounted for',
    snell: 'Reflection and refraction (Snell)',
    localLabel: 'Local illumination (Phong): the same scene without shadows, mirror images or refraction',
    globalLabel:
      'Global illumination (ray tracing): the same scene with shadows, mirror images and refraction',
    local: 'Local (Phong): only the point and the light',
    global: 'Global (ray tracing): the other objects too',
    localText:
      'Each point sees only the light source: no shadow (nothing blocks the light), no mirror images, the glass sphere looks opaque. The ambient term replaces all indirect light by a constant.',
    globalText:
      'Shadow rays ask whether something blocks the light; reflection and refraction rays fetch the colour of other objects. Whitted ray tracing follows only mirror and refraction paths: light scattered diffusely from surface to surface needs path tracing or radiosity.',
    noImage: 'The image could not be computed.',
    normalise: 'Normalise first: the same sphere with normalised and with raw vectors',
    okLabel: 'Sphere with normalised vectors: max(0, cos φ)',
    rawLabel: 'Sphere with raw vectors n = p − c and l = L − p: max(0, n · l)',
    ok: 'normalised: cos φ',
    raw: 'not normalised: n · l',
    clipped: '{p} of the sphere’s area above 1 (clipped, white)',
    normaliseText:
      'The summary: “vectors should be normalised before they go into the formulas!” Without it, n · l depends on |n| (the radius) and |l| (the distance to the light): the sphere comes out too bright and clipped, or too dark, depending on the scene’s scale. The probe is the point p = (0, 0, r) facing the viewer.',
    tooMuch:
      'reflected + scattered + transmitted = {sum}: more than all of the light. The shares may add up to at most 100 %; the rest is absorbed.',
    say: 'Incidence at {angle}°: {r} reflected, {s} scattered, {t} refracted (θₜ = {tt}°) and transmitted, {a} absorbed. Normalise first: n = {n}, l = {l}, n · l = {raw}, normalised cos φ = {cos}.',
  },
);
