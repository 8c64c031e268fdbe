name: contents revealed with the owner present
description: >
  As reveal.yaml, but Sally is back when the narrator shows both containers (two reveals at one
  step): the observed sites are the union, retraction happens at all of them before learning, so
  Sally drops "box" and learns "basket" at once; so does Anne's model of Sally.
# Derivation. Steps 0-2 as in reveal.yaml. Step 3 enter(sally): nothing open. Step 4
# reveal(box), reveal(basket): sally and anne are in the room at t=4, so [sally], [anne],
# [sally,anne], [anne,sally] observe both at t=5. For [sally]: the marble is believed in
# the box, nothing like it there -> retract; then the marble, seen in the basket without a
# believed location -> at(marble,basket). [anne,sally] has the same mid beliefs (box) -> basket too. n = 5.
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
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P)) @ 4"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "false_belief(sally, marble) @ 4"
    expect: yes
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "at(marble, P)"
    expect: [{P: basket}]
