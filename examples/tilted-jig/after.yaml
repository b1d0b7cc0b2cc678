world: stick-into-tilted-jig/after
# stick1 at the bottom of the jig's hole: the jig's pose times (0, 0, 0.02).
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: jig1, model: jig, pose: {position: [0, 0, 0.02], rpy: [30, 0, 0]}}
  - {name: stick1, model: stick, pose: {position: [0, -0.01, 0.037320508075688772], rpy: [30, 0, 0]}}
