name: an agent carries the object out, followed by the owner
description: >
  As carry_out.yaml, but Sally follows Anne into room 2. On entering she sees the marble in
  Anne's hands (her belief is kept) and then sees it put in the drawer: no false belief.
# Derivation. Steps 0-1 as in carry_out.yaml. Step 2 exit(sally,room1). Step 3 enter(anne,room2).
# Step 4 enter(sally,room2): sally, anne witness; look-around for chains of {sally,anne}: anne's
# hands hold the marble, as believed -> confirm. Step 5 put(anne,marble,drawer): both witness ->
# every chain of them at(marble,drawer). n = 6.
agents: [sally, anne]
rooms: [room1, room2]
places:
  table: {room: room1, open: true}
  drawer: {room: room2, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room1, anne: room1}
  at: {marble: table}
events:
  - "take(anne, marble)"
  - "exit(anne, room1)"
  - "exit(sally, room1)"
  - "enter(anne, room2)"
  - "enter(sally, room2)"
  - "put(anne, marble, drawer)"
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: drawer}]
  - query: "believes(sally, held(marble, A)) @ 5"
    expect: [{A: anne}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(sally, believes(anne, at(marble, P)))"
    expect: [{P: drawer}]
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: drawer}]
  - query: "believes(sally, in(anne, R))"
    expect: [{R: room2}]
  - query: "at(marble, P)"
    expect: [{P: drawer}]
