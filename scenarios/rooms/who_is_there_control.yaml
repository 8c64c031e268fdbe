name: who is still there, marble on an open table (control)
description: >
  As who_is_there.yaml, but the marble starts on an open table: back in the room, Sally sees
  Anne gone and the table empty. Both beliefs are dropped; ignorance, no false belief.
# Derivation. t=0: look-around: table {marble} learned by every chain of sally/anne. Step 0
# exit(sally). Steps 1-2 anne takes the marble and leaves. Step 3 enter(sally): the marble is
# believed on the table, nothing like it there -> retract; anne believed
# in the room, absent -> dropped. n = 4.
agents: [sally, anne]
rooms: [room]
places:
  table: {room: room, open: true}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room}
  at: {marble: table}
events:
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "exit(anne, room)"
  - "enter(sally, room)"
queries:
  - query: "believes(sally, at(marble, P))"
    expect: []
  - query: "believes(sally, at(marble, P)) @ 3"
    expect: [{P: table}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(sally, in(anne, R))"
    expect: []
  - query: "believes(sally, out(anne))"
    expect: no
  - query: "held(marble, A)"
    expect: [{A: anne}]
  - query: "believes(anne, believes(sally, at(marble, P)))"    # anne gone before sally's return
    expect: [{P: table}]
