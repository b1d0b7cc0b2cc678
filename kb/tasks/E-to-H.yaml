frame: E-to-H
is-a: assembly-task-model
doc: >-
  Move along the insertion axis until the object meets the bottom: tetradirectional contact (Table II).
slots:
  start-relation: E
  end-relation: H
  action: move-to-contact
  approach-direction: {if-needed: maintaining-direction}
