world: slide-to-wall/after-cube
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: wall1, model: plate-tall, pose: {position: [-0.11, 0, 0], rpy: [0, 0, 0]}}
  - {name: box1, model: block, pose: {position: [-0.06, 0, 0], rpy: [0, 0, 0]}}
  - {name: cube2, model: cube, pose: {position: [0.12, 0.1, 0], rpy: [0, 0, 0]}}
