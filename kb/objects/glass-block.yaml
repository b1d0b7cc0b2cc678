# Parts that a hard contact could break, and how much force they take: the slot that task models'
# applies-when conditions read to choose a gentle placement (kb/tasks/S-to-A-fragile.yaml).
frame: fragile-part
is-a: polyhedral-object
abstract: true
doc: A part that a hard contact could chip or break (glass, ceramic, a thin casting).
slots:
  max-contact-force:
    type: number
    units: N
    doc: >-
      The largest force (N) the part may take at a contact being made. A guarded move stops when its
      contact force is reached, so a part that takes less than that force needs a gentler task model.
---
frame: glass-block
is-a: [fragile-part, block]
doc: >-
  A glass block with the paper's block's shape and grasps (0.08 x 0.08 x 0.06 m, a 0.02 m square
  through hole), which takes at most 5 N at a contact.
slots:
  max-contact-force: 5
