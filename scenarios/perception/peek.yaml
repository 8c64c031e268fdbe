name: peeking into the wrong container
description: >
  Sally-Anne with closed containers. Back in the room, Sally peeks into the basket and sees a
  marble there; but she still believes hers is in the box, which she has not looked into, so the
  marble in the basket is not taken for hers. Control: peek_control.yaml (she looks into the box
  first).
# Derivation. t=0: held(marble,sally). Step 0 put box. Step 1 exit(sally). Steps 2-3 anne alone:
# marble to the basket. Step 4 enter(sally): nothing open. Step 5 peek(sally,basket): [sally]
# observes the basket at t=6 as if open: the marble there has a believed location (the box)
# -> not learnt. n = 6.
agents: [sally, anne]
rooms: [room]
places:
  box: {room: room, open: false}
  basket: {room: room, open: false}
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
  - "peek(sally, basket)"
queries:
  - query: "at(marble, P)"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(anne, at(marble, P))"
    expect: [{P: basket}]
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P)) @ 5"
    expect: [{P: box}]
  - query: "at(marble, P) @ 2"
    expect: [{P: box}]
