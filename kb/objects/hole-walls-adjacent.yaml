frame: hole-walls-adjacent
is-a: fixture
doc: >-
  A square through hole whose walls on the -x and -y sides are taller.
slots:
  mesh: ../../models/hole-walls-adjacent.obj
