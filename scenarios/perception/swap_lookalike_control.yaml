name: swapping two cups that look different
description: >
  As swap_lookalike.yaml with a red and a blue cup. Back in the room, Bob sees that the left tray
  holds no red cup and the right tray no blue one (both beliefs retracted), then learns each cup
  where it really is.
# Derivation. Step 2 enter(bob): retraction first: left: cup_a believed, nothing red there
# -> retract; right: cup_b believed, nothing blue there -> retract. Learning: cup_b on the left
# and cup_a on the right, without believed locations and with no kept look-alike there ->
# learnt.
# Same for [alice,bob] and [bob,alice] (bob entered, both present). n = 3.
agents: [bob, alice]
rooms: [room]
places:
  left_tray: {room: room, open: true}
  right_tray: {room: room, open: true}
objects:
  cup_a: {kind: cup, colour: red}
  cup_b: {kind: cup, colour: blue}
initial:
  in: {bob: room, alice: room}
  at: {cup_a: left_tray, cup_b: right_tray}
events:
  - "exit(bob, room)"
  - "swap(alice, cup_a, cup_b)"
  - "enter(bob, room)"
queries:
  - query: "believes(bob, at(cup_a, P))"
    expect: [{P: right_tray}]
  - query: "believes(bob, at(cup_b, P))"
    expect: [{P: left_tray}]
  - query: "believes(bob, at(cup_a, P)) @ 2"
    expect: [{P: left_tray}]
  - query: "false_belief(bob, cup_a)"
    expect: no
  - query: "false_belief(bob, cup_b)"
    expect: no
  - query: "believes(alice, believes(bob, at(cup_a, P)))"
    expect: [{P: right_tray}]
  - query: "at(cup_a, P)"
    expect: [{P: right_tray}]
