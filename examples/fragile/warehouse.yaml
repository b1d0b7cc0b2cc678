world: fragile/warehouse
objects:
  - {name: warehouse-table, model: warehouse-table, pose: {position: [1.0, 0, 0], rpy: [0, 0, 0]}}
  - {name: block1, model: block, pose: {position: [0.85, 0.15, 0], rpy: [0, 0, 0]}}
  - {name: glass1, model: glass-block, pose: {position: [1.15, 0.15, 0], rpy: [0, 0, 0]}}
  - {name: stick1, model: stick, pose: {position: [0.85, -0.15, 0], rpy: [0, 0, 0]}}
  - {name: stick2, model: stick, pose: {position: [1.15, -0.15, 0], rpy: [0, 0, 0]}}
