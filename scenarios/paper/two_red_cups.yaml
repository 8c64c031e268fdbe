name: two identical red cups, one carried to another room while its owner is away
description: >
  Yuan et al. 2020, Fig. 1 (middle) and Fig. 4. H00 puts her red cup C00 on the table in room 1
  and leaves. H01 comes in and puts an identical red cup C01 on the same table. H02 comes in,
  takes C00 and carries it to room 2. When H00 returns, a red cup is on the table where hers
  should be: she cannot tell look-alikes apart, so she keeps believing C00 is there.
  True-belief control: two_red_cups_control.yaml.
# Derivation. t=0: only h00 is in a room (room1); look-around: her hands -> [h00] held(c00,h00).
# Step 0 put -> [h00] at(c00,table1). Step 1 exit(h00). Step 2 enter(h01,room1): [h01]
# look-around: table1 (open) holds c00, no belief -> learned; h01's hands hold c01 -> learned.
# Step 3 put(h01,c01,table1) -> [h01] at(c01,table1). Step 4 enter(h02,room1): [h02] sees
# table1 with {c00,c01}, no beliefs, nothing kept -> both learnt. Step 5 take(h02,c00):
# h01, h02 witness -> held(c00,h02). Step 6 exit(h02,room1): h01, h02 witness. Step 7
# enter(h02,room2), step 8 put(h02,c00,table2): h02 alone. Step 9 enter(h00,room1): [h00]
# look-around: table1: c00 not there, its look-alike c01 is -> keep; c01 (no belief) is taken for
# the kept c00 -> not learnt. n = 10.
agents: [h00, h01, h02]
rooms: [room1, room2]
places:
  table1: {room: room1, open: true}
  table2: {room: room2, open: true}
objects:
  c00: {kind: cup, colour: red}
  c01: {kind: cup, colour: red}
initial:
  in: {h00: room1}
  held: {c00: h00, c01: h01}
events:
  - "put(h00, c00, table1)"
  - "exit(h00, room1)"
  - "enter(h01, room1)"
  - "put(h01, c01, table1)"
  - "enter(h02, room1)"
  - "take(h02, c00)"
  - "exit(h02, room1)"
  - "enter(h02, room2)"
  - "put(h02, c00, table2)"
  - "enter(h00, room1)"
queries:
  - query: "at(c00, P)"
    expect: [{P: table2}]
  - query: "at(c01, P)"
    expect: [{P: table1}]
  - query: "at(c00, P) @ 5"
    expect: [{P: table1}]
  - query: "held(c00, A) @ 7"
    expect: [{A: h02}]
  - query: "believes(h00, at(c00, P))"
    expect: [{P: table1}]
  - query: "believes(h00, at(c00, P)) @ 1"
    expect: [{P: table1}]
  - query: "false_belief(h00, c00)"
    expect: yes
  - query: "believes(h00, at(c01, P))"          # she took C01 for her own cup
    expect: []
  - query: "believes(h02, at(c00, P))"
    expect: [{P: table2}]
  - query: "false_belief(h02, c00)"
    expect: no
  - query: "believes(h01, held(c00, A))"         # saw H02 carry it out, not where it went
    expect: [{A: h02}]
  - query: "false_belief(h01, c00)"
    expect: yes
  - query: "believes(h01, at(c01, P))"
    expect: [{P: table1}]
  - query: "believes(h00, in(h01, R))"
    expect: [{R: room1}]
  - query: "believes(h02, believes(h00, at(c00, P)))"   # never together: no nested belief
    expect: []
