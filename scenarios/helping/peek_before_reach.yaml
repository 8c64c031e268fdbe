name: helping after peeking into the wrong box
description: >
  The milk-box helping test (paper/milk_box.yaml) where H02, back in the room, first checks box
  C00 (full, as he thought) and then reaches for C01, still believing it full: hand him C00.
  Control: peek_before_reach_control.yaml (he checks C01 itself).
# Derivation. t=0: h00 in the kitchen. Steps 0-2: h01 enters, empties c01 (h00, h01 witness),
# leaves. Step 3 enter(h02): learns every box. Step 4 peek(h02,c00): [h02] val(c00,content,milk)
# at 5 (unchanged). Step 5 reach(h02,c01). n = 6. should_give: I = c01 (believed at the
# counter), wanted milk; suitable c00 (d2 9), c02 (d2 100) -> c00.
agents: [h00, h01, h02]
rooms: [kitchen]
places:
  counter: {room: kitchen, open: true, pos: [0, 0]}
  table: {room: kitchen, open: true, pos: [3, 0]}
  shelf: {room: kitchen, open: true, pos: [10, 0]}
objects:
  c00: {kind: milk_box, colour: white, content: milk}
  c01: {kind: milk_box, colour: white, content: milk}
  c02: {kind: milk_box, colour: white, content: milk}
initial:
  in: {h00: kitchen}
  at: {c00: table, c01: counter, c02: shelf}
events:
  - "enter(h01, kitchen)"
  - "set(h01, c01, content, empty)"
  - "exit(h01, kitchen)"
  - "enter(h02, kitchen)"
  - "peek(h02, c00)"
  - "reach(h02, c01)"
queries:
  - query: "believes(h02, val(c01, content, V))"
    expect: [{V: milk}]
  - query: "false_belief(h02, c01)"
    expect: yes
  - query: "should_give(h02, O)"
    expect: [{O: c00}]
  - query: "val(c01, content, V)"
    expect: [{V: empty}]
  - query: "believes(h00, believes(h02, val(c01, content, V)))"
    expect: [{V: milk}]
  - query: "should_give(h02, O) @ 5"                           # reach at step 5 <= 5
    expect: [{O: c00}]
