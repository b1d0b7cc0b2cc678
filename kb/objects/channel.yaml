frame: channel
is-a: fixture
doc: >-
  A U channel along y with low side walls, closed at y = 0 by an end wall (relations D and G).
slots:
  mesh: ../../models/channel.obj
