frame: A-to-C
is-a: assembly-task-model
doc: >-
  Slide on the A contact towards a second face, perpendicular to the line where the two planes meet (Table II).
slots:
  start-relation: A
  end-relation: C
  action: move-to-contact
  approach-direction: {if-needed: contact-normal}
