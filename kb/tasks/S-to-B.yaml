frame: S-to-B
is-a: assembly-task-model
doc: >-
  Fit the object across the gap between two opposite faces, then translate it between them (Table II).
slots:
  start-relation: S
  end-relation: B
  action: insert-between
  approach-direction: {if-needed: lateral-direction}
  constraint-direction: {if-needed: constraint-axis, args: {relation: end-relation}}
