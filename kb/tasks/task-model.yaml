# The abstract task models (section III.D, Fig. 12). A task model is a frame whose filled slots name a
# relation transition and a motion macro, and whose empty slots are the macro's motion parameters, each
# with the demon (kb/DEMONS.md) that fills it when the model is instantiated. Configurations are poses of
# the manipulated object in the world; directions are unit vectors in the world.
# Several task models may cover one transition: a variant is-a the general model and may say when it
# applies (`applies-when`); recognition uses the most specific applicable one and says why the others
# were not chosen (engine/recognition/task_model_choice.hpp).
frame: task-model
abstract: true
doc: An abstract task model; its instances carry the motion parameters of one observed task.
slots:
  kind: {type: task-kind, required: true, doc: 'assembly (an arc of the procedure graph), transport or disassembly.'}
  start-relation: {type: relation-letter, required: true, doc: 'The letter (S, A, ..., I) of the relation before the task; frame relation-X describes it.'}
  end-relation: {type: relation-letter, required: true, doc: 'The letter of the relation after the task.'}
  action: {type: motion-macro, required: true, doc: The motion macro that performs the task.}
  applies-when:
    type: map
    doc: >-
      When the model applies to a task of its transition, written {value: {...}}; every key must hold:
      object-is-a NAME or [NAMES] (the manipulated object's frame is-a one), object-slots {SLOT: {OP:
      BOUND}} (OP below, above, at-most, at-least, equals), touches-is-a NAME or [NAMES] (an object it
      touches at the task's goal), observed-before / observed-after LETTER or [LETTERS] (the observed
      task's relations). None: always. Of the applicable models of one transition the most specific in
      the is-a order is chosen (engine/recognition/applicability.hpp).
  manipulated-object:
    if-needed: manipulated-object
    type: string
    doc: The name of the object the task moves, in the world models.
  entry-configuration: {type: pose, doc: Where the task starts (object pose in the world).}
  approach-configuration: {type: pose, doc: Where position control hands over to sensed motion.}
  goal-configuration: {type: pose, doc: Where the task ends (object pose in the world).}
  approach-direction:
    type: direction
    doc: >-
      Unit direction from the goal configuration back towards the approach configuration (the contact
      normal, the pure detach direction or the insertion axis pointing out); the object moves along its
      opposite.
  via-configurations: {default: [], type: list, doc: Intermediate poses of a move (transport through free space).}
  constraint-direction:
    type: direction
    doc: >-
      Unit direction in the world that the insert-between macro complies along: the constrained direction
      of the relation it fits the object across (filled only by the task models that use insert-between).
  grasp: {type: grasp, doc: The grasp of the object (one of its candidates or a synthesised one).}
  approach-distance:
    if-needed: kb-parameter
    args: {name: approach-distance}
    type: length
    units: m
    doc: The paper's 3 cm offset of the approach configuration.
  start-distance:
    if-needed: kb-parameter
    args: {name: start-distance}
    type: length
    units: m
    doc: The paper's 1 cm offset of the departure and overrun of a guarded move.
  move-speed:
    if-needed: kb-parameter
    args: {name: move-speed}
    type: number
    units: m/s
    doc: Tool speed (m/s) of the task's moves.
  move-acceleration:
    if-needed: kb-parameter
    args: {name: move-acceleration}
    type: number
    units: m/s^2
    doc: Tool acceleration (m/s^2) of the task's moves.
---
frame: assembly-task-model
abstract: true
is-a: task-model
doc: >-
  An arc of the procedure graph (Fig. 10): achieves the end relation from the start relation. Its goal is
  the observed post-world pose when it is the last task of a path, else the pose the disassembly sweep
  found for its end relation.
slots:
  kind: assembly
  goal-configuration: {if-needed: goal-pose}
  entry-configuration:
    if-needed: entry-pose
    args: {otherwise: approach-configuration}
  approach-configuration:
    if-needed: offset-along
    args: {from: goal-configuration, along: approach-direction, distance: approach-distance}
  guard-distance:
    if-needed: sum
    args: {of: [approach-distance, start-distance]}
    type: length
    units: m
    doc: The longest a guarded move may run before it must have met its contact.
  guard-speed:
    if-needed: kb-parameter
    args: {name: guard-speed}
    type: number
    units: m/s
    doc: Tool speed (m/s) of the task's guarded moves.
  compliant-speed:
    if-needed: kb-parameter
    args: {name: compliant-speed}
    type: number
    units: m/s
    doc: Tool speed (m/s) of the task's aligns and inserts.
  fine-acceleration:
    if-needed: kb-parameter
    args: {name: fine-acceleration}
    type: number
    units: m/s^2
    doc: Tool acceleration (m/s^2) of the task's guarded moves, aligns and inserts.
  contact-force:
    if-needed: kb-parameter
    args: {name: contact-force}
    type: number
    units: N
    doc: Force (N) above which the task's guarded moves have met their contact.
  guard-timeout:
    if-needed: kb-parameter
    args: {name: guard-timeout}
    type: number
    units: s
    doc: Longest time (s) of one of the task's guarded moves.
  force-limit:
    if-needed: kb-parameter
    args: {name: force-limit}
    type: number
    units: N
    doc: Largest force (N) the task's aligns and inserts may exert.
  compliance-gain:
    if-needed: kb-parameter
    args: {name: compliance-gain}
    type: number
    units: N/m
    doc: Stiffness (N/m) of the complied directions of the task's aligns and inserts.
  compliant-timeout:
    if-needed: kb-parameter
    args: {name: compliant-timeout}
    type: number
    units: s
    doc: Longest time (s) of one of the task's aligns or inserts.
  grasp:
    if-needed: select-grasp
    args: {goal: goal-configuration, approach: approach-direction}
---
frame: transport-task-model
abstract: true
is-a: task-model
doc: >-
  Transport through free space (the paper's S-to-S): from the departure above the warehouse to the entry
  of the first assembly task, through poses at the safe height.
slots:
  kind: transport
  safe-height:
    if-needed: kb-parameter
    args: {name: safe-height}
    type: length
  grasp: {if-needed: same-grasp}
  planner-seed:
    if-needed: kb-parameter
    args: {name: planner-seed}
    type: number
    doc: >-
      The seed of the sampling planner that the transport-path demon runs when the safe-height path
      collides, recorded so that the program's path can be made again.
---
frame: disassembly-task-model
abstract: true
is-a: task-model
doc: >-
  Detach the object from where it waits (the paper's A-to-S at the warehouse table), known a priori.
slots:
  kind: disassembly
  grasp: {if-needed: same-grasp}
