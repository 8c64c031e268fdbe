name: one of two look-alikes removed while the owner is away
description: >
  As retract_lookalike.yaml, but Anne only hides C1. Sally sees one white cup where she expected
  two: she retracts the belief about the cup that really left (the ambiguity of which one left
  is resolved in favour of reality) and keeps C2. No false belief.
# Derivation. Step 3 enter(sally): table, class white cup: B = {c1,c2}, S = {c2}: |S| < |B| ->
# retract the objects of B not in S = {c1}. kept = {c2}, new = 0. Anne's hands still hold c3,
# which sally believes already (kept). n = 4.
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
  - "take(anne, c1)"
  - "put(anne, c1, cupboard)"
  - "enter(sally, room)"
queries:
  - query: "believes(sally, at(O, table))"
    expect: [{O: c2}]
  - query: "believes(sally, at(c1, P))"
    expect: []
  - query: "believes(sally, at(c1, P)) @ 3"
    expect: [{P: table}]
  - query: "false_belief(sally, c1)"
    expect: no
  - query: "false_belief(sally, c2)"
    expect: no
  - query: "believes(sally, held(c3, A))"
    expect: [{A: anne}]
  - query: "at(O, table)"
    expect: [{O: c2}]
  - query: "believes(anne, believes(sally, at(O, table)))"
    expect: [{O: c2}]
