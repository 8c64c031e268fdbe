name: a third look-alike added, none removed
description: >
  Control for retract_lookalike.yaml: Anne hides nothing; she only puts C3, which she was
  holding, on the table beside C1 and C2. Back, Sally confirms C1 and C2, sees Anne's hands empty
  (her belief that Anne holds C3 is retracted) and, since every look-alike she keeps on the table
  really is there, learns C3 on the table. All her beliefs are true.
# Derivation. t=0: both in the room; look-around: table {c1,c2}, anne's hands {c3} learnt by
# every chain. Step 0 exit(sally). Step 1 put(anne,c3,table): anne alone. Step 2 enter(sally):
# look-around at 3: c1, c2 on the table as believed -> confirm; c3 believed in anne's hands,
# which are empty -> retract. Learning: c3 (just retracted) on the table; no look-alike kept
# there without really being there -> at(c3,table). [anne,sally] observes the same. n = 3.
agents: [sally, anne]
rooms: [room]
places:
  table: {room: room, open: true}
  cupboard: {room: room, open: false}
objects:
  c1: {kind: cup, colour: white}
  c2: {kind: cup, colour: white}
  c3: {kind: cup, colour: white}
initial:
  in: {sally: room, anne: room}
  at: {c1: table, c2: table}
  held: {c3: anne}
events:
  - "exit(sally, room)"
  - "put(anne, c3, table)"
  - "enter(sally, room)"
queries:
  - query: "at(O, table)"
    expect: [{O: c1}, {O: c2}, {O: c3}]
  - query: "believes(sally, at(O, table))"
    expect: [{O: c1}, {O: c2}, {O: c3}]
  - query: "believes(sally, held(c3, A)) @ 2"
    expect: [{A: anne}]
  - query: "false_belief(sally, c3) @ 2"
    expect: yes
  - query: "false_belief(sally, c3)"
    expect: no
  - query: "false_belief(sally, c1)"
    expect: no
  - query: "believes(anne, believes(sally, at(O, table)))"
    expect: [{O: c1}, {O: c2}, {O: c3}]
