# The robot's grippers. An object frame lists in `grippers` those that fit it, in the order the planner
# prefers them; engine/recognition/gripper.hpp is the one reader of these frames and refuses impossible
# values (a size that is not positive, min-opening above max-opening) at their file:line. Lengths in metres,
# areas in square metres, forces in newtons, masses in kilograms.
frame: gripper-kind
is-a: enumeration
doc: How a gripper holds a part.
slots:
  values: [parallel-jaw, suction]
---
frame: gripper
abstract: true
doc: A tool the robot holds parts with; its concrete frames are the grippers of the cell.
slots:
  gripper-kind:
    type: gripper-kind
    required: true
    doc: 'How it holds a part: parallel-jaw (two fingers close on opposite faces) or suction (a cup on one flat face).'
---
frame: parallel-jaw-gripper
is-a: gripper
abstract: true
doc: >-
  Two parallel fingers, each a box, closing along the grasp's closing direction (engine/demons/finger_check.hpp);
  its grasps are the object frame's `grasps`, or those synthesised from opposite parallel faces.
slots:
  gripper-kind: parallel-jaw
  finger-width: {type: length, required: true, units: m, doc: 'Width (m) of one finger pad, across the closing direction.'}
  finger-depth: {type: length, required: true, units: m, doc: Thickness (m) of one finger along the closing direction.}
  finger-length: {type: length, required: true, units: m, doc: Length (m) of a finger along the approach direction.}
  max-opening: {type: length, required: true, units: m, doc: Widest opening (m) of the gripper.}
  min-opening: {type: length, required: true, units: m, doc: 'Narrowest grasp width (m) the gripper can hold; at most max-opening.'}
  closing-force: {type: number, required: true, units: N, doc: 'Force (N) with which the fingers close on the part.'}
---
frame: suction-gripper
is-a: gripper
abstract: true
doc: >-
  A suction cup on a stem: it holds a part by one planar face whose inscribed circle takes the cup,
  approaching along the face's inward normal (engine/demons/suction.hpp).
slots:
  gripper-kind: suction
  cup-radius: {type: length, required: true, units: m, doc: 'Radius (m) of the cup: the face must hold a circle this large.'}
  min-flat-area: {type: number, required: true, units: m^2, doc: 'Least area (m^2) of a planar face the cup can seal on.'}
  payload: {type: number, required: true, units: kg, doc: 'Heaviest part (kg) the cup holds; recorded, not checked (objects have no mass).'}
  stem-length:
    type: length
    required: true
    units: m
    doc: >-
      Length (m) of the cup and its stem along the approach: collision-checked as one cylinder of the cup's
      radius from just above the face (the cup's compliant lip) back towards the robot.
---
frame: standard-jaw
is-a: parallel-jaw-gripper
doc: The cell's parallel-jaw gripper (the finger sizes of the paper's examples).
slots:
  finger-width: 0.02
  finger-depth: 0.01
  finger-length: 0.04
  max-opening: 0.12
  min-opening: 0.005
  closing-force: 40
---
frame: standard-suction
is-a: suction-gripper
doc: The cell's suction gripper, a 30 mm cup on a 60 mm stem.
slots:
  cup-radius: 0.015
  min-flat-area: 0.0009
  payload: 1.0
  stem-length: 0.06
