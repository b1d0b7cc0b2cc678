frame: A-to-S
is-a: disassembly-task-model
doc: >-
  Detach the object from the warehouse table where it waits (given a priori, section IV.D): a pure detach
  motion along the contact normal to the departure configuration.
slots:
  start-relation: A
  end-relation: S
  action: move
  entry-configuration: {if-needed: pose-in-warehouse}
  approach-direction: {if-needed: detach-direction}
  goal-configuration:
    if-needed: offset-along
    args: {from: entry-configuration, along: approach-direction, distance: start-distance}
