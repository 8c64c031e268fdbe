name: object moved twice, partial witnessing
description: >
  Carol sees Sally put the marble in the basket and leaves; Sally sees Anne move it to the box
  and leaves; Anne alone moves it on to the drawer. Each agent believes the last move they saw;
  nested chains believe the last move seen by all their agents.
  True-belief control: moved_twice_control.yaml.
# Derivation. t=0: all three in the room; look-around shows Sally's hands -> every chain
# held(marble,sally). Step 0 put (all witness) -> every chain at(marble,basket). Step 1
# exit(carol): all witness. Steps 2-3 take/put box: witnessed by sally and anne -> chains over
# {sally,anne} at(marble,box). Step 4 exit(sally): sally, anne. Steps 5-6 take/put drawer: anne
# only -> [anne] at(marble,drawer). Steps 7-8 re-entries: closed places, empty hands, nothing.
# n = 9.
agents: [sally, anne, carol]
rooms: [room]
places:
  basket: {room: room, open: false}
  box: {room: room, open: false}
  drawer: {room: room, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room, carol: room}
  held: {marble: sally}
events:
  - "put(sally, marble, basket)"
  - "exit(carol, room)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, drawer)"
  - "enter(sally, room)"
  - "enter(carol, room)"
queries:
  - query: "at(marble, P)"
    expect: [{P: drawer}]
  - query: "at(marble, P) @ 4"
    expect: [{P: box}]
  - query: "believes(anne, at(marble, P))"
    expect: [{P: drawer}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "believes(carol, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "false_belief(carol, marble)"
    expect: yes
  - query: "false_belief(anne, marble)"
    expect: no
  - query: "false_belief(carol, marble) @ 2"
    expect: no
  - query: "false_belief(sally, marble) @ 5"      # second take at step 5
    expect: no
  - query: "false_belief(sally, marble) @ 6"
    expect: yes
  - query: "believes(sally, believes(carol, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(carol, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(anne, believes(carol, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(sally, believes(anne, at(marble, P)))"
    expect: [{P: box}]
