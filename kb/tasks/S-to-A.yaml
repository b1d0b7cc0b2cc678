frame: S-to-A
is-a: assembly-task-model
doc: >-
  Put the object onto a face of the environment: a pure attaching motion against the contact normal until the face contact occurs (Table II).
slots:
  start-relation: S
  end-relation: A
  action: move-to-contact
  approach-direction: {if-needed: contact-normal}
