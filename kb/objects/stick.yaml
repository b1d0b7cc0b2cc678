frame: stick
is-a: polyhedral-object
doc: >-
  The paper's stick (Fig. 13c), 0.02 x 0.02 x 0.08 m; its cross-section is the block's hole exactly.
  Origin at the centre of its bottom face. The end grasps hold its top 0.015 m only, so that the
  fingertips (half a finger depth, 0.005 m, past the grasp point) stay 0.005 m above anything up to
  0.06 m above its bottom: the walls of a hole that end higher than the rest (examples/stepped-holes).
slots:
  mesh: ../../models/stick.obj
  grasps:
    - {name: top-x, position: [0, 0, 0.065], approach: [0, 0, -1], closing: [1, 0, 0], width: 0.02}
    - {name: top-y, position: [0, 0, 0.065], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.02}
    - {name: top-x-end, position: [0, 0, 0.07], approach: [0, 0, -1], closing: [1, 0, 0], width: 0.02}
    - {name: top-y-end, position: [0, 0, 0.07], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.02}
    - {name: side-y, position: [0, 0, 0.06], approach: [1, 0, 0], closing: [0, 1, 0], width: 0.02}
