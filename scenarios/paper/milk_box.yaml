name: milk box emptied while the recipient is away (helping test)
description: >
  Yuan et al. 2020, Fig. 1 (right) and Fig. 6 (top). H01 comes in and empties milk box C01 in
  front of H00, then leaves. H02, who did not see it, comes in and reaches for C01 believing it
  full. H00 should hand H02 another full box of the same look: the closest one to C01's place,
  C00 on the table (C02 on the far shelf is also full but further away; C03 on the side is close
  and full but chocolate milk, a different look). True-belief control: milk_box_control.yaml.
# Derivation. t=0: [h00] look-around learns every box (all on open places). Every chain believes
# every initial val fact: content milk for all boxes. Step 0 enter(h01): [h01] learns all boxes.
# Step 1 set(h01,c01,content,empty): h00, h01 witness. Step 2 exit(h01). Step 3 enter(h02):
# [h02] learns all boxes (no prior location belief, one box per place); its val belief about
# c01 is still the initial one (milk). Step 4 reach(h02,c01). n = 5.
# should_give(h02,O) at 5 (and at 4: reach at step 4 <= 4): X = c01; h02 believes c01 at its
# real site (counter) -> I = c01. Wanted: white milk_box + content milk. Suitable (look-alike,
# at a place, real content milk): c00 (table), c02 (shelf); not c01 (empty), not c03 (brown).
# c01 is not suitable -> closest to counter (0,0): c00 at (3,0) d2 = 9, c02 at (10,0) d2 = 100.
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
  - "enter(h01, kitchen)"
  - "set(h01, c01, content, empty)"
  - "exit(h01, kitchen)"
  - "enter(h02, kitchen)"
  - "reach(h02, c01)"
queries:
  - query: "val(c01, content, V)"
    expect: [{V: empty}]
  - query: "val(c01, content, V) @ 1"
    expect: [{V: milk}]
  - query: "believes(h02, val(c01, content, V))"
    expect: [{V: milk}]
  - query: "believes(h02, at(c01, P))"
    expect: [{P: counter}]
  - query: "false_belief(h02, c01)"
    expect: yes
  - query: "false_belief(h00, c01)"
    expect: no
  - query: "believes(h00, val(c01, content, V))"
    expect: [{V: empty}]
  - query: "believes(h00, believes(h02, val(c01, content, V)))"
    expect: [{V: milk}]
  - query: "should_give(h02, O)"
    expect: [{O: c00}]
  - query: "should_give(h02, O) @ 4"
    expect: [{O: c00}]
  - query: "should_give(h02, O) @ 3"       # no reach yet
    expect: []
  - query: "should_give(h00, O)"           # h00 never reaches
    expect: []
