world: castle-block-stick/after-castle
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: castle1, model: castle, pose: {position: [0.1, 0.05, 0], rpy: [0, 0, 0]}}
