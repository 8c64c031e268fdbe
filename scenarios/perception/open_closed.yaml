name: returning to a room of closed containers
description: >
  While Sally is out, Anne moves the marble from one closed container to another. Entering the
  room shows only open places, so Sally sees nothing and keeps her false belief.
  Control: open_closed_control.yaml (the same move between open trays).
# Derivation. t=0: both in the room; look-around: Sally's hands -> held(marble,sally). Step 0
# put(sally,marble,left_box). Step 1 exit(sally). Steps 2-3 anne alone: marble to right_box.
# Step 4 enter(sally): look-around shows open places only; none -> no change. n = 5.
agents: [sally, anne]
rooms: [room]
places:
  left_box: {room: room, open: false}
  right_box: {room: room, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room}
  held: {marble: sally}
events:
  - "put(sally, marble, left_box)"
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, right_box)"
  - "enter(sally, room)"
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: left_box}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: left_box}]
  - query: "at(marble, P)"
    expect: [{P: right_box}]
  - query: "believes(sally, at(marble, P)) @ 4"
    expect: [{P: left_box}]
  - query: "false_belief(sally, marble) @ 1"
    expect: no
