frame: C-to-E
is-a: assembly-task-model
doc: >-
  The maintaining motion of C is along the insertion axis: translate the object along it to the goal (Table II).
slots:
  start-relation: C
  end-relation: E
  action: move
  approach-direction: {if-needed: insertion-axis}
