# The four motion macros of section III.D and Fig. 11. Each macro's `steps` is a list of declarative
# command templates; a value that names a slot of the task (entry-configuration, approach-direction, ...)
# is read from the instantiated task frame when the macro is expanded, anything else is a constant.
#
# Commands (expanded by engine/planning):
#   move          position-controlled translation of the grasped object from `from` to `to`, through the
#                 configurations in `via` (a list slot, may be empty).
#   guarded-move  translation from `from` along the opposite of `against` (a unit direction slot), stopped
#                 at the first contact (`until: contact`) or after `max-distance` metres (then it fails).
#   align         compliant motion that seats the object at `to`: the directions named in `comply` (slots)
#                 are force controlled, the others position controlled; `mode` says which contacts it keeps.
#   insert        translation along the opposite of `axis` to `to` under compliance perpendicular to the
#                 axis (`comply: perpendicular`), stopped at `to` or at contact (`until`).
#
# Motion parameters (positive numbers; engine/planning/macro_steps.hpp). A step may set one with its key,
# as a constant (`speed: 0.005`) or the name of a task slot (`speed: guard-speed`); one it does not set
# is read from the task's slot named here, which a task model may set (`guard-speed: 0.005`) and whose
# default is in kb/parameters.yaml. A key its command does not take is an error at `apo kb check`.
#   move          speed (m/s, slot move-speed), acceleration (m/s^2, move-acceleration)
#   guarded-move  speed (guard-speed), acceleration (fine-acceleration), contact-force (N: the contact is
#                 met when the force exceeds it; contact-force), timeout (s, guard-timeout)
#   align, insert speed (compliant-speed), acceleration (fine-acceleration), force-limit (N: the most the
#                 motion may push; force-limit), compliance-gain (N/m: stiffness of the complied
#                 directions; compliance-gain), timeout (s, compliant-timeout)
frame: motion-macro
doc: >-
  A template of manipulator operations that, given the control parameters in a task's slots, achieves the
  task's end relation with one control strategy (section III.C).
slots:
  steps: {type: list, doc: The command templates in order; values naming task slots are read from the task.}
  control: {type: string, doc: The control mode of the macro's final motion.}
---
frame: move
is-a: motion-macro
doc: Translate the manipulated object from the entry configuration to the goal configuration.
slots:
  control: position
  steps:
    - {command: move, from: entry-configuration, via: via-configurations, to: goal-configuration}
---
frame: move-to-contact
is-a: motion-macro
doc: >-
  Move to the approach configuration, translate along the opposite of the approach direction until a face
  of the environment is touched, then align the object's face with it.
slots:
  control: guarded
  steps:
    - {command: move, from: entry-configuration, via: via-configurations, to: approach-configuration}
    - {command: guarded-move, from: approach-configuration, against: approach-direction, until: contact,
       max-distance: guard-distance}
    - {command: align, to: goal-configuration, comply: [approach-direction], mode: keep-contact}
---
frame: insert-between
is-a: motion-macro
doc: >-
  Fit the object across the gap between a pair of opposite contact faces, then translate it between them
  to the goal configuration; rotation and translation along the faces stay free.
slots:
  control: compliant
  steps:
    - {command: move, from: entry-configuration, via: via-configurations, to: approach-configuration}
    - {command: align, to: approach-configuration, comply: [constraint-direction], mode: fit-between}
    - {command: insert, from: approach-configuration, axis: approach-direction, to: goal-configuration,
       comply: [constraint-direction], until: goal}
---
frame: insert-into
is-a: motion-macro
doc: >-
  Fit the object to the insertion axis, then translate it along the axis to the goal configuration; only
  translation along the axis stays free.
slots:
  control: compliant
  steps:
    - {command: move, from: entry-configuration, via: via-configurations, to: approach-configuration}
    - {command: align, to: approach-configuration, comply: perpendicular, mode: fit-axis}
    - {command: insert, from: approach-configuration, axis: approach-direction, to: goal-configuration,
       comply: perpendicular, until: goal}
