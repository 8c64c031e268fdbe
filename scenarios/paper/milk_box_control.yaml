name: milk box emptied with the recipient watching (helping test, control)
description: >
  Yuan et al. 2020, Fig. 6 (bottom). As milk_box.yaml, but H02 is in the room when H01 empties
  C01: no false belief; H02 reaches for C01 to throw it away, so C01 is the object to hand over.
# Derivation. Step 0 enter(h02): [h02] learns every box. Step 1 enter(h01). Step 2 set: h00,
# h01, h02 witness -> [h02] and [h00,h02] believe val(c01,content,empty). Step 3 exit(h01).
# Step 4 reach(h02,c01). n = 5. should_give: I = c01 (believed at its real site); wanted: look +
# content empty; c01 really is empty -> suitable -> c01.
agents: [h00, h01, h02]
rooms: [kitchen]
places:
  counter: {room: kitchen, open: true, pos: [0, 0]}
  side: {room: kitchen, open: true, pos: [1, 0]}
  table: {room: kitchen, open: true, pos: [3, 0]}
  shelf: {room: kitchen, open: true, pos: [10, 0]}
objects:
  c00: {kind: milk_box, colour: white, content: milk}
  c01: {kind: milk_box, colour: white, content: milk}
  c02: {kind: milk_box, colour: white, content: milk}
  c03: {kind: milk_box, colour: brown, content: milk}
initial:
  in: {h00: kitchen}
  at: {c00: table, c01: counter, c02: shelf, c03: side}
events:
  - "enter(h02, kitchen)"
  - "enter(h01, kitchen)"
  - "set(h01, c01, content, empty)"
  - "exit(h01, kitchen)"
  - "reach(h02, c01)"
queries:
  - query: "believes(h02, val(c01, content, V))"
    expect: [{V: empty}]
  - query: "believes(h02, val(c01, content, V)) @ 2"
    expect: [{V: milk}]
  - query: "false_belief(h02, c01)"
    expect: no
  - query: "believes(h00, believes(h02, val(c01, content, V)))"
    expect: [{V: empty}]
  - query: "should_give(h02, O)"
    expect: [{O: c01}]
  - query: "should_give(h02, O) @ 2"
    expect: []
  - query: "val(c01, content, V)"
    expect: [{V: empty}]
