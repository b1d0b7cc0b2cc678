frame: base
slots:
  size: {type: number, default: 1}
  count: {type: integer}
  name: {type: strng}
---
frame: child
is-a: task-modle
slots:
  size: big
---
frame: base
doc: a second base
---
frame: loop-a
is-a: loop-b
---
frame: loop-b
is-a: loop-a
---
frame: faceted
is-a: base
slots:
  size: {defualt: 2}
  count: {value: 2.5}
  goal: {if-needed: no-such-demon}
  other:
    if-needed: copy
    args: {from: nowhere, extra: size}
