frame: corner
is-a: fixture
doc: >-
  A corner fixture: a floor plate and two low walls along x and y (section III.B, relation F).
slots:
  mesh: ../../models/corner.obj
