# Parts made to fit a hole, and how closely: the slot that task models' applies-when conditions read to
# choose a close-fit insertion (kb/tasks/S-to-E-tight.yaml).
frame: peg
is-a: polyhedral-object
doc: A part made to be inserted into a hole.
slots:
  hole-clearance:
    type: length
    doc: >-
      The clearance (m) between the part and the hole it is made for, per side. The meshes are drawn at
      nominal size (the part touches the hole's walls), so it is given here.
---
frame: pin
is-a: [peg, stick]
doc: >-
  A precision-ground stick: the stick's shape and grasps (0.02 x 0.02 x 0.08 m), made to fit the block's
  hole with 0.1 mm clearance per side.
slots:
  hole-clearance: 0.0001
