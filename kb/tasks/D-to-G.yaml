frame: D-to-G
is-a: assembly-task-model
doc: >-
  Translate along the line joining the end points of the half great circle of D until the fourth contact occurs (Table II).
slots:
  start-relation: D
  end-relation: G
  action: move-to-contact
  approach-direction: {if-needed: maintaining-direction}
