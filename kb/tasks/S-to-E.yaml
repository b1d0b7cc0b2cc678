frame: S-to-E
is-a: assembly-task-model
doc: >-
  Align the object with the insertion axis and translate it along the axis into the hole (Table II).
slots:
  start-relation: S
  end-relation: E
  action: insert-into
  approach-direction: {if-needed: insertion-axis}
