world: slide-to-wall/warehouse
objects:
  - {name: warehouse-table, model: warehouse-table, pose: {position: [1.0, 0, 0], rpy: [0, 0, 0]}}
  - {name: cube2, model: cube, pose: {position: [0.9, 0.1, 0], rpy: [0, 0, 0]}}
