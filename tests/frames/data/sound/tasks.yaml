frame: motion-macro
---
frame: move-to-contact
is-a: motion-macro
---
frame: move
is-a: motion-macro
---
frame: task-model
doc: An abstract task model.
slots:
  start-relation: {type: relation}
  end-relation: {type: relation}
  action: {type: motion-macro}
  approach-distance: {default: 0.03, type: number}
  goal: {if-needed: copy, args: {from: start-relation}, type: string}
---
frame: S-to-A
is-a: task-model
doc: Put the object onto one face.
slots:
  start-relation: S
  end-relation: A
  action: move-to-contact
  twice:
    type: number
    if-needed: sum
    args: {of: [approach-distance, approach-distance]}
---
frame: A-to-B
is-a: task-model
slots:
  start-relation: A
  end-relation: B
  action: move
---
frame: A-to-A-slide
is-a: A-to-B
slots:
  end-relation: A
  approach-distance: {default: 0.05}
