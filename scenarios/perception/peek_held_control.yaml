name: peeking into the mug in one's hand
description: >
  As peek_held.yaml, but Bob looks into the mug he holds (peek of a held object): he learns it
  is empty. Eve saw him look, but not what he saw.
# Derivation. Step 4 peek(bob,mug) (held by him): [bob] val(mug,content,empty) at 5. Step 5
# move to the counter: both. [eve,bob] keeps tea (peek is private). n = 6.
agents: [bob, eve]
rooms: [kitchen]
places:
  table: {room: kitchen, open: true}
  shelf: {room: kitchen, open: true}
  counter: {room: kitchen, open: true}
objects:
  mug: {kind: mug, colour: blue, content: tea}
  mug_b: {kind: mug, colour: blue, content: tea}
initial:
  in: {bob: kitchen, eve: kitchen}
  at: {mug: table, mug_b: shelf}
events:
  - "exit(bob, kitchen)"
  - "set(eve, mug, content, empty)"
  - "enter(bob, kitchen)"
  - "take(bob, mug)"
  - "peek(bob, mug)"
  - "move(bob, mug, counter)"
queries:
  - query: "believes(bob, val(mug, content, V))"
    expect: [{V: empty}]
  - query: "believes(bob, val(mug, content, V)) @ 4"
    expect: [{V: tea}]
  - query: "false_belief(bob, mug)"
    expect: no
  - query: "believes(eve, believes(bob, val(mug, content, V)))"
    expect: [{V: tea}]
  - query: "believes(bob, at(mug, P))"
    expect: [{P: counter}]
  - query: "val(mug, content, V)"
    expect: [{V: empty}]
