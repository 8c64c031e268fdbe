name: reaching for an object one already holds (control)
description: >
  As held_target.yaml, but Bob saw Eve empty his mug. He wants an empty mug; the only one is the
  mug he already holds, which (held) is not suitable: there is no object to hand him.
# Derivation. Step 0 set: bob, eve -> [bob] mug empty. Steps 1-2 exit/enter, step 3 take, step 4
# reach. should_give: I = mug; wanted: blue mug + empty; suitable objects must be at a place with
# content empty: none (mug is held; mug_b, mug_c hold tea) -> no answer. n = 5.
agents: [bob, eve]
rooms: [kitchen, study]
places:
  counter: {room: kitchen, open: true}
  shelf: {room: kitchen, open: true}
  desk: {room: study, open: true}
objects:
  mug: {kind: mug, colour: blue, content: tea}
  mug_b: {kind: mug, colour: blue, content: tea}
  mug_c: {kind: mug, colour: blue, content: tea}
initial:
  in: {bob: kitchen, eve: kitchen}
  at: {mug: counter, mug_b: shelf, mug_c: desk}
events:
  - "set(eve, mug, content, empty)"
  - "exit(bob, kitchen)"
  - "enter(bob, kitchen)"
  - "take(bob, mug)"
  - "reach(bob, mug)"
queries:
  - query: "false_belief(bob, mug)"
    expect: no
  - query: "should_give(bob, O)"
    expect: []
  - query: "val(mug, content, V)"
    expect: [{V: empty}]
  - query: "believes(bob, val(mug, content, V))"
    expect: [{V: empty}]
  - query: "believes(eve, believes(bob, val(mug, content, V)))"
    expect: [{V: empty}]
  - query: "should_give(bob, O) @ 3"
    expect: []
