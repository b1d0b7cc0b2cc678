world: stick-into-blind-hole/after
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: socket1, model: socket, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: stick1, model: stick, pose: {position: [0, 0, 0.01], rpy: [0, 0, 0]}}
