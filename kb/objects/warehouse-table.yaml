frame: warehouse-table
is-a: fixture
doc: >-
  The warehouse table where new parts wait, 0.6 x 0.6 x 0.05 m; its top face is z = 0.
slots:
  mesh: ../../models/warehouse-table.obj
