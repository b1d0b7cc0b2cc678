# Constants of recognition and planning. Lengths in metres, angles in degrees, areas in square metres.
frame: parameters
doc: 'Tolerances, the paper''s approach and start offsets and free-space height; the grippers are frames (kb/grippers.yaml).'
slots:
  contact-distance-tolerance: {value: 0.001, type: length, units: m, doc: Two faces closer than this (m) along their normal are coplanar.}
  contact-angle-tolerance: {value: 2, type: number, units: deg, doc: Normals within this angle (deg) of opposite make a contact pair.}
  contact-min-area: {value: 1.0e-6, type: number, units: m^2, doc: A contact pair whose faces overlap less than this (m^2) is no contact.}
  pose-change-tolerance:
    value: {position: 0.001, angle: 1}
    type: map
    units: 'm, deg'
    doc: An object whose pose changed by more than this (m, deg) between two observations was manipulated.
  approach-distance:
    value: 0.03
    type: length
    units: m
    doc: >-
      The paper's 3 cm: the approach configuration is the goal configuration moved this far along the
      approach direction; position control brings the object there, guarded or compliant motion goes on.
  start-distance:
    value: 0.01
    type: length
    units: m
    doc: >-
      The paper's 1 cm: the departure of a detach task (A-to-S) moves the object this far along the detach
      direction before transport; a guarded move may overrun its expected contact by this much.
  safe-height: {value: 0.30, type: length, units: m, doc: Height (m) above the world's z = 0 above which space is free for transport.}
  planner-seed:
    value: 1
    type: number
    doc: >-
      Seed (a whole number from 1) of the sampling planner of a collision-free transport: the same seed
      gives the same path; the program records it in its transport tasks.
  planner-sample-budget:
    value: 1000
    type: number
    doc: >-
      Most iterations (a whole number from 1; each draws one sample) the sampling planner takes to find a
      collision-free transport when the safe-height path collides; none found in them, the motion is
      reported boxed in (no program, exit 1). The answer does not depend on the machine's speed.
  planner-time-budget:
    value: 5.0
    type: number
    units: s
    doc: >-
      Longest time (s) the sampling planner searches, a cap on the wait that ends the search first only on
      a slow machine; none found in it, the motion is reported boxed in (no program, exit 1).
  planner-clearance:
    value: 0.003
    type: length
    units: m
    doc: >-
      Least distance (m) the planned poses of a collision-free transport keep, part and gripper, from every
      other object; the legs out of the departure and into the entry need only not enter anything.
  pose-correction-threshold:
    value: 1.0e-6
    type: number
    units: 'm, rad'
    doc: >-
      Part II: an observed pose whose contact face pairs are all coplanar within this (m, and rad for
      the normals) is used as observed; above it the goal configuration is the corrected pose. Mesh files
      are read in single precision, so smaller residuals are the files' rounding, not observation error.
  # Motion parameters of the robot commands (engine/planning/macro_steps.hpp says which command reads
  # which); a task model or a macro step may set its own. The defaults are the speeds the URScript
  # exporter always used.
  move-speed: {value: 0.2, type: number, units: m/s, doc: 'Tool speed (m/s) of a position-controlled move.'}
  move-acceleration: {value: 0.5, type: number, units: m/s^2, doc: 'Tool acceleration (m/s^2) of a position-controlled move.'}
  guard-speed: {value: 0.01, type: number, units: m/s, doc: 'Tool speed (m/s) of a guarded move towards its contact.'}
  compliant-speed: {value: 0.01, type: number, units: m/s, doc: 'Tool speed (m/s) of a compliant align or insert.'}
  fine-acceleration:
    value: 0.1
    type: number
    units: m/s^2
    doc: 'Tool acceleration (m/s^2) of the sensed motions: guarded move, align and insert.'
  contact-force:
    value: 10
    type: number
    units: N
    doc: 'Force (N) on the tool above which a guarded move has met its contact and stops.'
  guard-timeout:
    value: 5
    type: number
    units: s
    doc: 'Longest time (s) a guarded move may run before it must have met its contact.'
  force-limit:
    value: 20
    type: number
    units: N
    doc: 'Largest force (N) an align or insert may exert; above it the motion stops (fails).'
  compliance-gain:
    value: 500
    type: number
    units: N/m
    doc: >-
      Stiffness (N/m) of the complied directions of an align or insert: a correction of d metres pushes
      with this times d newtons, which must stay within the force limit.
  compliant-timeout:
    value: 10
    type: number
    units: s
    doc: 'Longest time (s) an align or insert may run before it must have reached its target.'
