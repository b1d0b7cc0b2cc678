frame: unknown-key
colour: red
---
frame: left
slots:
  x: {default: 1}
---
frame: right
slots:
  x: {default: 2}
---
frame: both
is-a: [left, right]
---
frame: both-child
is-a: both
---
frame: crossed
is-a: [left, right]
slots:
  x: {default: 3}
