name: helping after a watched swap (control)
description: >
  As swapped_box.yaml, but Bob sees Alice swap the boxes before he goes out and comes back. He
  knows the box on the table is the empty M2 and reaches for it deliberately (to throw it away):
  hand him M2.
# Derivation. Step 0 swap: both witness -> every chain m1 shelf, m2 table. Steps 1-2 exit/enter:
# table m2, shelf m1 where believed -> confirm. Step 3 reach(bob,m2). n = 4.
# should_give: bob believes m2 at its real site -> I = m2; wanted content empty; m2 really is
# empty -> suitable -> m2.
agents: [bob, alice]
rooms: [kitchen]
places:
  table: {room: kitchen, open: true, pos: [0, 0]}
  shelf: {room: kitchen, open: true, pos: [4, 0]}
  fridge: {room: kitchen, open: false, pos: [6, 0]}
objects:
  m1: {kind: milk_box, colour: white, content: milk}
  m2: {kind: milk_box, colour: white, content: empty}
  m3: {kind: milk_box, colour: white, content: milk}
initial:
  in: {bob: kitchen, alice: kitchen}
  at: {m1: table, m2: shelf, m3: fridge}
events:
  - "swap(alice, m1, m2)"
  - "exit(bob, kitchen)"
  - "enter(bob, kitchen)"
  - "reach(bob, m2)"
queries:
  - query: "believes(bob, at(m2, P))"
    expect: [{P: table}]
  - query: "false_belief(bob, m1)"
    expect: no
  - query: "false_belief(bob, m2)"
    expect: no
  - query: "should_give(bob, O)"
    expect: [{O: m2}]
  - query: "at(m2, P)"
    expect: [{P: table}]
  - query: "believes(alice, believes(bob, at(m2, P)))"
    expect: [{P: table}]
  - query: "believes(bob, at(m2, P)) @ 0"
    expect: [{P: shelf}]
