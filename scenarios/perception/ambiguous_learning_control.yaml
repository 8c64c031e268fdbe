name: unambiguous learning of one new look-alike
description: >
  As ambiguous_learning.yaml, but Anne leaves C1 on the table, adds only C2 there and puts C3 in
  the cupboard. Sally sees C1 where she believes it (confirmed) and C2, about which she
  has no belief; the only look-alike she keeps there really is there, so C2 is learnt.
# Derivation. Step 6 enter(sally): table: c1 there -> confirm; c2 (no belief), no kept
# look-alike that is not really there -> at(c2,table). c3 is in the closed cupboard: unknown. n = 7.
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
  in: {sally: room}
  held: {c1: sally, c2: anne, c3: anne}
events:
  - "put(sally, c1, table)"
  - "exit(sally, room)"
  - "enter(anne, room)"
  - "put(anne, c2, table)"
  - "put(anne, c3, cupboard)"
  - "exit(anne, room)"
  - "enter(sally, room)"
queries:
  - query: "believes(sally, at(O, table))"
    expect: [{O: c1}, {O: c2}]
  - query: "false_belief(sally, c1)"
    expect: no
  - query: "believes(sally, at(c3, P))"
    expect: []
  - query: "false_belief(sally, c3)"
    expect: no
  - query: "believes(sally, in(anne, R))"
    expect: []
  - query: "at(O, table)"
    expect: [{O: c1}, {O: c2}]
  - query: "believes(anne, believes(sally, at(c1, P)))"        # never together
    expect: []
  - query: "believes(sally, at(O, table)) @ 6"
    expect: [{O: c1}]
