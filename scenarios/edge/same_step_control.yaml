name: the same take and put at two steps
description: >
  As same_step.yaml with the put one step later: both succeed.
# Derivation. Step 1 take, step 2 put box: both witness -> at(marble,box). n = 3.
agents: [sally, anne]
rooms: [room]
places:
  basket: {room: room, open: false}
  box: {room: room, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room}
  held: {marble: sally}
events:
  - {t: 0, event: "put(sally, marble, basket)"}
  - {t: 1, event: "take(anne, marble)"}
  - {t: 2, event: "put(anne, marble, box)"}
expect_failures: []
queries:
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(sally, held(marble, A)) @ 2"
    expect: [{A: anne}]
