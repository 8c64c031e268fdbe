name: public announcement, control (everyone hears it)
description: >
  As announce.yaml, but Sally comes back before the announcement: she and Bob hear it, and each
  knows the other heard it. The speaker's own chain is not updated by what she says, so Sally
  still thinks Anne believes the basket (see notes on docs/semantics.md).
# Derivation as in announce.yaml up to t=6. Step 6 enter(sally): anne, bob witness. Step 7
# announce(anne,...): witnesses anne, bob, sally; listeners bob, sally -> [sally], [bob],
# [sally,bob], [bob,sally], [anne,sally], [anne,bob] at(marble,box). [sally,anne]: last agent is
# the speaker -> unchanged (basket: sally missed the move). n = 8.
agents: [sally, anne, bob]
rooms: [room]
places:
  basket: {room: room, open: false}
  box: {room: room, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room, bob: room}
  held: {marble: sally}
events:
  - "put(sally, marble, basket)"
  - "exit(sally, room)"
  - "exit(bob, room)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "enter(bob, room)"
  - "enter(sally, room)"
  - "announce(anne, at(marble, box))"
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P)) @ 7"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(sally, believes(bob, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(bob, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(sally, believes(anne, at(marble, P)))"   # speaker's chain not updated
    expect: [{P: basket}]
  - query: "at(marble, P)"
    expect: [{P: box}]
