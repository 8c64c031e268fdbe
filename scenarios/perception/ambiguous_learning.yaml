name: ambiguous learning among look-alikes
description: >
  Sally leaves her white cup C1 on an open table. While she is out, Anne hides C1 in the
  cupboard and puts two identical cups, C2 and C3, on the table. Sally sees two white cups where
  she expected one: one of them is "hers" (belief kept), the other is new, but she cannot tell
  which of C2, C3 it is, so she learns neither. Control: ambiguous_learning_control.yaml.
# Derivation. t=0: sally alone in the room; look-around: her hands -> held(c1,sally). Step 0 put
# c1 on the table. Step 1 exit(sally). Step 2 enter(anne): [anne] learns c1 at the table and
# c2, c3 in her hands (B = {}, S = {c2,c3}, new = 2 = |cand|). Steps 3-6 anne alone. Step 7
# enter(sally): table, class white cup: B = {c1}, S = {c2,c3}: |S| >= |B| -> keep c1;
# kept = {c1}, new = 2 - 1 = 1, cand = {c2,c3} (no beliefs) -> |cand| = 2 > 1 -> none learned.
# Anne's hands are empty. n = 8.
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
