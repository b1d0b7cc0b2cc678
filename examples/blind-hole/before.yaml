world: stick-into-blind-hole/before
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: socket1, model: socket, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
