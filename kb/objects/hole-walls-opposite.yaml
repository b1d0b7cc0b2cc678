frame: hole-walls-opposite
is-a: fixture
doc: >-
  A square through hole whose walls on the -x and +x sides are taller.
slots:
  mesh: ../../models/hole-walls-opposite.obj
