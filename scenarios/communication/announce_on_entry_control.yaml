name: an announcement made after the owner walked in
description: >
  As announce_on_entry.yaml, but Anne announces one step after Sally's return: Sally hears it.
# Derivation. Step 3 enter(sally). Step 4 announce: witnesses anne, sally; listener sally ->
# [sally], [anne,sally] at(marble,box). n = 5.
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
  - {t: 0, event: "put(sally, marble, basket)"}
  - {t: 1, event: "exit(sally, room)"}
  - {t: 2, event: "move(anne, marble, box)"}
  - {t: 3, event: "enter(sally, room)"}
  - {t: 4, event: "announce(anne, at(marble, box))"}
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P)) @ 4"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "at(marble, P)"
    expect: [{P: box}]
