world: cubes-into-channel/after-end
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: channel1, model: channel, pose: {position: [0, -0.1, 0], rpy: [0, 0, 0]}}
  - {name: cube1, model: cube, pose: {position: [0, 0.02, 0.02], rpy: [0, 0, 0]}}
  - {name: cube2, model: cube, pose: {position: [0, -0.06, 0.02], rpy: [0, 0, 0]}}
