world: fragile/after-block1
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: block1, model: block, pose: {position: [-0.1, 0.05, 0], rpy: [0, 0, 0]}}
