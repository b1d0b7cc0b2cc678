frame: castle
is-a: polyhedral-object
doc: The paper's castle (Fig. 13a), 0.10 x 0.10 x 0.06 m; origin at the centre of its bottom face.
slots:
  mesh: ../../models/castle.obj
  grasps:
    - {name: top-x, position: [0, 0, 0.045], approach: [0, 0, -1], closing: [1, 0, 0], width: 0.10}
    - {name: top-y, position: [0, 0, 0.045], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.10}
