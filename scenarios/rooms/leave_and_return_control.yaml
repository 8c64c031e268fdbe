name: leaving and coming back twice, marble moved back
description: >
  As leave_and_return.yaml, but Anne's second move puts the marble back in the box. Sally saw
  neither move, yet by inertia her belief is true again: no false belief at the end (a false
  belief is a mismatch with reality, not a missed event).
# Derivation as in leave_and_return.yaml; at step 7 the marble goes back to the box, so at t=9
# [sally] at(marble,box) holds in reality. n = 9.
agents: [sally, anne]
rooms: [room]
places:
  box: {room: room, open: false}
  basket: {room: room, open: false}
  drawer: {room: room, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room}
  held: {marble: sally}
events:
  - "put(sally, marble, box)"
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, basket)"
  - "enter(sally, room)"
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "enter(sally, room)"
queries:
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "false_belief(sally, marble) @ 5"
    expect: yes
  - query: "false_belief(sally, marble) @ 7"     # held by Anne at t=7
    expect: yes
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
