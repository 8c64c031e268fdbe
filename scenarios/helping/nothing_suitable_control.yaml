name: no suitable object to hand over (control)
description: >
  As nothing_suitable.yaml, but H02 sees both boxes emptied: C1 is what he wants.
# Derivation. Steps 0-1 set both empty: h01, h02 witness. Steps 2-3 exit/enter: kept. Step 4
# reach(h02,c1): wanted empty, c1 is empty -> c1. n = 5.
agents: [h01, h02]
rooms: [kitchen]
places:
  counter: {room: kitchen, open: true, pos: [0, 0]}
  table: {room: kitchen, open: true, pos: [3, 0]}
objects:
  c0: {kind: milk_box, colour: white, content: milk}
  c1: {kind: milk_box, colour: white, content: milk}
initial:
  in: {h01: kitchen, h02: kitchen}
  at: {c0: table, c1: counter}
events:
  - "set(h01, c0, content, empty)"
  - "set(h01, c1, content, empty)"
  - "exit(h02, kitchen)"
  - "enter(h02, kitchen)"
  - "reach(h02, c1)"
queries:
  - query: "should_give(h02, O)"
    expect: [{O: c1}]
  - query: "false_belief(h02, c1)"
    expect: no
  - query: "val(c0, content, V)"
    expect: [{V: empty}]
  - query: "believes(h02, val(c1, content, V))"
    expect: [{V: empty}]
  - query: "believes(h01, believes(h02, val(c1, content, V)))"
    expect: [{V: empty}]
  - query: "should_give(h02, O) @ 3"
    expect: []
