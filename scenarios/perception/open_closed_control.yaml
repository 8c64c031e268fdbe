name: returning to a room of open trays
description: >
  As open_closed.yaml with open trays. On entering, Sally sees the left tray empty (her belief is
  retracted) and a marble on the right tray; retraction at every observed site happens before
  learning, so the marble, now without a believed location, is learned there.
# Derivation. Step 4 enter(sally): observed sites: left_tray, right_tray, both agents' hands.
# left_tray: marble believed there, nothing like it there -> retract. right_tray: the marble,
# now without a believed location, nothing kept there -> at(marble,right_tray). [anne,sally]: sally entered and both are in
# the room, so the chain observes the same sites -> right_tray too. n = 5.
agents: [sally, anne]
rooms: [room]
places:
  left_tray: {room: room, open: true}
  right_tray: {room: room, open: true}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room}
  held: {marble: sally}
events:
  - "put(sally, marble, left_tray)"
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, right_tray)"
  - "enter(sally, room)"
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: right_tray}]
  - query: "believes(sally, at(marble, P)) @ 4"
    expect: [{P: left_tray}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "false_belief(sally, marble) @ 4"
    expect: yes
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: right_tray}]
  - query: "believes(sally, believes(anne, at(marble, P)))"   # [sally,anne] looks around too
    expect: [{P: right_tray}]
  - query: "at(marble, P)"
    expect: [{P: right_tray}]
