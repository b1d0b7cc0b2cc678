world: cubes-into-channel/before
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: channel1, model: channel, pose: {position: [0, -0.1, 0], rpy: [0, 0, 0]}}
