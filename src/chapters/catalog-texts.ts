// The chapters' intros and the widgets' summaries (both languages): loaded after the first page's titles.
import { defineMessages } from '../services/i18n';

export const catalogText = defineMessages(
  {
    'colour.intro':
      'RGB (additiv, Monitore), CMY und CMYK (subtraktiv, Drucker) und HSV (Farbton, Sättigung, Hellwert; für die Farbauswahl): Umrechnungen, Mischen, die Farbkörper und warum Interpolation vom Farbmodell abhängt. Der Farbton steht in Grad.',
    'colour.pickers.summary':
      'Eine Farbe gleichzeitig als RGB, CMY, CMYK (Vorlesungs- und Druckform) und HSV: jede Änderung aktualisiert alle anderen, mit den Umrechnungsformeln und den aktuellen Zahlen.',
    'colour.mixing.summary':
      'Drei Lichtscheiben (RGB, additiv) neben drei Tintenscheiben (CMY, subtraktiv), mit der Farbe jedes Überlappungsbereichs.',
    'colour.solids.summary':
      'Beide Farbkörper in 3D, in Software per Strahlverfolgung gezeichnet und drehbar, mit der gewählten Farbe in jedem markiert.',
    'colour.interpolation.summary':
      'Zwei Endfarben, der Verlauf dazwischen in RGB, CMY und HSV untereinander, die Wege durch Würfel und Sechseckpyramide und die Werte in der Mitte: die Warnung der Vorlesung sichtbar gemacht.',
    'transform.intro':
      'Affine Abbildungen in homogenen Koordinaten: Translation, Skalierung, Spiegelung, Rotation und Scherung in 2D und 3D, ihre Verkettung, die Transformationshierarchie und drei Arten, eine Drehung zu beschreiben. Überall gilt: Spaltenvektoren, p′ = M·p, im Produkt wirkt der letzte Faktor zuerst.',
    'transform.homogeneous.summary':
      'Der Punkt (x, y) als (x, y, 1), eine 3×3-Matrix darauf und x ↦ A·x + t aus ihr abgelesen; warum eine Verschiebung die dritte Koordinate braucht und warum (x², y²) keine Matrix ist.',
    'transform.compose2d.summary':
      'Ein Stapel von Operationen, ihre Matrizen, das laufende Produkt und das F nach jedem Teilprodukt, Schritt für Schritt von rechts nach links, als bewegtes Objekt oder als bewegte Achsen gelesen.',
    'transform.compose3d.summary':
      'Dasselbe mit 4×4-Matrizen: Translation, Skalierung, Spiegelung an einer Koordinatenebene, Rotation um x, y, z und die drei Scherungen der Vorlesung, am F im Software-Renderer mit drehbarer Ansicht, Geistern und beiden Lesarten.',
    'transform.hierarchy.summary':
      'Ein Roboterarm als Szenengraph: lokale Matrix jedes Knotens, die Kette der Produkte bis zur Weltmatrix; wer den Elternknoten dreht, nimmt die Kinder mit.',
    'transform.rotations.summary':
      'Euler-Winkel R = Rx(α)·Ry(β)·Rz(γ) mit Kardanringen und Gimbal Lock; Achse und Winkel mit P, I − P und Q nach Rodrigues; dieselbe Drehung als Quaternion, mit dem Skalar zuerst wie in der Vorlesung und als [x, y, z, w] wie in gl-matrix.',
    'transform.interpolate.summary':
      'Zwischen zwei Orientierungen: lineare Interpolation der Euler-Winkel neben Slerp der Quaternionen, mit dem Weg der Körperachse und dem gedrehten Winkel.',
    'raster.intro':
      'Wie aus Geometrie Pixel werden: das Rasterbild im Speicher, Linien, Polygone und Dreiecke. Pixel (x, y) ist die Zelle um den ganzzahligen Punkt (x, y); die Gitter zeichnen y nach oben wie die Abbildungen der Vorlesung.',
    'raster.images.summary':
      'Ein Bildspeicher zum Bemalen: Koordinaten jeder Zelle, ihr RGBA-Wert und ihr Platz im ImageData-Array, y nach oben gegenüber y nach unten.',
    'raytrace.intro':
      'Ein Strahl p(t) = e + t·d je Pixel: Schnitte mit Kugel, Dreieck und Ebene, Schatten, Spiegelung, Brechung und Fresnel, Antialiasing durch mehrere Strahlen je Pixel und die Beschleunigung mit BVH und k-d-Baum.',
    'raytrace.sampling.summary':
      'Die Abtastmuster (Gitter, zufällig, gejittert, gedrehtes Gitter, Poisson) in einem Pixel und ihre Wirkung auf eine treppige Kante, neben einem Strahl je Pixel.',
    'raytrace.accel.summary':
      'Dieselbe Szene mit und ohne BVH oder k-d-Baum: Renderzeit, Strahlen pro Sekunde, Knotenbesuche und Dreieckstests je Strahl, die Boxen Ebene für Ebene, O(p·n) gegen O(p·log n).',
    'raytrace.brdf.summary':
      'Lambert, Phong (wie in der Vorlesung und normiert) und Torrance-Sparrow als BRDF: die Keule über alle Ausfallsrichtungen, fₛ mit Zahlen in 1/sr, das reflektierte Licht und die Reziprozität, die das Phong der Vorlesung verletzt.',
    'raytrace.tracer.summary':
      'Kugeln, Ebenen und ein Dreiecksnetz mit Schatten (und Akne), Spiegelung, Brechung, Fresnel und Flächenlicht; ein Klick zeigt den Strahlbaum eines Pixels.',
    'raytrace.intersect.summary':
      'Auge, Strahl und Objekt ziehen; Kugel (Diskriminante, Wurzeln), Dreieck (Cramersche Regel) und Ebene, dann Innen-Test, mit den aktuellen Zahlen.',
    'practice.intro':
      'Aufgaben wie in der Klausur, aus einer Nummer erzeugt: dieselbe Nummer gibt dieselbe Aufgabe, ein Link teilt sie. Die Prüfung markiert falsche Felder und zeigt den ersten falschen Schritt der Musterlösung.',
    'practice.exercise.summary':
      'Eine Aufgabe je Thema und Schwierigkeit, mit Prüfung, Teilpunkten und Musterlösung Schritt für Schritt.',
    'practice.overview.summary':
      'Was geübt ist, was noch schwach ist, der Vorschlag für die nächste Aufgabe; Export und Import.',
    'practice.exam.summary':
      'Eine Reihe gemischter Aufgaben auf Zeit; die Lösungen erscheinen erst nach der Abgabe.',
    'practice.sets.summary':
      'N Varianten gewählter Aufgabentypen als Moodle-XML (Cloze-Fragen mit Feedback) oder als druckbares Arbeitsblatt mit Lösungsblatt.',
    'viewing.intro':
      'Von der Welt auf den Bildschirm: die Kamera (e, g, t → u, v, w), orthografische und perspektivische Projektion, Clipping und die Viewing-Pipeline Stufe für Stufe. Die Kamera blickt entlang −z (OpenGL), NDC ist [−1, 1]³.',
    'viewing.camera.summary':
      'Auge, Ziel und Oben-Vektor ziehen; die Basis u, v, w, die Viewing-Matrix mit Zahlen und das Bild der Kamera.',
    'viewing.simple.summary':
      'Die beiden Matrizen der Zusammenfassung vor jedem Frustum: orthogonal auf die Ebene z = 0 (z weglassen) und durch den Ursprung auf z = 1 (durch z teilen), für einen gezogenen Punkt und einen Würfel, mit beiden Bildern.',
    'viewing.projection.summary':
      'Orthografisch und perspektivisch: Sichtvolumen, Matrizen mit Zahlen und ein Punkt durch Clip-, NDC- und Bildschirmkoordinaten.',
    'viewing.clipping.summary':
      'Cohen-Sutherland für Linien, Sutherland-Hodgman für Polygone Schritt für Schritt, dann an der Near-Ebene in 3D.',
    'viewing.pipeline.summary':
      'Ein Dreieck durch Modell-, Welt-, Kamera-, Clip-, NDC- und Bildschirmkoordinaten, mit Tabelle und Ansicht jeder Stufe.',
    'texture.intro':
      'Bilder auf Oberflächen: die Parametrisierung (u, v), das Vergrößern mit nächstem Nachbarn oder bilinear, das Verkleinern mit Aliasing, Pixel-Footprint und Mip-Maps, trilinear, und die perspektivisch korrekte Interpolation. Texel (i, j) hat seinen Mittelpunkt bei ((i + ½)/W, (j + ½)/H).',
    'texture.param.summary':
      'Ebene, Würfel, Zylinder, Kugel und Torus planar, zylindrisch, sphärisch oder mit eigenem (u, v) texturiert; ein Punkt auf dem Objekt zeigt sein (u, v), ein Punkt in der Textur seine Punkte auf dem Objekt; Naht, Pole und Verzerrung mit Zahlen.',
    'texture.magnify.summary':
      'Eine kleine Textur beidseitig vergrößert; an einer Sonde die vier Texel, ihre Gewichte und die Summe mit Zahlen, das Beispiel der Vorlesung (alle Gewichte ¼) und die Randbehandlungen Clamp, Repeat und Mirror.',
    'texture.minify.summary':
      'Ein Schachbrettboden bis zum Horizont mit nächstem Nachbarn, bilinear, Mip-Map und trilinear gegen eine 16×16-Referenz, Fehlerbilder mit RMS; ein Pixel anklicken zeigt seinen Footprint und λ.',
    'texture.perspective.summary':
      'Das Beispiel der Vorlesung in seinen vier Schritten (homogenisieren, baryzentrisch, summieren, dehomogenisieren), editierbar, und ein geneigtes Viereck affin und korrekt mit Differenzbild.',
    'texture.mipmap.summary':
      'Die Stufen einer Textur per Box-Filter Texel für Texel gebaut (jedes Texel ¼ der Summe von vier, mit Zahlen), alle Stufen nebeneinander, der Speicher gegen 4/3 und trilinear: bilinear auf zwei Stufen, dann linear dazwischen.',
    'visibility.intro':
      'Was verdeckt was: der Maleralgorithmus und wo er versagt, der Z-Buffer Fragment für Fragment und seine Genauigkeit (Z-Fighting), Back-Face-Culling, Alpha-Blending, bei dem die Reihenfolge zählt, und Verdeckung mit Transparenz. Jede Ansicht nennt ihre Tiefenkonvention.',
    'visibility.painter.summary':
      'Polygone von hinten nach vorn gemalt, nach fernstem, nächstem oder mittlerem Abstand sortiert; zyklische Überlappung, Durchdringung und überlappende Tiefenbereiche als Vorlagen, die falschen Pixel gegen den Z-Buffer gezählt, und das Teilen (BSP), das es richtet.',
    'visibility.zbuffer.summary':
      'Farb- und Tiefenpuffer eines 16 × 12-Rasters Pixel für Pixel: ankommendes z, gespeichertes z, der Test und sein Ausgang, in der Form der Zusammenfassung und in der von OpenGL.',
    'visibility.depth.summary':
      'Eine Wand und ein Plakat knapp davor durch einen kleinen Z-Buffer: Z-Fighting, wenn near, far und das Format (16 und 24 Bit Festkomma, 32 Bit Float, Reversed-Z) sich ändern, die kämpfenden Pixel gezählt; gespeicherte Tiefe und kleinstes auflösbares Δd gegen den Abstand.',
    'visibility.backface.summary':
      'Ein Prisma von oben mit Normalen, Vektor zum Auge und Blickrichtung; je Wand die Vorzeichen von n · v, n · d und n · g, der Umlaufsinn im Bild und der Fall, in dem eine feste Blickrichtung falsch verwirft.',
    'visibility.blending.summary':
      'Drei durchsichtige Schichten in änderbarer Reihenfolge, P = (1 − α)·B + α·O an einer Sonde mit Zahlen, das Ergebnis jeder Reihenfolge und vormultipliziertes „over“, das assoziativ ist.',
    'visibility.transparency.summary':
      'Eine Szene aus deckenden und durchsichtigen Objekten mit dem Maleralgorithmus, mit Z-Buffer und sortiert oder unsortiert überblendet, mit Depth Peeling (k Schichten) und Weighted Blended OIT, jede neben der exakten Referenz (alle Fragmente je Pixel sortiert) mit Differenzbild, RMS-Fehler und gemessener Zeit.',
    'tonemap.intro':
      'Eine Szene hat viel mehr Helligkeitsumfang als ein Bildschirm: globale Operatoren bilden jede Leuchtdichte mit derselben Kurve ab, lokale passen sie der Umgebung jedes Pixels an. Alle Werte sind linear (sRGB-Primärvalenzen), L = 0,2126 R + 0,7152 G + 0,0722 B.',
    'tonemap.problem.summary':
      'Das Histogramm der Leuchtdichte auf log₁₀-Achse mit dem darstellbaren Bereich, Belichtung und Abschneiden bei 1, die Anteile abgeschnittener und schwarzer Pixel und die Zahlen an einer Sonde.',
    'tonemap.global.summary':
      'Belichtung, Gamma und sRGB, Drago (logarithmisch), Reinhard mit Schlüssel a und L_{white}, eine Filmkurve (ACES): jede Kurve neben ihrem Bild, die Sonde durch die Formel gerechnet, auf Leuchtdichte gegen je Kanal.',
    'tonemap.local.summary':
      'Reinhards Abwedeln und Nachbelichten (die gewählte Skala als Bild) und Durand und Dorseys Basis/Detail-Zerlegung mit bilateralem Filter, daneben eine Gauß-Basis mit Halos.',
    'tonemap.compare.summary':
      'Dasselbe Bild global und lokal abgebildet nebeneinander, mit dem erhaltenen lokalen Kontrast als Zahl und der Rechenzeit.',
    'vr.intro':
      'Zwei Kameras statt einer (Stereo-Rendering), wie jedes Auge sein Bild bekommt (Rot-Cyan, Polarisation, Shutter, HMD), Parallaxe und Bildschirm, Tiefenhinweise, Sichtfeld und Überlappung eines HMD und AR, Tracking und Latenz. Die Szene ist in Metern, der Kopf blickt entlang −z.',
    'vr.stereo.summary':
      'Toe-in gegen parallele Kameras mit asymmetrischen Frusta: von oben gezeichnet, beide Bilder nebeneinander, die vertikale Parallaxe an den Ecken in Pixeln und die Matrizen beider Augen.',
    'vr.parallax.summary':
      'Positive, null und negative Parallaxe für ein gezogenes Objekt, p = IPD · (1 − D_{Bildschirm} / D_{Objekt}) mit Zahlen, der Komfortbereich und Vergenz gegen Akkommodation.',
    'vr.cues.summary':
      'Jeder Tiefenhinweis der Zusammenfassung ein- und ausschaltbar: Stereo-Parallaxe (Anaglyph), Bewegungsparallaxe (nahe Kugeln wandern mehr, in Pixeln), Luftperspektive, Schattierung, Größe, Schatten; und Fokus (Tiefenschärfe nach dem Zerstreuungskreis), den ein HMD nicht geben kann.',
    'vr.latency.summary':
      'Motion-to-Photon-Latenz = Tracking + Rendering + Display, das Bild hängt um ω · Latenz hinterher; Vorhersage mit ω und mit ω und α, der Fehler über der Zeit mit Spitzenwert; die Sensoren.',
    'vr.methods.summary':
      'Was jedes Auge bekommt: Anaglyph (Farb-, Halbfarb- und Dubois-Matrizen, Geisterbild je Auge), Polarisation (Zeilen verschränkt), Shutter (Zeitachse, doppelte Bildrate), HMD, nebeneinander.',
    'vr.hmd.summary':
      'Zwei Anzeigen mit Linsen von oben: das Sichtfeld jedes Auges, die binokulare Überlappung und das gesamte Sichtfeld mit Winkeln, wo die Überlappung beginnt; AR als durchsichtige Anzeige, die ihr Bild mit dem Raum mischt.',
    'shading.intro':
      'Lokale Beleuchtung: das Phong-Modell mit seinen drei Termen, gerichtetes Licht und Punktlicht, Flat-, Gouraud- und Phong-Shading und das Mikrofacetten-Modell von Torrance und Sparrow. Alle Vektoren zeigen vom Oberflächenpunkt weg.',
    'shading.matter.summary':
      'Ein Strahl trifft eine Platte: reflektiert, gestreut, gebrochen und weitergeleitet, absorbiert, mit Anteilen und Snellius; dieselbe Szene lokal (Phong) und global (Raytracing); eine Kugel mit normierten und mit rohen Vektoren.',
    'shading.phong.summary':
      'l und v an einem Oberflächenpunkt mit Normale n ziehen, r folgt: ambienter, diffuser und spekularer Term mit Formel und Zahlen, das Abschneiden bei 0 und warum nur das Glanzlicht vom Betrachter abhängt.',
    'shading.terms.summary':
      'Nur ambient, nur diffus, nur spekular und die Summe nebeneinander; gerichtetes Licht oder Punktlicht, das Licht zum Ziehen.',
    'shading.interp.summary':
      'Dasselbe Netz (Kugel, Torus, Ikosaeder) dreimal nebeneinander: eine Farbe je Fläche, interpolierte Farben, interpolierte Normalen; Normalen sichtbar, das verlorene Glanzlicht und ein Differenzbild.',
    'shading.torrance.summary':
      'Das Mikrofacetten-Modell mit seinen drei Faktoren: Verteilung D (Rauheit), Fresnel-Term F und geometrische Abschwächung G, jeweils über dem Winkel, und eine Kugel neben Phong mit angepasstem Glanzlicht.',
    'raster.lines.summary':
      'Beide Endpunkte ziehen: die Brute-Force-Linie (pro Spalte der nächste Pixel, Rundung genannt) neben Bresenham, Unterschiede markiert, und warum es keine gibt.',
    'raster.bresenham.summary':
      'Eine Linie in jedem der acht Oktanten: die Normalisierung der Vorlesung, D, dDE und dDNE mit Zahlen, die Schritte als Tabelle und der Pseudo-Code mit der aktuellen Zeile.',
    'raster.gouraud.summary':
      'Farben an den Ecken, interpoliert entlang der Kanten und über jede Spanne; für den aktuellen Pixel alle Zwischenwerte als Zahlen.',
    'raster.triangles.summary':
      'Der Dreiecksrasterer der 3D-Pipeline: Kantenfunktionen, die Füllregel an zwei Dreiecken mit gemeinsamer Kante (kein Pixel doppelt, keiner vergessen) und baryzentrische Koordinaten unter dem Zeiger.',
    'raster.antialias.summary':
      'Dieselbe Linie ohne und mit Antialiasing (Xiaolin Wu): die Intensität jedes Pixels, vergrößert und in echter Größe, und warum jede Spalte zusammen so stark ist wie ein Pixel.',
    'raster.scanline.summary':
      'Ein Polygon bearbeiten (auch konkav oder selbstüberschneidend) und Scanline für Scanline verfolgen: Kantentabelle, aktive Kantentabelle, x_{inters} += 1/m und die Füllregel.',
  },
  {
    'colour.intro':
      'RGB (additive, screens), CMY and CMYK (subtractive, printers) and HSV (hue, saturation, value; for picking colours): conversions, mixing, the colour solids and why interpolation depends on the colour model. Hue is in degrees.',
    'colour.pickers.summary':
      'One colour at once as RGB, CMY, CMYK (the lecture’s and the print form) and HSV: every change updates all the others, with the conversion formulas and the current numbers.',
    'colour.mixing.summary':
      'Three light discs (RGB, additive) beside three ink discs (CMY, subtractive), with the colour of every overlap region read out.',
    'colour.solids.summary':
      'Both colour solids in 3D, ray-cast in software and rotatable, with the chosen colour marked in each.',
    'colour.interpolation.summary':
      'Two end colours, the gradient between them in RGB, CMY and HSV one under the other, the paths through cube and cone and the values in the middle: the lecture’s warning made visible.',
    'transform.intro':
      'Affine maps in homogeneous coordinates: translation, scaling, reflection, rotation and shear in 2D and 3D, their composition, the transformation hierarchy and three ways to describe a rotation. Everywhere: column vectors, p′ = M·p, the last factor of a product acts first.',
    'transform.homogeneous.summary':
      'The point (x, y) as (x, y, 1), a 3×3 matrix acting on it and x ↦ A·x + t read off it; why a translation needs the third coordinate, and why (x², y²) is no matrix.',
    'transform.compose2d.summary':
      'A stack of operations, their matrices, the running product and the F after every partial product, step by step right to left, read as a moving object or as moving axes.',
    'transform.compose3d.summary':
      'The same with 4×4 matrices: translation, scaling, reflection across a coordinate plane, rotation about x, y, z and the lecture’s three shears, on an F drawn by the software renderer in an orbitable view, with ghosts and both readings.',
    'transform.hierarchy.summary':
      'A robot arm as a scene graph: each node’s local matrix, the chain of products up to the world matrix; turning a parent carries its children along.',
    'transform.rotations.summary':
      'Euler angles R = Rx(α)·Ry(β)·Rz(γ) with gimbal rings and gimbal lock; axis and angle with Rodrigues’ P, I − P and Q; the same turn as a quaternion, scalar first as in the lecture and as [x, y, z, w] as in gl-matrix.',
    'transform.interpolate.summary':
      'Between two orientations: linear interpolation of the Euler angles beside slerp of the quaternions, with the path of the body axis and the angle turned.',
    'raster.intro':
      'How geometry becomes pixels: the raster image in memory, lines, polygons and triangles. Pixel (x, y) is the cell around the integer point (x, y); the grids draw y pointing up as the lecture’s figures do.',
    'raster.images.summary':
      'A framebuffer to paint: every cell’s coordinates, its RGBA value and its place in the ImageData array, y up versus y down.',
    'raytrace.intro':
      'One ray p(t) = e + t·d per pixel: intersections with sphere, triangle and plane, shadows, reflection, refraction and Fresnel, antialiasing with several rays per pixel, and acceleration with a BVH and a k-d tree.',
    'raytrace.sampling.summary':
      'The sampling patterns (grid, random, jittered, rotated grid, Poisson) inside one pixel and their effect on a jagged edge, beside one ray per pixel.',
    'raytrace.accel.summary':
      'The same scene with and without a BVH or k-d tree: render time, rays per second, node visits and triangle tests per ray, the boxes level by level, O(p·n) against O(p·log n).',
    'raytrace.brdf.summary':
      'Lambert, Phong (as in the lecture and normalised) and Torrance-Sparrow as BRDFs: the lobe over every outgoing direction, fₛ with numbers in 1/sr, the reflected light, and the reciprocity the lecture’s Phong breaks.',
    'raytrace.tracer.summary':
      'Spheres, planes and a triangle mesh with shadows (and acne), reflection, refraction, Fresnel and area light; a click shows a pixel’s ray tree.',
    'raytrace.intersect.summary':
      'Drag eye, ray and object; sphere (discriminant, roots), triangle (Cramer’s rule) and plane, then inside test, with the current numbers.',
    'practice.intro':
      'Exam-style exercises made from a number: the same number gives the same exercise, a link shares it. Checking marks the wrong fields and points at the first wrong step of the worked solution.',
    'practice.exercise.summary':
      'One exercise per topic and difficulty, with checking, partial credit and a step-by-step worked solution.',
    'practice.overview.summary':
      'What is practised, what is still weak, the suggested next exercise; export and import.',
    'practice.exam.summary': 'A timed set of mixed exercises; the solutions appear only after handing in.',
    'practice.sets.summary':
      'N variants of chosen exercise types as Moodle XML (Cloze questions with feedback) or as a printable worksheet with a solution sheet.',
    'viewing.intro':
      'From the world to the screen: the camera (e, g, t → u, v, w), orthographic and perspective projection, clipping and the viewing pipeline stage by stage. The camera looks down −z (OpenGL), NDC is [−1, 1]³.',
    'viewing.camera.summary':
      'Drag eye, target and up; the basis u, v, w, the viewing matrix with numbers and the camera’s image.',
    'viewing.simple.summary':
      'The summary’s two matrices before any frustum: orthographic onto the plane z = 0 (drop z) and through the origin onto z = 1 (divide by z), for a dragged point and a cube, with both images.',
    'viewing.projection.summary':
      'Orthographic and perspective: the view volume, the matrices with numbers and a point through clip, NDC and screen coordinates.',
    'viewing.clipping.summary':
      'Cohen-Sutherland for lines and Sutherland-Hodgman for polygons step by step, then against the near plane in 3D.',
    'viewing.pipeline.summary':
      'One triangle through model, world, camera, clip, NDC and screen coordinates, with a table and a view of each stage.',
    'texture.intro':
      'Pictures on surfaces: the parametrisation (u, v), magnification by nearest neighbour or bilinear interpolation, minification with aliasing, the pixel footprint and mip-maps, trilinear filtering, and perspective-correct interpolation. Texel (i, j) has its centre at ((i + ½)/W, (j + ½)/H).',
    'texture.param.summary':
      'A plane, cube, cylinder, sphere and torus textured by planar, cylindrical, spherical mapping or their own (u, v); a point on the object shows its (u, v), a point in the texture its points on the object; the seam, the poles and the stretch with numbers.',
    'texture.magnify.summary':
      "A small texture enlarged both ways; at a probe the four texels, their weights and the sum with numbers, the lecture's example (every weight ¼) and the wrap modes clamp, repeat and mirror.",
    'texture.minify.summary':
      'A checkerboard floor to the horizon with nearest, bilinear, mip-map and trilinear against a 16×16 reference, error images with RMS; click a pixel for its footprint and λ.',
    'texture.perspective.summary':
      "The lecture's worked example in its four steps (homogenise, barycentric, sum, dehomogenise), editable, and a tilted quad mapped affinely and correctly with a difference image.",
    'texture.mipmap.summary':
      'The levels of a texture built by the box filter texel by texel (each texel ¼ of the sum of four, with numbers), all levels side by side, the memory towards 4/3, and trilinear: bilinear on two levels, then linear between them.',
    'visibility.intro':
      'What hides what: the painter’s algorithm and where it fails, the z-buffer fragment by fragment and its precision (z-fighting), back-face culling, alpha blending, where the order matters, and occlusion with transparency. Every view states its depth convention.',
    'visibility.painter.summary':
      'Polygons painted back to front, sorted by farthest, nearest or mean distance; cyclic overlap, piercing and overlapping depth ranges as presets, the wrong pixels counted against the z-buffer, and splitting (BSP), which puts it right.',
    'visibility.zbuffer.summary':
      'Colour and depth buffer of a 16 × 12 grid pixel by pixel: incoming z, stored z, the test and its outcome, in the summary’s form and in OpenGL’s.',
    'visibility.depth.summary':
      'A wall and a poster just in front of it through a small z-buffer: z-fighting as near, far and the format (16- and 24-bit fixed point, 32-bit float, reversed-Z) change, the fighting pixels counted; stored depth and the smallest resolvable Δd against the distance.',
    'visibility.backface.summary':
      'A prism from above with normals, the vector to the eye and the viewing direction; per wall the signs of n · v, n · d and n · g, the winding on screen, and the case where one fixed viewing direction culls wrongly.',
    'visibility.blending.summary':
      'Three transparent layers in a changeable order, P = (1 − α)·B + α·O at a probe with numbers, the result of every order, and premultiplied “over”, which is associative.',
    'visibility.transparency.summary':
      'A scene of opaque and transparent objects drawn with the painter’s algorithm, with a z-buffer and sorted or unsorted blending, with depth peeling (k layers) and weighted blended OIT, each beside the exact reference (every pixel’s fragments sorted) with a difference image, the RMS error and the measured time.',
    'tonemap.intro':
      'A scene has far more dynamic range than a screen: global operators map every luminance through one curve, local ones adapt it to each pixel’s neighbourhood. All values are linear (sRGB primaries), L = 0.2126 R + 0.7152 G + 0.0722 B.',
    'tonemap.problem.summary':
      'The luminance histogram on a log₁₀ axis with the display’s range, exposure and clipping at 1, the shares of clipped and crushed pixels, and the numbers at a probe.',
    'tonemap.global.summary':
      'Exposure, gamma and sRGB, Drago (logarithmic), Reinhard with the key a and L_{white}, a filmic curve (ACES): each curve beside its image, the probe worked through the formula, on luminance against per channel.',
    'tonemap.local.summary':
      'Reinhard’s dodging and burning (the chosen scale as an image) and Durand and Dorsey’s base/detail split with a bilateral filter, beside a Gaussian base with its halos.',
    'tonemap.compare.summary':
      'The same image mapped globally and locally side by side, with the local contrast kept as a number and the time each took.',
    'vr.intro':
      'Two cameras instead of one (stereo rendering), how each eye gets its image (red–cyan, polarisation, shutter, HMD), parallax and the screen, depth cues, an HMD’s field of view and overlap and AR, tracking and latency. The scene is in metres, the head looks down −z.',
    'vr.stereo.summary':
      "Toe-in against parallel cameras with asymmetric frusta: drawn from above, both images side by side, the vertical parallax at the corners in pixels and both eyes' matrices.",
    'vr.parallax.summary':
      'Positive, zero and negative parallax for a dragged object, p = IPD · (1 − D_{screen} / D_{object}) with numbers, the comfort range and vergence against accommodation.',
    'vr.cues.summary':
      'Each depth cue of the summary switched on and off: stereo parallax (anaglyph), motion parallax (near balls shift more, in pixels), aerial perspective, shading, size, shadows; and focus (depth of field by the circle of confusion), the one an HMD cannot give.',
    'vr.latency.summary':
      'Motion-to-photon latency = tracking + rendering + display, the image lags by ω · latency; prediction with ω and with ω and α, the error over time with its peak; the sensors.',
    'vr.methods.summary':
      'What each eye gets: anaglyph (colour, half-colour and Dubois matrices, the ghost per eye), polarisation (rows interleaved), shutter (timeline, double frame rate), HMD, side by side.',
    'vr.hmd.summary':
      "Two displays with lenses from above: each eye's field of view, the binocular overlap and the total field with their angles, where the overlap begins; AR as a see-through display mixing its image with the room.",
    'shading.intro':
      'Local illumination: the Phong model with its three terms, directional and point lights, flat, Gouraud and Phong shading, and Torrance and Sparrow’s microfacet model. All vectors point away from the surface point.',
    'shading.matter.summary':
      'A ray hits a slab: reflected, scattered, refracted and transmitted, absorbed, with shares and Snell’s law; the same scene lit locally (Phong) and globally (ray tracing); a sphere with normalised and with raw vectors.',
    'shading.phong.summary':
      'Drag l and v at a surface point with normal n, r follows: the ambient, diffuse and specular terms with formula and numbers, the clamping at 0, and why only the highlight depends on the viewer.',
    'shading.terms.summary':
      'Ambient only, diffuse only, specular only and the sum side by side; a directional or a point light, the light draggable.',
    'shading.interp.summary':
      'The same mesh (sphere, torus, icosahedron) three times side by side: one colour per face, interpolated colours, interpolated normals; the normals shown, the lost highlight, and a difference image.',
    'shading.torrance.summary':
      'The microfacet model with its three factors: the slope distribution D (roughness), the Fresnel term F and the geometric attenuation G, each over the angle, and a sphere beside Phong with a matched highlight.',
    'raster.lines.summary':
      'Drag both end points: the brute-force line (per column the nearest pixel, rounding stated) beside Bresenham, differences marked, and why there are none.',
    'raster.bresenham.summary':
      'A line in any of the eight octants: the lecture’s normalisation, D, dDE and dDNE with numbers, the trace as a table and the pseudo-code with the current line.',
    'raster.gouraud.summary':
      'Colours at the vertices, interpolated down the edges and across each span; for the current pixel every intermediate value as numbers.',
    'raster.triangles.summary':
      'The 3D pipeline’s triangle rasteriser: edge functions, the fill rule on two triangles sharing an edge (no pixel twice, none missed) and barycentric coordinates under the pointer.',
    'raster.antialias.summary':
      'The same line aliased and antialiased (Xiaolin Wu): every pixel’s intensity, zoomed and at real size, and why each column together is as strong as one pixel.',
    'raster.scanline.summary':
      'Edit a polygon (concave or self-intersecting too) and follow it scanline by scanline: edge table, active edge table, x_{inters} += 1/m and the pixel rule.',
  },
);
