# Constants of recognition and planning. Lengths in metres, angles in degrees, areas in square metres.
frame: parameters
doc: Tolerances, the paper's approach and start offsets, free-space height and the gripper's geometry.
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
  pose-correction-threshold:
    value: 1.0e-6
    type: number
    units: 'm, rad'
    doc: >-
      Part II: an observed pose whose contact face pairs are all coplanar within this (m, and rad for
      the normals) is used as observed; above it the goal configuration is the corrected pose. Mesh files
      are read in single precision, so smaller residuals are the files' rounding, not observation error.
  finger-width: {value: 0.02, type: length, units: m, doc: 'Width (m) of one finger pad, across the closing direction.'}
  finger-depth: {value: 0.01, type: length, units: m, doc: Thickness (m) of one finger along the closing direction.}
  finger-length: {value: 0.04, type: length, units: m, doc: Length (m) of a finger along the approach direction.}
  max-opening: {value: 0.12, type: length, units: m, doc: Widest opening (m) of the gripper.}
  min-opening: {value: 0.005, type: length, units: m, doc: Narrowest grasp width (m) the gripper can hold.}
