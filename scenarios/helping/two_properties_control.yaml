name: every wanted value must match (control)
description: >
  As two_properties.yaml, but Cat sees Eve drink B1: she wants an empty cold bottle, and B1 is
  one: hand her B1.
# Derivation. Steps 0-1 set b2 warm, set b1 empty: both witness. Steps 2-3 exit/enter. Step 4
# reach(cat,b1): wanted content empty, temp cold; b1 is empty and cold -> b1. n = 5.
agents: [cat, eve]
rooms: [kitchen]
places:
  counter: {room: kitchen, open: true, pos: [0, 0]}
  table: {room: kitchen, open: true, pos: [1, 0]}
  fridge: {room: kitchen, open: false, pos: [5, 0]}
objects:
  b1: {kind: bottle, colour: clear, content: milk, temp: cold}
  b2: {kind: bottle, colour: clear, content: milk, temp: cold}
  b3: {kind: bottle, colour: clear, content: milk, temp: cold}
initial:
  in: {cat: kitchen, eve: kitchen}
  at: {b1: counter, b2: table, b3: fridge}
events:
  - "set(eve, b2, temp, warm)"
  - "set(eve, b1, content, empty)"
  - "exit(cat, kitchen)"
  - "enter(cat, kitchen)"
  - "reach(cat, b1)"
queries:
  - query: "believes(cat, val(b1, content, V))"
    expect: [{V: empty}]
  - query: "false_belief(cat, b1)"
    expect: no
  - query: "should_give(cat, O)"
    expect: [{O: b1}]
  - query: "val(b2, temp, V)"
    expect: [{V: warm}]
  - query: "believes(eve, believes(cat, val(b1, content, V)))"
    expect: [{V: empty}]
  - query: "believes(cat, val(b1, content, V)) @ 1"
    expect: [{V: milk}]
