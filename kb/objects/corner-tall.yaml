frame: corner-tall
is-a: fixture
doc: >-
  A corner fixture with tall walls: a floor plate and two walls along x and y rising 0.06 m above it,
  higher than a cube in the corner, so that no finger fits between the cube and a wall (relation F).
slots:
  mesh: ../../models/corner-tall.obj
