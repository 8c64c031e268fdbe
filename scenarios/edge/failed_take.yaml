name: failing preconditions leave the world and beliefs unchanged
description: >
  Sally takes her marble with her when she goes out. Anne then tries to take it from the basket
  and put it in the box: both events fail (the marble is not at a place in her room; she does
  not hold it) and change nothing. Later Sally tries to put the marble on the hall shelf while in
  the room (wrong room), and Anne tries to enter the room she is already in: both fail too.
  Control: failed_take_control.yaml (the marble is left behind, Anne's move succeeds).
# Derivation. t=0: held(marble,sally) for every chain. Step 0 put basket: both witness. Step 1
# take(sally): both -> held(marble,sally). Step 2 exit(sally). Step 3 take(anne,marble): fails
# (held by sally, not at a place). Step 4 put(anne,marble,box): fails (not held by anne). Step 5
# enter(sally,room): succeeds; look-around shows Sally's hands: kept. Step 6
# put(sally,marble,shelf): fails (shelf is in the hall, not in sally's room). Step 7
# put(sally,marble,basket): both witness -> at(marble,basket). Step 8 enter(anne,room): fails
# (already there). n = 9.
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
  - "take(sally, marble)"
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "enter(sally, room)"
  - "put(sally, marble, shelf)"
  - "put(sally, marble, basket)"
  - "enter(anne, room)"
expect_failures:
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "put(sally, marble, shelf)"
  - "enter(anne, room)"
queries:
  - query: "held(marble, A) @ 5"
    expect: [{A: sally}]
  - query: "held(marble, A) @ 7"
    expect: [{A: sally}]
  - query: "at(marble, P) @ 5"
    expect: []
  - query: "believes(anne, held(marble, A)) @ 5"     # failed events change no belief
    expect: [{A: sally}]
  - query: "believes(anne, held(marble, A)) @ 4"
    expect: [{A: sally}]
  - query: "false_belief(sally, marble) @ 7"
    expect: no
  - query: "at(marble, P)"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "believes(anne, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "in(sally, R)"
    expect: [{R: room}]
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
