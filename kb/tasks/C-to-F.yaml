frame: C-to-F
is-a: assembly-task-model
doc: >-
  Perform the maintaining motion of C until the third contact occurs (Table II).
slots:
  start-relation: C
  end-relation: F
  action: move-to-contact
  approach-direction: {if-needed: maintaining-direction}
