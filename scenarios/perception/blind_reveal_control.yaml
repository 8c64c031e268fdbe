name: a reveal the owner sees (saw facts only)
description: >
  As blind_reveal.yaml with saw/3 facts only: Sally witnesses both reveals, the box is empty
  (retract) and the marble is learnt in the basket; so does Anne's model of her.
# Derivation. Step 4: witnesses anne and sally -> [sally], [anne], [sally,anne], [anne,sally]
# observe box and basket at 5 as if open: marble believed in the box, nothing like it there ->
# retract; then seen in the basket without a belief -> learnt. n = 5.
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
  - {t: 0, event: "put(sally, marble, box)"}
  - {t: 1, event: "exit(sally, room)"}
  - {t: 2, event: "move(anne, marble, basket)"}
  - {t: 3, event: "enter(sally, room)"}
  - {t: 4, event: "reveal(box)"}
  - {t: 4, event: "reveal(basket)"}
rules: [saw_reveal_hooks.lp]
queries:
  - query: "at(marble, P)"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P)) @ 4"
    expect: [{P: box}]
