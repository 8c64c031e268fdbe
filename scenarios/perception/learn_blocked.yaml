name: learning blocked at one site, not at another
description: >
  Sally's white cup C1 is on the table. While she is out, Anne hides C1 and puts two new
  identical cups out: C2 on the table, C3 on the shelf. Back, Sally takes C2 for her C1 (a
  look-alike where hers should be: kept, and C2 is not learnt), but C3 on the shelf, where she
  keeps nothing, is learnt. Control: learn_blocked_control.yaml (C1 stays on the table).
# Derivation. t=0: sally alone in the room; look-around: table {c1} -> at(c1,table). Step 0
# exit(sally). Step 1 enter(anne): [anne] learns c1 on the table, c2, c3 in her hands. Steps
# 2-5 anne alone: c1 to the cupboard, c2 on the table, c3 on the shelf. Step 6 enter(sally):
# look-around at 7: c1 believed on the table, not there, look-alike c2 is -> keep. Learning: c2
# (no belief) on the table, where the kept c1 is not really there -> taken for c1, not learnt;
# c3 (no belief) on the shelf, nothing kept there -> at(c3,shelf). [anne,sally] (anne in the
# room, sally entered) had no belief at all -> c2 and c3 learnt. n = 7.
agents: [sally, anne]
rooms: [room]
places:
  table: {room: room, open: true}
  shelf: {room: room, open: true}
  cupboard: {room: room, open: false}
objects:
  c1: {kind: cup, colour: white}
  c2: {kind: cup, colour: white}
  c3: {kind: cup, colour: white}
initial:
  in: {sally: room}
  at: {c1: table}
  held: {c2: anne, c3: anne}
events:
  - "exit(sally, room)"
  - "enter(anne, room)"
  - "take(anne, c1)"
  - "put(anne, c1, cupboard)"
  - "put(anne, c2, table)"
  - "put(anne, c3, shelf)"
  - "enter(sally, room)"
queries:
  - query: "at(c1, P)"
    expect: [{P: cupboard}]
  - query: "believes(sally, at(c1, P))"
    expect: [{P: table}]
  - query: "believes(sally, at(c1, P)) @ 6"
    expect: [{P: table}]
  - query: "false_belief(sally, c1)"
    expect: yes
  - query: "believes(sally, at(c2, P))"
    expect: []
  - query: "believes(sally, at(c3, P))"
    expect: [{P: shelf}]
  - query: "believes(sally, at(O, shelf))"
    expect: [{O: c3}]
  - query: "believes(anne, believes(sally, at(O, table)))"
    expect: [{O: c2}]
