name: swap of look-alikes beside a different-looking cup
description: >
  Bob has seen two red cups (A, C) on the left tray and a red cup D and a blue cup B on the
  right tray. While he is out, Alice swaps A and D (look-alikes). Back in the room, wherever he
  believes a cup there is a cup that looks like it: all his beliefs are kept; those about A and
  D are false. Control: swap_mixed_control.yaml (Bob watches the swap).
# Derivation. t=0: both in the room; look-around: left {a,c}, right {d,b}; no prior beliefs,
# nothing kept -> every cup learnt by every chain. Step 0 exit(bob). Step 1
# swap(alice,cup_a,cup_d): alice alone. Step 2 enter(bob): left: a not there, red look-alikes
# (c, d) are -> keep; c -> confirm; right: d not there, red a is -> keep; b -> confirm. Nothing
# is without a believed location -> nothing learnt. n = 3.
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
  - "exit(bob, room)"
  - "swap(alice, cup_a, cup_d)"
  - "enter(bob, room)"
queries:
  - query: "believes(bob, at(O, left_tray))"
    expect: [{O: cup_a}, {O: cup_c}]
  - query: "at(O, left_tray)"
    expect: [{O: cup_c}, {O: cup_d}]
  - query: "false_belief(bob, cup_a)"
    expect: yes
  - query: "false_belief(bob, cup_d)"
    expect: yes
  - query: "false_belief(bob, cup_c)"
    expect: no
  - query: "believes(alice, believes(bob, at(cup_a, P)))"
    expect: [{P: left_tray}]
  - query: "at(cup_a, P) @ 1"
    expect: [{P: left_tray}]
