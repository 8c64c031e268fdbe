name: object moved twice, everyone watching
description: >
  Same moves as moved_twice.yaml, but Sally and Carol leave only after both moves: every chain
  believes the marble is in the drawer.
# Derivation: steps 0-4 witnessed by all three -> every chain at(marble,drawer) from t=5; the
# exits and re-entries (closed places, empty hands) change no object belief. n = 9.
agents: [sally, anne, carol]
rooms: [room]
places:
  basket: {room: room, open: false}
  box: {room: room, open: false}
  drawer: {room: room, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room, carol: room}
  held: {marble: sally}
events:
  - "put(sally, marble, basket)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "take(anne, marble)"
  - "put(anne, marble, drawer)"
  - "exit(sally, room)"
  - "exit(carol, room)"
  - "enter(sally, room)"
  - "enter(carol, room)"
queries:
  - query: "at(marble, P)"
    expect: [{P: drawer}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: drawer}]
  - query: "believes(carol, at(marble, P))"
    expect: [{P: drawer}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "false_belief(carol, marble)"
    expect: no
  - query: "believes(carol, at(marble, P)) @ 3"
    expect: [{P: box}]
  - query: "believes(sally, believes(carol, at(marble, P)))"
    expect: [{P: drawer}]
  - query: "believes(carol, believes(sally, believes(anne, at(marble, P))))"
    expect: [{P: drawer}]
