name: a later tell overrides what was seen
description: >
  Sally watches Anne move the marble from the basket to the box. At the next step Carol, who is
  elsewhere and did not see the move, phones Sally that the marble is in the basket. The tell
  comes after the observation, so it replaces it: Sally now holds a false belief.
  Control: tell_vs_seen_control.yaml (the tell arrives at the same step as the move).
# Derivation. t=0: sally, anne in the room; every chain of them held(marble,sally); carol in
# no room. Step 0 put basket. Steps 1-2 take/put box: sally witnesses -> at(marble,box) at t=3.
# Step 3 tell(carol,sally,at(marble,basket)): carol, sally witness; sally listens ->
# at(marble,basket) at t=4. n = 4.
agents: [sally, anne, carol]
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
  - "tell(carol, sally, at(marble, basket))"
queries:
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P)) @ 3"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(carol, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
