name: leaving and coming back twice
description: >
  Sally leaves twice. During her first absence Anne moves the marble from the box to the
  basket; during the second, from the basket to the drawer. Sally, back each time, sees nothing
  (closed containers) and believes the box throughout. Control: leave_and_return_control.yaml
  (the second move happens to bring the marble back to the box).
# Derivation. t=0: held(marble,sally). Step 0 put box: both. Step 1 exit(sally). Steps 2-3 anne:
# basket. Step 4 enter(sally): nothing open. Step 5 exit(sally). Steps 6-7 anne: drawer. Step 8
# enter(sally). [sally] and [anne,sally]: box throughout. n = 9.
agents: [sally, anne]
rooms: [room]
places:
  box: {room: room, open: false}
  basket: {room: room, open: false}
  drawer: {room: room, open: false}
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
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, drawer)"
  - "enter(sally, room)"
queries:
  - query: "at(marble, P)"
    expect: [{P: drawer}]
  - query: "at(marble, P) @ 5"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "false_belief(sally, marble) @ 5"
    expect: yes
  - query: "false_belief(sally, marble) @ 1"
    expect: no
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(sally, in(anne, R))"
    expect: [{R: room}]
  - query: "believes(anne, in(sally, R)) @ 7"
    expect: []
