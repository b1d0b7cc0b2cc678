world: stick-into-tilted-jig/before
# The jig tilted by 30 degrees about x, resting on the table along its lower edge.
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: jig1, model: jig, pose: {position: [0, 0, 0.02], rpy: [30, 0, 0]}}
