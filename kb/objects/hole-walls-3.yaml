frame: hole-walls-3
is-a: fixture
doc: >-
  A square through hole whose walls on the -x, +x and -y sides are taller.
slots:
  mesh: ../../models/hole-walls-3.obj
