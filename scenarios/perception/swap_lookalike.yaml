name: swapping two look-alike cups
description: >
  Bob's cup A is on the left tray, an identical cup B on the right tray. While Bob is out, Alice
  swaps them. Back in the room Bob sees a red cup on each tray, exactly what he expects: both of
  his beliefs survive, and both are false. Control: swap_lookalike_control.yaml (cups of
  different colours).
# Derivation. t=0: both in the room; look-around: left_tray {cup_a}, right_tray {cup_b}, no
# prior beliefs -> learned by every chain. Step 0 exit(bob). Step 1 swap(alice,cup_a,cup_b):
# alice alone -> [alice] cup_a right, cup_b left. Step 2 enter(bob): [bob] and [alice,bob],
# [bob,alice] observe both trays: left: cup_a not there, its look-alike cup_b is -> keep;
# right: cup_b not there, cup_a is -> keep; both seen cups have believed locations. n = 3.
agents: [bob, alice]
rooms: [room]
places:
  left_tray: {room: room, open: true}
  right_tray: {room: room, open: true}
objects:
  cup_a: {kind: cup, colour: red}
  cup_b: {kind: cup, colour: red}
initial:
  in: {bob: room, alice: room}
  at: {cup_a: left_tray, cup_b: right_tray}
events:
  - "exit(bob, room)"
  - "swap(alice, cup_a, cup_b)"
  - "enter(bob, room)"
queries:
  - query: "at(cup_a, P)"
    expect: [{P: right_tray}]
  - query: "at(cup_a, P) @ 1"
    expect: [{P: left_tray}]
  - query: "believes(bob, at(cup_a, P))"
    expect: [{P: left_tray}]
  - query: "believes(bob, at(cup_b, P))"
    expect: [{P: right_tray}]
  - query: "false_belief(bob, cup_a)"
    expect: yes
  - query: "false_belief(bob, cup_b)"
    expect: yes
  - query: "believes(alice, at(cup_a, P))"
    expect: [{P: right_tray}]
  - query: "believes(alice, believes(bob, at(cup_a, P)))"
    expect: [{P: left_tray}]
  - query: "believes(bob, at(O, left_tray))"
    expect: [{O: cup_a}]
