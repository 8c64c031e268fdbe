name: private telling, control (the owner is told)
description: >
  As tell_private.yaml, but Anne phones Sally: Sally's belief is true, Anne knows it, and Bob,
  who did not hear the call, still thinks Sally believes the basket (and himself believes it:
  a first-order false belief now sits with Bob).
# Derivation as in tell_private.yaml up to t=7. Step 7 tell(anne,sally,at(marble,box)): anne,
# sally witness; sally listens -> [sally], [anne,sally] at(marble,box). n = 8.
agents: [sally, anne, bob]
rooms: [room, hall]
places:
  basket: {room: room, open: false}
  box: {room: room, open: false}
  bench: {room: hall, open: true}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room, bob: room}
  held: {marble: sally}
events:
  - "put(sally, marble, basket)"
  - "exit(sally, room)"
  - "exit(bob, room)"
  - "enter(sally, hall)"
  - "enter(bob, hall)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "tell(anne, sally, at(marble, box))"
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "false_belief(sally, marble) @ 7"
    expect: yes
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(bob, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(bob, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(bob, marble)"
    expect: yes
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "in(sally, R)"
    expect: [{R: hall}]
