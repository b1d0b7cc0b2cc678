world: slide-to-wall/before
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: wall1, model: plate-tall, pose: {position: [-0.11, 0, 0], rpy: [0, 0, 0]}}
  - {name: box1, model: block, pose: {position: [0.08, 0.03, 0], rpy: [0, 0, 15]}}
