frame: block
is-a: polyhedral-object
doc: >-
  The paper's block (Fig. 13b), 0.08 x 0.08 x 0.04 m with a 0.02 x 0.02 m square through hole for the
  stick along its z axis; origin at the centre of its bottom face.
slots:
  mesh: ../../models/block.obj
  grasps:
    - {name: top-x, position: [0, 0, 0.03], approach: [0, 0, -1], closing: [1, 0, 0], width: 0.08}
    - {name: top-y, position: [0, 0, 0.03], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.08}
    - {name: side-x, position: [0, 0, 0.02], approach: [1, 0, 0], closing: [0, 1, 0], width: 0.08}
