frame: S-to-S
is-a: transport-task-model
doc: >-
  Bring the object from the departure configuration at the warehouse to the entry configuration of its
  assembly in free space (section IV.D): up to the safe height, across, and down.
slots:
  start-relation: S
  end-relation: S
  action: move
  entry-configuration: {if-needed: departure-pose}
  goal-configuration: {if-needed: arrival-pose}
  approach-direction: {value: [0, 0, 1]}
  via-configurations:
    if-needed: transport-path
    args: {from: entry-configuration, to: goal-configuration, height: safe-height}
