// Strings of the "Transformation hierarchy" widget.
import { defineMessages } from '../../services/i18n';

export const msg = defineMessages(
  {
    bx: 'Sockel: Verschiebung x',
    th1: 'Schulter θ₁ (Grad)',
    th2: 'Ellbogen θ₂ (Grad)',
    th3: 'Handgelenk θ₃ (Grad)',
    grip: 'Greifer öffnen (Grad)',
    sel: 'Ausgewählter Knoten',
    n_base: 'Sockel',
    n_upper: 'Oberarm',
    n_fore: 'Unterarm',
    n_hand: 'Hand',
    n_fingerL: 'Finger links',
    n_fingerR: 'Finger rechts',
    tree: 'Szenengraph',
    canvasLabel:
      'Ein Roboterarm: Sockel, Oberarm, Unterarm, Hand und zwei Finger. Der ausgewählte Knoten und alles darunter sind farbig.',
    local: 'Lokale Matrix des Knotens (relativ zum Elternknoten)',
    chain: 'Weltmatrix: Produkt entlang der Kette von der Wurzel',
    say: '{node}: sein Ursprung liegt bei ({x}, {y}) in Weltkoordinaten. W = {chain}. Bewegt sich mit: {moves}.',
    note: 'Jeder Knoten speichert nur seine lokale Matrix. Die Weltmatrix ist das Produkt der lokalen Matrizen von der Wurzel bis zum Knoten: W = M_{Sockel}·M_{Oberarm}·…·M_{Knoten}. Ändert man einen Elternknoten (etwa die Schulter), ändert sich W für alle Kinder mit, ihre lokalen Matrizen bleiben gleich.',
    order:
      'Spaltenvektoren: Auf einen Punkt des Knotens wirkt zuerst seine eigene Matrix, zuletzt die der Wurzel.',
    select: '{node} auswählen',
  },
  {
    bx: 'Base: translation x',
    th1: 'Shoulder θ₁ (degrees)',
    th2: 'Elbow θ₂ (degrees)',
    th3: 'Wrist θ₃ (degrees)',
    grip: 'Open the gripper (degrees)',
    sel: 'Selected node',
    n_base: 'Base',
    n_upper: 'Upper arm',
    n_fore: 'Forearm',
    n_hand: 'Hand',
    n_fingerL: 'Left finger',
    n_fingerR: 'Right finger',
    tree: 'Scene graph',
    canvasLabel:
      'A robot arm: base, upper arm, forearm, hand and two fingers. The selected node and everything below it are coloured.',
    local: 'The node’s local matrix (relative to its parent)',
    chain: 'World matrix: the product along the chain from the root',
    say: '{node}: its origin is at ({x}, {y}) in world coordinates. W = {chain}. Moves with it: {moves}.',
    note: 'Each node stores only its local matrix. The world matrix is the product of the local matrices from the root down to the node: W = M_{base}·M_{upper}·…·M_{node}. Change a parent (the shoulder, say) and W changes for all its children, while their local matrices stay the same.',
    order: 'Column vectors: a point of the node meets its own matrix first and the root’s last.',
    select: 'Select {node}',
  },
);
