# A small sound knowledge base for the tests: relations, macros and task models.
frame: relation
doc: A contact relation.
slots:
  letter: {type: string}
---
frame: S
is-a: relation
slots:
  letter: S
---
frame: A
is-a: relation
slots:
  letter: A
---
frame: B
is-a: relation
slots:
  letter: B
