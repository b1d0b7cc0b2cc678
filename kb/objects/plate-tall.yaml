frame: plate-tall
is-a: fixture
doc: >-
  An upright plate 0.02 x 0.2 x 0.10 m (relation B between two plates).
slots:
  mesh: ../../models/plate-tall.obj
