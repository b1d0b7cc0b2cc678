frame: A-to-B
is-a: assembly-task-model
doc: >-
  Translate the object along the plane of its A contact until the opposite face is met at the goal (Table II).
slots:
  start-relation: A
  end-relation: B
  action: move
  approach-direction: {if-needed: lateral-direction}
