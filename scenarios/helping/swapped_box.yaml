name: helping after a swap of look-alike milk boxes
description: >
  Bob's full milk box M1 is on the table and an identical empty box M2 on the shelf. While Bob
  is out, Alice swaps them. Bob comes back and reaches for the box on the table (really M2),
  taking it for M1, which he believes full. The intended object is M1 (the look-alike Bob
  believes is at the reached box's place); the box to hand over is the closest full look-alike:
  M1 itself on the shelf, nearer than the full M3 in the fridge.
  Control: swapped_box_control.yaml (Bob watches the swap).
# Derivation. t=0: both in the kitchen; look-around: table {m1}, shelf {m2} learned; the fridge is
# closed (m3 unseen). Every chain believes the initial vals: m1 milk, m2 empty, m3 milk. Step 0
# exit(bob). Step 1 swap(alice,m1,m2): alice alone. Step 2 enter(bob): table: m1 not there, look-alike
# m2 is -> keep; shelf: m2 not there, look-alike m1 is -> keep; nothing learnt. Step 3 reach(bob,m2) (m2 is at the table, in his room).
# n = 4. should_give(bob,O) at 4: X = m2, real site table; bob does not believe m2 there but
# believes its look-alike m1 there -> I = m1. Wanted: white milk_box, content milk. Suitable:
# m1 (shelf), m3 (fridge); m2 is empty -> not suitable. Closest to the table (0,0): m1 at (4,0)
# d2 = 16, m3 at (6,0) d2 = 36 -> m1.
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
  - "exit(bob, kitchen)"
  - "swap(alice, m1, m2)"
  - "enter(bob, kitchen)"
  - "reach(bob, m2)"
queries:
  - query: "at(m2, P)"
    expect: [{P: table}]
  - query: "believes(bob, at(m1, P))"
    expect: [{P: table}]
  - query: "believes(bob, at(m2, P))"
    expect: [{P: shelf}]
  - query: "believes(bob, at(m3, P))"
    expect: []
  - query: "false_belief(bob, m1)"
    expect: yes
  - query: "false_belief(bob, m3)"
    expect: no
  - query: "believes(bob, val(m1, content, V))"
    expect: [{V: milk}]
  - query: "should_give(bob, O)"
    expect: [{O: m1}]
  - query: "should_give(bob, O) @ 3"      # reach at step 3 <= 3 counts; beliefs at 3 as at 4
    expect: [{O: m1}]
  - query: "should_give(bob, O) @ 2"
    expect: []
  - query: "should_give(alice, O)"
    expect: []
  - query: "believes(alice, believes(bob, at(m1, P)))"
    expect: [{P: table}]
