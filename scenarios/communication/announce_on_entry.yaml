name: an announcement made as the owner walks in
description: >
  Anne moves the marble (a move event) while Sally is out, and announces where it is at the very
  step Sally comes back in. Listeners are those in the room at that step's start; Sally is not
  yet there, so she does not hear it and keeps her false belief.
  Control: announce_on_entry_control.yaml (the announcement comes one step later).
# Derivation. t=0: every chain held(marble,sally). Step 0 put basket: both. Step 1
# exit(sally): both -> out(sally). Step 2 move(anne,marble,box): anne alone. Step 3:
# enter(sally,room) and announce(anne,at(marble,box)); witnesses are taken in the state at 3,
# where sally is in no room -> the announcement has no listener. [sally] look-around at 4: closed
# places, empty hands, who is there. n = 4.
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
  - {t: 1, event: "exit(sally, room)"}
  - {t: 2, event: "move(anne, marble, box)"}
  - {t: 3, event: "enter(sally, room)"}
  - {t: 3, event: "announce(anne, at(marble, box))"}
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(sally, in(anne, R))"
    expect: [{R: room}]
  - query: "in(sally, R)"
    expect: [{R: room}]
  - query: "believes(sally, at(marble, P)) @ 3"
    expect: [{P: basket}]
  - query: "at(marble, P) @ 2"                                 # move at step 2
    expect: [{P: basket}]
