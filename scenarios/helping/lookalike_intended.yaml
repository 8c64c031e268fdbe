name: the intended object is the alphabetically first believed look-alike
description: >
  Bob has seen milk boxes M1 (full) and M2 (empty) on the table and M3 (empty) on the shelf. While
  he is out, Alice swaps M1 and M3. Bob reaches for the box on the table that is really M3; he
  believes M1 and M2 are there, not M3, so he takes M3 for one of them: by the rule, the
  alphabetically first, M1, believed full. Hand him a full look-alike: M1 itself, now on the
  shelf. Control: lookalike_intended_control.yaml (Bob watched the swap).
# Derivation. t=0: look-around learns table {m1,m2} (no prior beliefs), shelf {m3}; vals are
# common knowledge: m1 full, m2 empty, m3 empty. Step 0 exit(bob). Step 1 swap(alice,m1,m3):
# table {m3,m2}, shelf {m1}. Step 2 enter(bob): table: m1 not there but look-alikes are
# -> keep, m2 confirm; shelf: m3 not there, look-alike m1 is -> keep; m3 on the table and m1 on
# the shelf have believed locations -> not learnt. Step 3 reach(bob,m3). n = 4. should_give: X = m3 at the
# table; bob believes m3 on the shelf; look-alikes believed at the table: m1, m2 -> I = m1.
# Wanted: white milk_box + content full. Suitable: m1 (shelf); m2, m3 are empty -> m1.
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
  - "exit(bob, kitchen)"
  - "swap(alice, m1, m3)"
  - "enter(bob, kitchen)"
  - "reach(bob, m3)"
queries:
  - query: "believes(bob, at(O, table))"
    expect: [{O: m1}, {O: m2}]
  - query: "false_belief(bob, m3)"
    expect: yes
  - query: "should_give(bob, O)"
    expect: [{O: m1}]
  - query: "at(m3, P)"
    expect: [{P: table}]
  - query: "believes(alice, believes(bob, at(m1, P)))"
    expect: [{P: table}]
  - query: "should_give(bob, O) @ 2"
    expect: []
