frame: A-to-E
is-a: assembly-task-model
doc: >-
  From one contact face, fit the object perpendicular to the face's normal and insert it along the axis (Table II).
slots:
  start-relation: A
  end-relation: E
  action: insert-between
  approach-direction: {if-needed: insertion-axis}
  constraint-direction: {if-needed: constraint-axis, args: {relation: start-relation}}
