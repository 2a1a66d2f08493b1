# Object kinds the bench scatters through generated houses as distractors, with the
# state/container and shape each comes in. The target of every problem is the house's only
# coke (a can), so "bring me a coke" names exactly one object.
target: {kind: coke, state: can, shape: cylinder}
distractors:
  - {kind: cup, state: cup, shape: cylinder}
  - {kind: book, state: box, shape: box}
  - {kind: water, state: bottle, shape: cylinder}
  - {kind: remote, state: box, shape: box}
  - {kind: newspaper, state: box, shape: box}
  - {kind: apple, state: box, shape: sphere}
  - {kind: ball, state: box, shape: sphere}
  - {kind: juice, state: glass, shape: cylinder}
  - {kind: milk, state: bottle, shape: cylinder}
  - {kind: towel, state: box, shape: box}
