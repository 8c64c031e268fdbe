name: helping after peeking into the reached box (control)
description: >
  As peek_before_reach.yaml, but H02 looks into C01 and sees it is empty: he reaches for it
  knowingly, hand him C01. H00 saw him look but not what he saw (a peek is private): H00 still
  thinks H02 believes C01 full.
# Derivation. Step 4 peek(h02,c01): [h02] val(c01,content,empty) at 5. Step 5 reach: I = c01,
# wanted empty, c01 empty -> c01. [h00,h02] is not the peeker's one-agent chain -> milk. n = 6.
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
  - "peek(h02, c01)"
  - "reach(h02, c01)"
queries:
  - query: "believes(h02, val(c01, content, V))"
    expect: [{V: empty}]
  - query: "believes(h02, val(c01, content, V)) @ 5"
    expect: [{V: empty}]
  - query: "believes(h02, val(c01, content, V)) @ 4"
    expect: [{V: milk}]
  - query: "false_belief(h02, c01)"
    expect: no
  - query: "should_give(h02, O)"
    expect: [{O: c01}]
  - query: "believes(h00, believes(h02, val(c01, content, V)))"
    expect: [{V: milk}]
  - query: "val(c01, content, V)"
    expect: [{V: empty}]
