# A variant of S-to-A (a variant is a frame that is-a the general model, chosen where its applies-when
# holds): a part that takes less force than the default guarded move presses with (contact-force in
# kb/parameters.yaml, 10 N) is brought by position control to 1 cm above its face instead of 3, lowered
# slowly so that it stops at a light touch (the guarded move's time-out grows with the slower speed), and
# the align that follows complies softly. Parts without a max-contact-force, or a larger one, keep S-to-A.
frame: S-to-A-fragile
is-a: S-to-A
doc: >-
  Put a fragile part onto a face of the environment: from 1 cm above it, a guarded move at 2 mm/s that
  stops at 2 N, then a soft (200 N/m) align.
slots:
  applies-when:
    value:
      object-slots: {max-contact-force: {below: 10}}
  approach-distance: 0.01
  guard-speed: 0.002
  guard-timeout: 12
  contact-force: 2
  compliance-gain: 200
