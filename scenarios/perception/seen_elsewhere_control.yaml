name: own object missing from an open tray
description: >
  Anne moves Sally's marble from an open tray into a closed box. Back in the room, Sally sees the
  tray empty: her belief is dropped, and nothing tells her where the marble went. Ignorance, not
  a false belief.
# Derivation. Step 4 enter(sally): the marble is believed on the tray, nothing like it there
# -> retract;
# nothing to learn (the box is closed). n = 5.
agents: [sally, anne]
rooms: [room]
places:
  box: {room: room, open: false}
  tray: {room: room, open: true}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room}
  held: {marble: sally}
events:
  - "put(sally, marble, tray)"
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "enter(sally, room)"
queries:
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P))"
    expect: []
  - query: "believes(sally, at(marble, P)) @ 4"
    expect: [{P: tray}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "false_belief(sally, marble) @ 4"
    expect: yes
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: []
