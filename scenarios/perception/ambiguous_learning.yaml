name: ambiguous learning among look-alikes
description: >
  Sally leaves her white cup C1 on an open table. While she is out, Anne hides C1 in the
  cupboard and puts two identical cups, C2 and C3, on the table. Sally sees white cups where she
  expected hers: her belief is kept, and since she keeps a look-alike there that is not really
  there, she takes the cups she sees for it and learns nothing about C2 or C3. Control: ambiguous_learning_control.yaml.
# Derivation. t=0: sally alone in the room; look-around: her hands -> held(c1,sally). Step 0 put
# c1 on the table. Step 1 exit(sally). Step 2 enter(anne): [anne] learns c1 at the table and
# c2, c3 in her hands (no prior beliefs, nothing kept). Steps 3-6 anne alone. Step 7
# enter(sally): table: c1 believed there, not there, look-alikes c2, c3 are -> keep. Learning:
# c2, c3 have no believed location, but sally keeps the look-alike c1 at the table and it is not
# really there -> both taken for c1, none learnt. Anne's hands are empty. [anne,sally] had no
# belief at all (never together before) -> nothing kept -> c2, c3 learnt. n = 8.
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
  - "take(anne, c1)"
  - "put(anne, c1, cupboard)"
  - "put(anne, c2, table)"
  - "put(anne, c3, table)"
  - "enter(sally, room)"
queries:
  - query: "at(O, table)"
    expect: [{O: c2}, {O: c3}]
  - query: "believes(sally, at(O, table))"
    expect: [{O: c1}]
  - query: "believes(sally, at(c1, P))"
    expect: [{P: table}]
  - query: "false_belief(sally, c1)"
    expect: yes
  - query: "believes(sally, at(c2, P))"
    expect: []
  - query: "believes(sally, at(c3, P))"
    expect: []
  - query: "false_belief(sally, c2)"
    expect: no
  - query: "believes(anne, at(c1, P))"
    expect: [{P: cupboard}]
  - query: "believes(anne, held(O, anne)) @ 3"
    expect: [{O: c2}, {O: c3}]
  - query: "believes(anne, believes(sally, at(O, table)))"     # [anne,sally] had no prior belief: both learned
    expect: [{O: c2}, {O: c3}]
