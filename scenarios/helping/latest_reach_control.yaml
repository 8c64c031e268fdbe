name: "the latest reach counts (control: emptying seen)"
description: >
  As latest_reach.yaml, but Dan sees Eve empty M1: hand him M1 itself.
# Derivation. Step 0 set: dan, eve -> [dan] m1 empty. Steps 1-2 exit/enter: kept. Step 3
# reach(dan,m2) -> at 4: m2. Step 4 reach(dan,m1): I = m1, wanted empty, m1 is empty -> m1.
# n = 5.
agents: [dan, eve]
rooms: [kitchen]
places:
  counter: {room: kitchen, open: true, pos: [0, 0]}
  left: {room: kitchen, open: true, pos: [-2, 0]}
  right: {room: kitchen, open: true, pos: [2, 0]}
  desk: {room: kitchen, open: true, pos: [10, 0]}
objects:
  m1: {kind: mug, colour: blue, content: tea}
  m2: {kind: mug, colour: blue, content: tea}
  zeta: {kind: mug, colour: blue, content: tea}
  alpha: {kind: mug, colour: blue, content: tea}
initial:
  in: {dan: kitchen, eve: kitchen}
  at: {m1: counter, zeta: left, alpha: right, m2: desk}
events:
  - "set(eve, m1, content, empty)"
  - "exit(dan, kitchen)"
  - "enter(dan, kitchen)"
  - "reach(dan, m2)"
  - "reach(dan, m1)"
queries:
  - query: "should_give(dan, O)"
    expect: [{O: m1}]
  - query: "should_give(dan, O) @ 3"
    expect: [{O: m2}]
  - query: "false_belief(dan, m1)"
    expect: no
  - query: "val(m1, content, V)"
    expect: [{V: empty}]
  - query: "believes(dan, val(m1, content, V))"
    expect: [{V: empty}]
  - query: "believes(eve, believes(dan, val(m1, content, V)))"
    expect: [{V: empty}]
