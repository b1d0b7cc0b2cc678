world: cube-under-shelf/after
# cube1 on the table under the middle of the shelf's plate.
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: shelf1, model: shelf, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: cube1, model: cube, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
