world: stick-into-tilted-jig/warehouse
objects:
  - {name: warehouse-table, model: warehouse-table, pose: {position: [1.0, 0, 0], rpy: [0, 0, 0]}}
  - {name: stick1, model: stick, pose: {position: [0.9, 0, 0], rpy: [0, 0, 0]}}
