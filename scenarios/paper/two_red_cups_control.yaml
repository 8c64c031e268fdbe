name: two identical red cups, owner watching
description: >
  As two_red_cups.yaml, but H00 stays while H01 adds the second red cup and H02 takes hers, and
  follows H02 into room 2, where she sees it put down: her beliefs are true.
# Derivation. t=0: [h00] held(c00,h00). Step 0 put -> at(c00,table1). Step 1 enter(h01):
# h00 witnesses only the entry (look-around is h01's). Step 2 put(h01,c01,table1): h00 witnesses
# -> [h00] at(c01,table1). Step 3 exit(h01). Step 4 enter(h02): [h02] learns c00, c01 at table1.
# Step 5 take(h02,c00): h00, h02 witness -> held(c00,h02). Step 6 exit(h02,room1): h00 witnesses.
# Step 7 exit(h00,room1). Step 8 enter(h02,room2). Step 9 enter(h00,room2): h02 is there and
# witnesses; [h00] look-around: hands of h02 hold c00, as believed -> confirm. Step 10
# put(h02,c00,table2): h00, h02 witness -> at(c00,table2). n = 11.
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
  - "enter(h01, room1)"
  - "put(h01, c01, table1)"
  - "exit(h01, room1)"
  - "enter(h02, room1)"
  - "take(h02, c00)"
  - "exit(h02, room1)"
  - "exit(h00, room1)"
  - "enter(h02, room2)"
  - "enter(h00, room2)"
  - "put(h02, c00, table2)"
queries:
  - query: "at(c00, P)"
    expect: [{P: table2}]
  - query: "believes(h00, at(c00, P))"
    expect: [{P: table2}]
  - query: "believes(h00, at(c01, P))"
    expect: [{P: table1}]
  - query: "false_belief(h00, c00)"
    expect: no
  - query: "false_belief(h00, c01)"
    expect: no
  - query: "believes(h00, held(c00, A)) @ 10"
    expect: [{A: h02}]
  - query: "believes(h00, at(c00, P)) @ 10"
    expect: []
  - query: "believes(h00, believes(h02, at(c00, P)))"
    expect: [{P: table2}]
  - query: "believes(h02, believes(h00, at(c00, P)))"
    expect: [{P: table2}]
