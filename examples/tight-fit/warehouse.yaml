world: tight-fit/warehouse
objects:
  - {name: warehouse-table, model: warehouse-table, pose: {position: [1.0, 0, 0], rpy: [0, 0, 0]}}
  - {name: block1, model: block, pose: {position: [0.85, 0.15, 0], rpy: [0, 0, 0]}}
  - {name: block2, model: block, pose: {position: [1.15, 0.15, 0], rpy: [0, 0, 0]}}
  - {name: stick1, model: stick, pose: {position: [0.85, -0.15, 0], rpy: [0, 0, 0]}}
  - {name: pin1, model: pin, pose: {position: [1.15, -0.15, 0], rpy: [0, 0, 0]}}
