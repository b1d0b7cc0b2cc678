world: cube-into-tall-corner/after
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: corner1, model: corner-tall, pose: {position: [-0.1, -0.1, 0], rpy: [0, 0, 0]}}
  - {name: cube1, model: cube, pose: {position: [-0.06, -0.06, 0.02], rpy: [0, 0, 0]}}
