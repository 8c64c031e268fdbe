name: an initial belief that differs from reality, corrected by the look-around at 0
description: >
  Sally starts out believing her marble is on the open table; it is really in the closed
  drawer. The look-around at 0 shows the table without a blue marble: her belief is retracted at
  once (ignorance, not a false belief). Watching Anne take it out and put it on the table gives
  her a true belief.
# Derivation. Before observing, [sally] at(marble,table). Look-around at 0: the marble is
# believed on the table, nothing like it there -> retract; nothing to learn. [anne]: no belief (drawer closed).
# Step 0 take(anne,marble) (marble at the drawer, in her room): both -> held(marble,anne). Step 1
# put(anne,marble,table): both -> at(marble,table). n = 2.
agents: [sally, anne]
rooms: [room]
places:
  table: {room: room, open: true}
  drawer: {room: room, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room}
  at: {marble: drawer}
beliefs:
  - {chain: [sally], believe: "at(marble, table)"}
events:
  - "take(anne, marble)"
  - "put(anne, marble, table)"
queries:
  - query: "believes(sally, at(marble, P)) @ 0"
    expect: []
  - query: "false_belief(sally, marble) @ 0"
    expect: no
  - query: "believes(anne, at(marble, P)) @ 0"
    expect: []
  - query: "believes(sally, at(marble, P))"
    expect: [{P: table}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "at(marble, P) @ 0"
    expect: [{P: drawer}]
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: table}]
