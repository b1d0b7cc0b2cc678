world: cube-under-shelf/before
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: shelf1, model: shelf, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
