name: swap of look-alikes beside a different-looking cup, watched
description: >
  As swap_mixed.yaml, but Bob sees Alice swap A and D before he goes out and comes back: every
  cup is where he believes it.
# Derivation. t=0: left {a,c}, right {d,b} learnt. Step 0 swap(alice,cup_a,cup_d): both witness
# -> every chain a right, d left. Step 1 exit(bob). Step 2 enter(bob): look-around at 3: every
# cup where believed -> confirm. n = 3.
agents: [bob, alice]
rooms: [room]
places:
  left_tray: {room: room, open: true}
  right_tray: {room: room, open: true}
objects:
  cup_a: {kind: cup, colour: red}
  cup_b: {kind: cup, colour: blue}
  cup_c: {kind: cup, colour: red}
  cup_d: {kind: cup, colour: red}
initial:
  in: {bob: room, alice: room}
  at: {cup_a: left_tray, cup_c: left_tray, cup_d: right_tray, cup_b: right_tray}
events:
  - "swap(alice, cup_a, cup_d)"
  - "exit(bob, room)"
  - "enter(bob, room)"
queries:
  - query: "believes(bob, at(O, left_tray))"
    expect: [{O: cup_c}, {O: cup_d}]
  - query: "at(O, left_tray)"
    expect: [{O: cup_c}, {O: cup_d}]
  - query: "false_belief(bob, cup_a)"
    expect: no
  - query: "false_belief(bob, cup_d)"
    expect: no
  - query: "believes(bob, at(cup_a, P)) @ 1"
    expect: [{P: right_tray}]
  - query: "believes(alice, believes(bob, at(cup_a, P)))"
    expect: [{P: right_tray}]
