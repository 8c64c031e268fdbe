name: own object seen elsewhere while believed in a closed box
description: >
  Anne moves Sally's marble from a closed box onto an open tray. Back in the room, Sally sees a
  blue marble on the tray, but she believes hers is in the box, which she cannot see into; the
  one on the tray could be another marble, so her belief is kept. (Learning only places objects
  with no believed location: docs/semantics.md, "learn".)
  Control: seen_elsewhere_control.yaml (the reverse move: open tray to closed box).
# Derivation. Step 4 enter(sally): observed: tray (open), hands. the marble on the tray
# has a believed location (the box) -> not learnt; nothing believed on the tray. The box is closed and not observed -> at(marble,box) stays. n = 5.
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
  - "put(sally, marble, box)"
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, tray)"
  - "enter(sally, room)"
queries:
  - query: "at(marble, P)"
    expect: [{P: tray}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(sally, at(O, tray))"
    expect: []
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P)) @ 4"
    expect: [{P: box}]
