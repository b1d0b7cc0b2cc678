# The ten assembly relations of Ikeuchi & Suehiro (1994), section III.B, Fig. 8: for each, the DOF triple
# (maintaining, detaching, constraining; they sum to 3) and the shape of the admissible region of
# translation directions on the Gaussian sphere. Frames are named relation-X so that they never clash
# with task-model names (S-to-A, ...); the letter is in slot `letter`.
frame: relation
doc: >-
  An assembly relation: the face-contact relation between the manipulated object and its environment,
  characterised by the admissible translation directions {d : N_i . d >= 0} of its contact normals N_i.
slots:
  letter: {type: string, doc: 'The letter of the relation as the paper writes it (S, A, ..., I).'}
  dof-maintaining: {type: integer, doc: DOF of the motions that keep every contact (the cone's lineality space).}
  dof-detaching: {type: integer, doc: DOF of the pure detaching motions.}
  dof-constraining: {type: integer, doc: DOF left constrained; maintaining + detaching + constraining = 3.}
  admissible-region: {type: string, doc: The shape of the admissible region on the Gaussian sphere.}
  contact-directions: {type: string, doc: 'How many distinct contact directions, and how they lie.'}
---
frame: relation-S
is-a: relation
doc: No face contact; every translation keeps the relation.
slots:
  letter: S
  dof-maintaining: 3
  dof-detaching: 0
  dof-constraining: 0
  admissible-region: sphere
  contact-directions: none
---
frame: relation-A
is-a: relation
doc: Unidirectional contact (Fig. 3); the admissible region is a hemisphere (uniangular region).
slots:
  letter: A
  dof-maintaining: 2
  dof-detaching: 1
  dof-constraining: 0
  admissible-region: hemisphere
  contact-directions: one direction
---
frame: relation-B
is-a: relation
doc: Bidirectional contact of rank 1 (Fig. 4b); two opposite normals leave a great circle.
slots:
  letter: B
  dof-maintaining: 2
  dof-detaching: 0
  dof-constraining: 1
  admissible-region: great-circle
  contact-directions: two opposite directions
---
frame: relation-C
is-a: relation
doc: Bidirectional contact of rank 2 (Fig. 4a); the admissible region is a crescent (biangular region).
slots:
  letter: C
  dof-maintaining: 1
  dof-detaching: 2
  dof-constraining: 0
  admissible-region: biangle
  contact-directions: two independent directions
---
frame: relation-D
is-a: relation
doc: Tridirectional contact of rank 2 with one opposite pair (Fig. 5d); a half great circle is admissible.
slots:
  letter: D
  dof-maintaining: 1
  dof-detaching: 1
  dof-constraining: 1
  admissible-region: half-great-circle
  contact-directions: an opposite pair and a third direction, coplanar
---
frame: relation-E
is-a: relation
doc: Coplanar contact directions that leave only the two poles of the insertion axis (Fig. 5c).
slots:
  letter: E
  dof-maintaining: 1
  dof-detaching: 0
  dof-constraining: 2
  admissible-region: pole-pair
  contact-directions: three or more coplanar directions not contained in a half plane
---
frame: relation-F
is-a: relation
doc: Tridirectional contact of rank 3 (Fig. 5a); a spherical triangle of pure detaching directions.
slots:
  letter: F
  dof-maintaining: 0
  dof-detaching: 3
  dof-constraining: 0
  admissible-region: triangle
  contact-directions: three independent directions
---
frame: relation-G
is-a: relation
doc: Tetradirectional contact whose admissible region is an arc of a great circle (Fig. 7b).
slots:
  letter: G
  dof-maintaining: 0
  dof-detaching: 2
  dof-constraining: 1
  admissible-region: arc
  contact-directions: an opposite pair and two further directions
---
frame: relation-H
is-a: relation
doc: Tetradirectional contact whose admissible region is a single point (Fig. 7c).
slots:
  letter: H
  dof-maintaining: 0
  dof-detaching: 1
  dof-constraining: 2
  admissible-region: pole
  contact-directions: coplanar directions surrounding an axis, plus one along it
---
frame: relation-I
is-a: relation
doc: No admissible direction; the object is locked (Fig. 6).
slots:
  letter: I
  dof-maintaining: 0
  dof-detaching: 0
  dof-constraining: 3
  admissible-region: empty
  contact-directions: directions that positively span the sphere
