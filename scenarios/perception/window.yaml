name: seeing part of a move through a window
description: >
  Sally, outside, sees through the window Anne take the marble (a saw/3 fact), but not
  where she puts it. She believes Anne holds it (false while she is outside). When she comes
  back in, she sees Anne's empty hands: the belief is retracted, leaving ignorance, not a false
  belief. Control: window_control.yaml (she sees the put too).
# Derivation. t=0: both in the room: every chain held(marble,sally). Step 0 put basket: both.
# Step 1 exit(sally,room): both -> out(sally). Step 2 take(anne,marble): anne, and sally by the
# saw fact -> [sally], [anne,sally], [sally,anne] held(marble,anne). Step 3 put box: anne
# alone. Step 4 enter(sally,room): look-around for chains of {sally,anne}: anne's hands: the
# marble believed there, nothing like it -> retract; nothing open. n = 5.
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
  - "put(sally, marble, basket)"
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "enter(sally, room)"
rules: [window_take.lp]
queries:
  - query: "believes(sally, held(marble, A)) @ 4"
    expect: [{A: anne}]
  - query: "false_belief(sally, marble) @ 4"
    expect: yes
  - query: "false_belief(sally, marble) @ 3"     # anne still holds it at t=3
    expect: no
  - query: "believes(sally, held(marble, A))"
    expect: []
  - query: "believes(sally, at(marble, P))"
    expect: []
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(anne, believes(sally, held(marble, A))) @ 4"
    expect: [{A: anne}]
  - query: "at(marble, P)"
    expect: [{P: box}]
