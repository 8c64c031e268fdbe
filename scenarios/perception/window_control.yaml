name: seeing a whole move through a window
description: >
  As window.yaml, but Sally sees both the take and the put through the window.
# Derivation: step 2 and step 3 witnessed by sally (saw facts) -> [sally] at(marble,box) from
# t=4; [anne,sally] likewise (every agent of the chain witnessed both). Step 4 enter: anne's
# hands are empty and B at her hands is empty -> nothing changes. n = 5.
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
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "enter(sally, room)"
rules: [window_both.lp]
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P)) @ 4"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "at(marble, P)"
    expect: [{P: box}]
