frame: cube
is-a: polyhedral-object
doc: A 0.04 m cube; origin at the centre of its bottom face.
slots:
  mesh: ../../models/cube.obj
  # The jaw first; the suction cup where no finger fits (examples/corner-suction).
  grippers: [standard-jaw, standard-suction]
  grasps:
    - {name: top-x, position: [0, 0, 0.035], approach: [0, 0, -1], closing: [1, 0, 0], width: 0.04}
    - {name: top-y, position: [0, 0, 0.035], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.04}
    - {name: side-x, position: [0, 0, 0.02], approach: [1, 0, 0], closing: [0, 1, 0], width: 0.04}
