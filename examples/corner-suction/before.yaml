world: cube-into-tall-corner/before
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: corner1, model: corner-tall, pose: {position: [-0.1, -0.1, 0], rpy: [0, 0, 0]}}
