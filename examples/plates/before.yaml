world: cube-between-plates/before
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: plate1, model: plate-tall, pose: {position: [-0.03, 0, 0], rpy: [0, 0, 0]}}
  - {name: plate2, model: plate-short, pose: {position: [0.03, 0, 0], rpy: [0, 0, 0]}}
