name: swap with the different-looking cup, resolved in favour of reality
description: >
  As swap_mixed.yaml without cup D: Alice swaps red cup A (left, beside red cup C) with blue cup
  B (right). Back, Bob sees one red cup where he expected two: the belief retracted is the one
  about the cup that really left (A), not C, though he cannot tell them apart. A, now without a
  place, is learned on the right tray (the only unexplained red cup there), B on the left. All
  his beliefs end up true.
# Derivation. t=0: left {a,c}, right {b} learned. Step 1 swap(alice,cup_a,cup_b): left {c,b},
# right {a}. Step 2 enter(bob). Retraction: left, red: B = {a,c}, S = {c} -> drop a (in B, not
# in S); right, blue: B = {b}, S = {} -> drop b. Learning: left, blue: kept {}, new = 1,
# cand = {b} -> at(b,left); left, red: kept {c}, new = 0; right, red: kept {}, new = 1,
# cand = {a} -> at(a,right). n = 3.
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
