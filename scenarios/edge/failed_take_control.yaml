name: preconditions hold, the move succeeds (control)
description: >
  As failed_take.yaml, but Sally leaves the marble in the basket: Anne's take and put succeed,
  and Sally, back in the room, holds the classic false belief. No failures are expected.
# Derivation. Step 0 put basket: both. Step 1 exit(sally). Steps 2-3 anne alone: box. Step 4
# enter(sally): closed places, empty hands. n = 5.
agents: [sally, anne]
rooms: [room, hall]
places:
  basket: {room: room, open: false}
  box: {room: room, open: false}
  shelf: {room: hall, open: true}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room}
  held: {marble: sally}
events:
  - "put(sally, marble, basket)"
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "enter(sally, room)"
expect_failures: []
queries:
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "believes(anne, held(marble, A)) @ 3"
    expect: [{A: anne}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
