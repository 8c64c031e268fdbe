name: one of two look-alikes removed while the owner is away
description: >
  Sally has seen her cups C1 and C2 on the table; while she is out, Anne hides C1. Sally sees a
  white cup (C2) where she expected C1 and C2: people see appearance, not identity, so the
  look-alike keeps both beliefs and she now falsely believes C1 is on the table. (Written by the
  lead as the re-derivation of the old retract_lookalike_control.yaml after the count-free
  observation rule of docs/semantics.md replaced the counting one; re-checked by hand by the
  scenarios author.) Control: one_of_two_removed_control.yaml (both cups removed).
# Derivation. Step 3 enter(sally), look-around at 4: c1 believed on the table, not there, but a
# white look-alike (c2) is -> keep; c2 there -> confirm. Anne's hands hold c3, believed held by
# anne since the look-around at 0 -> confirm. Nothing is free, nothing learnt. n = 4.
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
    expect: [{O: c1}, {O: c2}]
  - query: "believes(sally, at(c1, P))"
    expect: [{P: table}]
  - query: "believes(sally, at(c1, P)) @ 3"
    expect: [{P: table}]
  - query: "false_belief(sally, c1)"
    expect: yes
  - query: "false_belief(sally, c2)"
    expect: no
  - query: "believes(sally, held(c3, A))"
    expect: [{A: anne}]
  - query: "at(O, table)"
    expect: [{O: c2}]
  - query: "believes(anne, believes(sally, at(O, table)))"
    expect: [{O: c1}, {O: c2}]
