frame: hole-wall-1
is-a: fixture
doc: >-
  A square through hole whose wall on the -x side is taller than the others.
slots:
  mesh: ../../models/hole-wall-1.obj
