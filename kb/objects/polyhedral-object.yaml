# The abstract object model. Every object frame names its mesh (relative to the frame file), the grippers
# that fit it (kb/grippers.yaml) and its candidate parallel-jaw grasps in the object's own frame, metres (a
# suction gripper's are found on the mesh's planar faces): `position` is the point midway between the
# finger pads, `approach` the unit direction in which the gripper moves onto the object, `closing` the unit
# direction along which the fingers close, `width` the opening across the object at the pads.
frame: polyhedral-object
doc: A rigid polyhedral object with a mesh and candidate grasps.
slots:
  mesh: {type: path, doc: 'The closed triangle mesh of the object, relative to this frame file; metres.'}
  grasps: {default: [], type: list, doc: 'Candidate grasps: {name, position, approach, closing, width}.'}
  grippers:
    default: [standard-jaw]
    type: list
    doc: >-
      The gripper frames (kb/grippers.yaml) that fit the object, in the order the planner prefers them: the
      grasp demon takes the best grasp of the first gripper that has a feasible one.
  fixed: {default: false, type: boolean, doc: True for furniture and fixtures that are never manipulated.}
---
frame: fixture
is-a: polyhedral-object
doc: An environmental object that is never picked up (tables, fixtures).
slots:
  fixed: true
