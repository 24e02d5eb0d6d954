// Strings of the "mip-map pyramid" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    pattern: 'Textur',
    size: 'Größe von Stufe 0 (Texel je Seite)',
    step: 'Schritt',
    pu: 'Sonde u',
    pv: 'Sonde v',
    lod: 'Mip-Stufe λ',
    'pattern.checker': 'Schachbrett',
    'pattern.uvgrid': 'UV-Gitter',
    'pattern.bricks': 'Ziegel',
    'pattern.gradient': 'Verlauf',
    'pattern.noise': 'Zufallsfarben',
    '4': '4 × 4 (Beispiel der Vorlesung)',
    '8': '8 × 8',
    '16': '16 × 16',
    figureLabel: 'Die Mip-Stufen 0 bis {top} nebeneinander; Stufe L hat {n}/2 hoch L Texel je Seite',
    levelLabel: 'Stufe {l}: {w}×{h}',
    probe: 'Sonde ({u}, {v}) auf Stufe 0',
    dragHelp: 'Die Sonde auf Stufe 0 ziehen oder mit den Pfeiltasten bewegen.',
    boxTitle: 'Box-Filter: jedes Texel der nächsten Stufe ist ¼ der Summe von vier',
    memoryTitle: 'Speicher',
    memoryText:
      'Alle Stufen zusammen brauchen {r}-mal so viel Speicher wie Stufe 0 allein; für große Texturen strebt die Reihe gegen 4/3.',
    trilinearTitle: 'Trilinear (wie in der Vorlesung)',
    trilinearText:
      'Bilinear auf den beiden Stufen um λ, dann linear zwischen den beiden Werten: Stufe {l0}: ({a}), Stufe {l1}: ({b}), Ergebnis ({c}).',
    coreCheck: 'Gleich dem Trilinear-Sampler des Kerns: ({c}).',
    saySetup:
      'Schritt 1 von {total}: Stufe 0, die {n}×{n}-Textur. {levels} Stufen bis 1×1; „Schritt“ baut die höheren Stufen Texel für Texel.',
    sayStep:
      'Schritt {k} von {total}: Texel ({i}, {j}) von Stufe {level} ist ¼ der Summe des 2×2-Blocks darunter auf Stufe {below}: ({v}).',
    notBuilt: 'noch nicht gebaut',
  },
  {
    pattern: 'Texture',
    size: 'Size of level 0 (texels per side)',
    step: 'Step',
    pu: 'Probe u',
    pv: 'Probe v',
    lod: 'Mip level λ',
    'pattern.checker': 'Checkerboard',
    'pattern.uvgrid': 'UV grid',
    'pattern.bricks': 'Bricks',
    'pattern.gradient': 'Gradient',
    'pattern.noise': 'Random colours',
    '4': "4 × 4 (the lecture's example)",
    '8': '8 × 8',
    '16': '16 × 16',
    figureLabel: 'The mip levels 0 to {top} side by side; level L has {n}/2 to the power L texels per side',
    levelLabel: 'Level {l}: {w}×{h}',
    probe: 'Probe ({u}, {v}) on level 0',
    dragHelp: 'Drag the probe on level 0 or move it with the arrow keys.',
    boxTitle: 'Box filter: every texel of the next level is ¼ of the sum of four',
    memoryTitle: 'Memory',
    memoryText:
      'All levels together need {r} times the memory of level 0 alone; for large textures the series tends to 4/3.',
    trilinearTitle: 'Trilinear (as in the lecture)',
    trilinearText:
      'Bilinear on the two levels around λ, then linear between the two values: level {l0}: ({a}), level {l1}: ({b}), result ({c}).',
    coreCheck: "Equal to the core's trilinear sampler: ({c}).",
    saySetup:
      'Step 1 of {total}: level 0, the {n}×{n} texture. {levels} levels down to 1×1; “Step” builds the higher levels texel by texel.',
    sayStep:
      'Step {k} of {total}: texel ({i}, {j}) of level {level} is ¼ of the sum of the 2×2 block below it on level {below}: ({v}).',
    notBuilt: 'not built yet',
  },
);
