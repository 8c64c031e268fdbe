name: peeking into both containers, in the right order
description: >
  As peek.yaml, but Sally first peeks into the box (empty: her belief is dropped), then into the
  basket (a marble, and hers has no believed place any more: learned). Anne saw her look, but a
  peek is private to the peeker: Anne still thinks Sally believes the box.
# Derivation. Step 5 peek(sally,box): at t=6 the marble is believed in the box, nothing like
# it there -> retract; nothing to learn. Step 6 peek(sally,basket): at t=7 the marble, without a
# believed location, nothing kept there -> at(marble,basket). [anne,sally] never observes through a peek -> box. n = 7.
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
  - "peek(sally, box)"
  - "peek(sally, basket)"
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(sally, at(marble, P)) @ 6"
    expect: []
  - query: "false_belief(sally, marble) @ 6"
    expect: no
  - query: "believes(sally, at(marble, P)) @ 5"
    expect: [{P: box}]
  - query: "believes(anne, believes(sally, at(marble, P)))"   # peek is private
    expect: [{P: box}]
  - query: "at(marble, P)"
    expect: [{P: basket}]
