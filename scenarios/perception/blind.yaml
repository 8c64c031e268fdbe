name: co-present but not looking
description: >
  Sally stays in the room but has her back turned while Anne moves the marble (a scenario rule
  file gives blind/3 facts). Co-presence is not enough: she keeps her false belief, and Anne's
  model of her keeps it too, since the move did not reach every agent of [anne, sally].
  Control: blind_control.yaml (no blind facts).
# Derivation. t=0: every chain held(marble,sally). Step 0 put basket: both. Steps 1-2: witnesses
# anne only (sally is blind to both) -> [anne] at(marble,box); chains containing sally unchanged.
# n = 3.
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
rules: [blind_sally.lp]
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(anne, at(marble, P))"
    expect: [{P: box}]
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(sally, believes(anne, at(marble, P)))"
    expect: [{P: basket}]
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P)) @ 1"
    expect: [{P: basket}]
  - query: "believes(anne, held(marble, A)) @ 2"
    expect: [{A: anne}]
