name: one of two look-alikes replaced while the owner is away
description: >
  Sally sees her cups C1 and C2 on the table. While she is out, Anne hides C1 in the cupboard and
  puts a third identical cup, C3, on the table. Sally sees two white cups, as expected: her
  belief about C1 survives and is false. Control: retract_lookalike_control.yaml (C3 added,
  nothing removed).
# Derivation. t=0: sally and anne in the room; look-around: table {c1,c2}, no beliefs -> both
# learned; anne's hands {c3} -> held(c3,anne). Step 0 exit(sally). Steps 1-3 anne alone. Step 4
# enter(sally): table: c1 not there, look-alikes are -> keep; c2 -> confirm. Anne's hands are observed
# too: c3 believed held by anne, her hands are empty -> retract. Learning: c3 (just retracted)
# on the table, where sally keeps c1, a look-alike not really there -> taken for c1, not
# learnt. n = 5.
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
  - "put(anne, c3, table)"
  - "enter(sally, room)"
queries:
  - query: "at(O, table)"
    expect: [{O: c2}, {O: c3}]
  - query: "believes(sally, at(O, table))"
    expect: [{O: c1}, {O: c2}]
  - query: "false_belief(sally, c1)"
    expect: yes
  - query: "false_belief(sally, c2)"
    expect: no
  - query: "believes(sally, held(c3, A)) @ 4"   # from the look-around at t=0
    expect: [{A: anne}]
  - query: "believes(sally, held(c3, A))"       # her empty hands were seen at t=5
    expect: []
  - query: "false_belief(sally, c3)"
    expect: no
  - query: "believes(anne, believes(sally, at(O, table)))"
    expect: [{O: c1}, {O: c2}]
