frame: jig
is-a: fixture
doc: >-
  A work fixture with a blind square hole 0.04 m deep (a base and a collar above it) for the stick; set
  tilted on the table in examples/tilted-jig, so that its insertion axis is not vertical.
slots:
  mesh: ../../models/jig.obj
