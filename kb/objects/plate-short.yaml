frame: plate-short
is-a: fixture
doc: >-
  An upright plate 0.02 x 0.2 x 0.06 m, lower than plate-tall.
slots:
  mesh: ../../models/plate-short.obj
