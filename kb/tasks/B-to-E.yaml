frame: B-to-E
is-a: assembly-task-model
doc: >-
  From between two opposite faces, fit the object to the remaining faces and insert it along the axis (Table II: as A-to-E).
slots:
  start-relation: B
  end-relation: E
  action: insert-between
  approach-direction: {if-needed: insertion-axis}
  constraint-direction: {if-needed: constraint-axis, args: {relation: start-relation}}
