name: no suitable object to hand over
description: >
  While H02 is out, H01 empties both milk boxes. H02 comes back and reaches for C1 believing it
  full; no look-alike is really full, so there is no answer.
  Control: nothing_suitable_control.yaml (H02 saw both emptied: hand over C1).
# Derivation. t=0: h01, h02 in the kitchen: both boxes learned; every chain content milk.
# Step 0 exit(h02). Steps 1-2 set both empty: h01 alone. Step 3 enter(h02): kept. Step 4
# reach(h02,c1): I = c1 (believed at the counter), wanted milk; no white milk_box really holds
# milk -> nothing suitable -> no answer. n = 5.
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
  - "exit(h02, kitchen)"
  - "set(h01, c0, content, empty)"
  - "set(h01, c1, content, empty)"
  - "enter(h02, kitchen)"
  - "reach(h02, c1)"
queries:
  - query: "should_give(h02, O)"
    expect: []
  - query: "false_belief(h02, c1)"
    expect: yes
  - query: "false_belief(h02, c0)"
    expect: yes
  - query: "believes(h01, believes(h02, val(c0, content, V)))"
    expect: [{V: milk}]
  - query: "val(c1, content, V)"
    expect: [{V: empty}]
  - query: "believes(h02, val(c1, content, V))"
    expect: [{V: milk}]
  - query: "false_belief(h02, c1) @ 1"
    expect: no
