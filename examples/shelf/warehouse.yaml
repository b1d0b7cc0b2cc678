world: cube-under-shelf/warehouse
objects:
  - {name: warehouse-table, model: warehouse-table, pose: {position: [1.0, 0, 0], rpy: [0, 0, 0]}}
  - {name: cube1, model: cube, pose: {position: [0.9, 0.1, 0], rpy: [0, 0, 0]}}
