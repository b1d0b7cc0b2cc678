frame: shelf
is-a: fixture
doc: >-
  A shelf over the work area: a plate 0.12 m above the floor on four corner posts; a part placed under it
  cannot be lowered from the safe height and must come in from a side (examples/shelf).
slots:
  mesh: ../../models/shelf.obj
