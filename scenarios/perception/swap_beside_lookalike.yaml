name: swap with the different-looking cup beside a look-alike
description: >
  Alice swaps red cup A (left, beside red cup C) with blue cup B (right) while Bob is out.
  Back, Bob still sees a red cup on the left (C), which keeps his belief about A:
  he falsely believes A is on the left. Nothing blue is on the right, so his belief about B is
  retracted and B, seen on the left, is learnt there. (Written by the lead as the re-derivation of
  the old swap_mixed_control.yaml under the count-free observation rule; re-checked by hand by
  the scenarios author.) Control: swap_beside_lookalike_control.yaml (the cup beside A is green).
# Derivation. t=0: left {a,c}, right {b} learnt. Step 1 swap(alice,cup_a,cup_b): left {c,b},
# right {a}. Step 2 enter(bob), look-around at 3: a believed left, not there, red look-alike c
# there -> keep; c -> confirm; b believed right, nothing blue there -> retract. Learning: b is
# free, seen on the left; the only look-alike kept on the left without being there is a, which
# is red, not blue -> b learnt on the left. a is not free. n = 3.
agents: [bob, alice]
rooms: [room]
places:
  left_tray: {room: room, open: true}
  right_tray: {room: room, open: true}
objects:
  cup_a: {kind: cup, colour: red}
  cup_b: {kind: cup, colour: blue}
  cup_c: {kind: cup, colour: red}
initial:
  in: {bob: room, alice: room}
  at: {cup_a: left_tray, cup_c: left_tray, cup_b: right_tray}
events:
  - "exit(bob, room)"
  - "swap(alice, cup_a, cup_b)"
  - "enter(bob, room)"
queries:
  - query: "believes(bob, at(O, left_tray))"
    expect: [{O: cup_a}, {O: cup_b}, {O: cup_c}]
  - query: "believes(bob, at(O, right_tray))"
    expect: []
  - query: "false_belief(bob, cup_a)"
    expect: yes
  - query: "false_belief(bob, cup_b)"
    expect: no
  - query: "believes(bob, at(cup_a, P)) @ 2"
    expect: [{P: left_tray}]
  - query: "at(cup_a, P)"
    expect: [{P: right_tray}]
  - query: "believes(alice, believes(bob, at(cup_a, P)))"
    expect: [{P: left_tray}]
