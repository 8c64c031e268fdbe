name: an initial belief that differs from reality, not corrected by looking
description: >
  Sally starts out believing her marble is in the closed drawer; it is really on the open
  table. Initial beliefs are applied first, then the look-around at 0 as an ordinary
  observation: she sees a marble on the table, but hers is (she thinks) in the drawer, so it is
  not re-located (learning only places objects without a believed location). Anne has no such
  initial belief and sees it. Watching Anne take it corrects Sally.
  Control: initial_belief_control.yaml.
# Derivation. Before observing, [sally] at(marble,drawer) (beliefs:). Look-around at 0 for every
# chain of {sally,anne} (both in the room): the table. [sally]: the marble seen there has a
# believed location (drawer) -> not learnt; the drawer is closed, not observed ->
# at(marble,drawer) at 0. [anne], [anne,sally], [sally,anne]: no belief about it -> learnt at
# the table. Step 0 take(anne,marble): both -> held(marble,anne).
# Step 1 put(anne,marble,table): both -> at(marble,table). n = 2.
agents: [sally, anne]
rooms: [room]
places:
  table: {room: room, open: true}
  drawer: {room: room, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room}
  at: {marble: table}
beliefs:
  - {chain: [sally], believe: "at(marble, drawer)"}
events:
  - "take(anne, marble)"
  - "put(anne, marble, table)"
queries:
  - query: "believes(sally, at(marble, P)) @ 0"
    expect: [{P: drawer}]
  - query: "false_belief(sally, marble) @ 0"
    expect: yes
  - query: "believes(anne, at(marble, P)) @ 0"
    expect: [{P: table}]
  - query: "believes(anne, believes(sally, at(marble, P))) @ 0"
    expect: [{P: table}]
  - query: "believes(sally, held(marble, A)) @ 1"
    expect: [{A: anne}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: table}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "at(marble, P)"
    expect: [{P: table}]
  - query: "at(marble, P) @ 1"                                 # held by anne
    expect: []
