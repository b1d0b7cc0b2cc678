frame: table
is-a: fixture
doc: >-
  The work table, 1.0 x 1.0 x 0.05 m; its top face is z = 0 of its frame.
slots:
  mesh: ../../models/table.obj
