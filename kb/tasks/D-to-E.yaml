frame: D-to-E
is-a: assembly-task-model
doc: >-
  The maintaining motion of D is along the insertion axis: translate the object along it to the goal (Table II: as C-to-E).
slots:
  start-relation: D
  end-relation: E
  action: move
  approach-direction: {if-needed: insertion-axis}
