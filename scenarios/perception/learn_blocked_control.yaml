name: learning at two sites when nothing is kept in error
description: >
  As learn_blocked.yaml, but Anne leaves C1 on the table: Sally confirms it, and learns both new
  cups, C2 on the table (the only look-alike she keeps there really is there) and C3 on the
  shelf.
# Derivation. Steps 0-1 as in learn_blocked.yaml. Steps 2-3 anne: c2 on the table, c3 on the
# shelf. Step 4 enter(sally): look-around at 5: c1 on the table as believed -> confirm. Learning:
# c2 on the table, no kept look-alike there that is not really there -> learnt; c3 on the shelf
# -> learnt. [anne,sally]: no prior beliefs -> c1, c2 on the table, c3 on the shelf. n = 5.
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
  - "put(anne, c2, table)"
  - "put(anne, c3, shelf)"
  - "enter(sally, room)"
queries:
  - query: "at(O, table)"
    expect: [{O: c1}, {O: c2}]
  - query: "believes(sally, at(O, table))"
    expect: [{O: c1}, {O: c2}]
  - query: "believes(sally, at(c2, P)) @ 4"
    expect: []
  - query: "believes(sally, at(c3, P))"
    expect: [{P: shelf}]
  - query: "false_belief(sally, c1)"
    expect: no
  - query: "false_belief(sally, c2)"
    expect: no
  - query: "believes(anne, believes(sally, at(O, table)))"
    expect: [{O: c1}, {O: c2}]
