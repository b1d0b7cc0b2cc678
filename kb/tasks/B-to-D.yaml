frame: B-to-D
is-a: assembly-task-model
doc: >-
  Move between the two opposite faces towards a third face until it is touched (Table II).
slots:
  start-relation: B
  end-relation: D
  action: move-to-contact
  approach-direction: {if-needed: contact-normal}
