world: sticks-into-stepped-holes/warehouse
objects:
  - {name: warehouse-table, model: warehouse-table, pose: {position: [1.0, 0, 0], rpy: [0, 0, 0]}}
  - {name: stick1, model: stick, pose: {position: [0.85, -0.15, 0], rpy: [0, 0, 0]}}
  - {name: stick2, model: stick, pose: {position: [1.15, -0.15, 0], rpy: [0, 0, 0]}}
  - {name: stick3, model: stick, pose: {position: [0.85, 0.15, 0], rpy: [0, 0, 0]}}
  - {name: stick4, model: stick, pose: {position: [1.15, 0.15, 0], rpy: [0, 0, 0]}}
