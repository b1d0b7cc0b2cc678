# Enumerated types: a frame is-a `enumeration` lists in `values` what a slot of its type may hold, so that
# `kb check` refuses anything else (`end-relation: Q`) and names the allowed values.
frame: enumeration
doc: A type whose values are exactly those listed in its slot `values`.
abstract: true
slots:
  values: {type: list, required: true, doc: The values a slot of this type may take.}
---
frame: relation-letter
is-a: enumeration
doc: The letters of the ten assembly relations (section III.B, Fig. 8); frame relation-X describes X.
slots:
  values: [S, A, B, C, D, E, F, G, H, I]
---
frame: task-kind
is-a: enumeration
doc: >-
  What a task model does: an arc of the procedure graph (assembly), a move through free space
  (transport), or the detach from where the part waits (disassembly).
slots:
  values: [assembly, transport, disassembly]
