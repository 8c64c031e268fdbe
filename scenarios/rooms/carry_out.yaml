name: an agent carries the object out to another room
description: >
  Anne takes the marble from the open table and carries it into the other room, where she puts
  it in a closed drawer. Anne knows where it is (she did it). Sally saw her take it and leave,
  so she believes Anne still holds it: a false belief, though not the "it is still on the table"
  one. Control: carry_out_control.yaml (Sally follows Anne).
# Derivation. t=0: both in room1; look-around: table {marble} -> every chain at(marble,table).
# Step 0 take: both -> held(marble,anne). Step 1 exit(anne,room1): both (room left) ->
# out(anne). Step 2 enter(anne,room2): anne alone. Step 3 put(anne,marble,drawer): anne alone.
# n = 4.
agents: [sally, anne]
rooms: [room1, room2]
places:
  table: {room: room1, open: true}
  drawer: {room: room2, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room1, anne: room1}
  at: {marble: table}
events:
  - "take(anne, marble)"
  - "exit(anne, room1)"
  - "enter(anne, room2)"
  - "put(anne, marble, drawer)"
queries:
  - query: "at(marble, P)"
    expect: [{P: drawer}]
  - query: "held(marble, A) @ 3"
    expect: [{A: anne}]
  - query: "believes(anne, at(marble, P))"
    expect: [{P: drawer}]
  - query: "false_belief(anne, marble)"
    expect: no
  - query: "believes(sally, held(marble, A))"
    expect: [{A: anne}]
  - query: "believes(sally, at(marble, P))"
    expect: []
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "false_belief(sally, marble) @ 3"      # while Anne still holds it
    expect: no
  - query: "believes(sally, believes(anne, held(marble, A)))"
    expect: [{A: anne}]
  - query: "believes(anne, believes(sally, held(marble, A)))"
    expect: [{A: anne}]
  - query: "believes(sally, in(anne, R))"
    expect: []
  - query: "in(anne, R)"
    expect: [{R: room2}]
  - query: "believes(sally, out(anne))"
    expect: yes
