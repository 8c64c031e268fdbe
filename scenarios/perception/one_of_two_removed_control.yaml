name: both look-alikes removed while the owner is away
description: >
  As one_of_two_removed.yaml, but Anne hides both C1 and C2. Sally sees no white cup on the
  table: both beliefs are retracted. Ignorance, not a false belief.
# Derivation. t=0: table {c1,c2}, anne's hands {c3} learnt by every chain of sally/anne. Step 0
# exit(sally). Steps 1-4 anne alone: c1, c2 into the cupboard. Step 5 enter(sally): look-around
# at 6: c1, c2 believed on the table, nothing white there -> retract both; c3 in anne's hands as
# believed -> confirm. Nothing without a belief is seen. [anne,sally] observes the same (sally
# entered, both present). n = 6.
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
  - "take(anne, c2)"
  - "put(anne, c2, cupboard)"
  - "enter(sally, room)"
queries:
  - query: "at(O, cupboard)"
    expect: [{O: c1}, {O: c2}]
  - query: "believes(sally, at(O, table))"
    expect: []
  - query: "believes(sally, at(O, table)) @ 5"
    expect: [{O: c1}, {O: c2}]
  - query: "false_belief(sally, c1)"
    expect: no
  - query: "false_belief(sally, c1) @ 5"
    expect: yes
  - query: "false_belief(sally, c2)"
    expect: no
  - query: "believes(sally, held(c3, A))"
    expect: [{A: anne}]
  - query: "believes(anne, believes(sally, at(O, table)))"
    expect: []
