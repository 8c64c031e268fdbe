name: co-present and looking (control)
description: >
  As blind.yaml without the blind facts: Sally sees the move by co-presence.
# Derivation: steps 1-2 witnessed by both -> every chain at(marble,box). n = 3.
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
  - "put(sally, marble, basket)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "believes(sally, held(marble, A)) @ 2"
    expect: [{A: anne}]
