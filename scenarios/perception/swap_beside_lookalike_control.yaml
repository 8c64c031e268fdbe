name: swap with the different-looking cup beside a cup of a third colour
description: >
  As swap_beside_lookalike.yaml, but the cup beside A is green. Back, Bob sees no red cup on the
  left and no blue one on the right: both beliefs retracted, and both cups learnt where they
  really are. No false belief.
# Derivation. t=0: left {a (red), c (green)}, right {b (blue)} learnt. Step 0 exit(bob). Step 1
# swap(alice,cup_a,cup_b): left {c,b}, right {a}. Step 2 enter(bob), look-around at 3: a
# believed left, nothing red there -> retract; c -> confirm; b believed right, nothing blue
# there -> retract. Learning: b (free) on the left, no kept blue look-alike there -> learnt; a
# (free) on the right, nothing kept there -> learnt. [alice,bob] observes the same. n = 3.
agents: [bob, alice]
rooms: [room]
places:
  left_tray: {room: room, open: true}
  right_tray: {room: room, open: true}
objects:
  cup_a: {kind: cup, colour: red}
  cup_b: {kind: cup, colour: blue}
  cup_c: {kind: cup, colour: green}
initial:
  in: {bob: room, alice: room}
  at: {cup_a: left_tray, cup_c: left_tray, cup_b: right_tray}
events:
  - "exit(bob, room)"
  - "swap(alice, cup_a, cup_b)"
  - "enter(bob, room)"
queries:
  - query: "believes(bob, at(O, left_tray))"
    expect: [{O: cup_b}, {O: cup_c}]
  - query: "believes(bob, at(O, right_tray))"
    expect: [{O: cup_a}]
  - query: "false_belief(bob, cup_a)"
    expect: no
  - query: "false_belief(bob, cup_b)"
    expect: no
  - query: "believes(bob, at(cup_a, P)) @ 2"
    expect: [{P: left_tray}]
  - query: "at(cup_a, P)"
    expect: [{P: right_tray}]
  - query: "believes(alice, believes(bob, at(cup_a, P)))"
    expect: [{P: right_tray}]
