# A variant of S-to-E (a variant is a frame that is-a the general model, chosen where its applies-when
# holds): a part made to fit its hole closely is brought, under position control, to 1 cm above its goal
# instead of the paper's 3 cm, so that the free-space move ends near the hole and the compliant part of
# the insertion (align, then insert with the perpendicular directions complying) is short. Parts without
# a hole-clearance, or a looser one, keep S-to-E. A slower insertion speed for these parts belongs here
# too, as this frame's override of the insert step's speed once macros carry one.
frame: S-to-E-tight
is-a: S-to-E
doc: >-
  Insert a part whose clearance in its hole is below 0.5 mm along the insertion axis, approached from
  1 cm above its goal.
slots:
  applies-when:
    value:
      object-slots: {hole-clearance: {below: 0.0005}}
  approach-distance: 0.01
