name: a glance from outside at both containers
description: >
  As glance.yaml, but the video link shows Sally both containers at once: the box is empty (her
  belief is retracted), so the marble seen in the basket is learnt there. The observation is
  Sally's own: Anne's model of her is unchanged.
# Derivation. At t=4 [sally] observes box and basket: the marble is believed in the box, nothing
# like it there -> retract; then the marble (no belief now) in the basket, nothing kept there ->
# at(marble,basket) at 4. [anne,sally] observes nothing -> box. n = 5.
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
rules: [glance_both.lp]
queries:
  - query: "believes(sally, at(marble, P)) @ 4"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P)) @ 3"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
