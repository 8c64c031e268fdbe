name: the intended object is the reached one when its place is known (control)
description: >
  As lookalike_intended.yaml, but Bob sees the swap: he knows the box he reaches for is the
  empty M3 and wants it (to throw it away): hand him M3.
# Derivation. Step 0 swap: both witness. Steps 1-2 exit/enter: kept. Step 3 reach(bob,m3): bob
# believes m3 at the table (its real site) -> I = m3; wanted empty; m3 is empty -> m3. n = 4.
agents: [bob, alice]
rooms: [kitchen]
places:
  table: {room: kitchen, open: true, pos: [0, 0]}
  shelf: {room: kitchen, open: true, pos: [5, 0]}
objects:
  m1: {kind: milk_box, colour: white, content: full}
  m2: {kind: milk_box, colour: white, content: empty}
  m3: {kind: milk_box, colour: white, content: empty}
initial:
  in: {bob: kitchen, alice: kitchen}
  at: {m1: table, m2: table, m3: shelf}
events:
  - "swap(alice, m1, m3)"
  - "exit(bob, kitchen)"
  - "enter(bob, kitchen)"
  - "reach(bob, m3)"
queries:
  - query: "believes(bob, at(O, table))"
    expect: [{O: m2}, {O: m3}]
  - query: "false_belief(bob, m3)"
    expect: no
  - query: "should_give(bob, O)"
    expect: [{O: m3}]
  - query: "at(m1, P)"
    expect: [{P: shelf}]
  - query: "believes(alice, believes(bob, at(m3, P)))"
    expect: [{P: table}]
  - query: "believes(bob, at(m3, P)) @ 0"
    expect: [{P: shelf}]
