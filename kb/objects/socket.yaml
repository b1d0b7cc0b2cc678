frame: socket
is-a: fixture
doc: >-
  A block with a blind square hole for the stick (relation H when the stick is at the bottom).
slots:
  mesh: ../../models/socket.obj
