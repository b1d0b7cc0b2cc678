world: sticks-into-stepped-holes/after-4
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: hole1, model: hole-wall-1, pose: {position: [-0.15, -0.15, 0], rpy: [0, 0, 0]}}
  - {name: hole2, model: hole-walls-opposite, pose: {position: [0.15, -0.15, 0], rpy: [0, 0, 0]}}
  - {name: hole3, model: hole-walls-adjacent, pose: {position: [-0.15, 0.15, 0], rpy: [0, 0, 0]}}
  - {name: hole4, model: hole-walls-3, pose: {position: [0.15, 0.15, 0], rpy: [0, 0, 0]}}
  - {name: stick1, model: stick, pose: {position: [-0.15, -0.15, 0.01], rpy: [0, 0, 0]}}
  - {name: stick2, model: stick, pose: {position: [0.15, -0.15, 0.01], rpy: [0, 0, 0]}}
  - {name: stick3, model: stick, pose: {position: [-0.15, 0.15, 0.01], rpy: [0, 0, 0]}}
  - {name: stick4, model: stick, pose: {position: [0.15, 0.15, 0.01], rpy: [0, 0, 0]}}
