name: a household morning (swap, emptying, keys put away, private tell, helping)
description: >
  Ann and Ben are in the kitchen, Cat in the living room. Ann steps out into the hall. Ben swaps
  Ann's red mug (MUG1) with the look-alike MUG2, drinks MUG2 (now on the table, where Ann's
  stood), puts his keys in the closed cupboard and goes to the living room, where he tells Cat
  privately where the keys are. Ann comes back and reaches for the mug on the table, taking it
  for hers. Control: household_control.yaml (Ann sees everything before she steps out).
# Derivation. t=0: kitchen chains (over {ann,ben}): k_table {mug1}, k_shelf {mug2} learned;
# ben's hands {keys}; in(ann,kitchen), in(ben,kitchen). [cat]: l_table {mug3}, in(cat,living).
# Every chain: mug1, mug2 coffee; mug3 tea. Chains mixing cat with ann or ben: no look-around
# at 0 (different rooms).
# Step 0 exit(ann,kitchen): ann, ben -> out(ann). Step 1 enter(ann,hall): ann; hall has no
# places. Steps 2-4 (ben alone): swap mug1/mug2 (mug1 k_shelf, mug2 k_table), set mug2 empty,
# put keys in k_cupboard. Step 5 exit(ben,kitchen): ben. Step 6 enter(ben,living): ben, cat ->
# [cat] in(ben,living); [ben], [ben,cat], [cat,ben] look around: l_table {mug3} learned.
# Step 7 tell(ben,cat,at(keys,k_cupboard)): ben, cat; listener cat -> [cat], [ben,cat].
# Step 8 enter(ann,kitchen) (implied exit from the empty hall): [ann] look-around: k_table
# mug1 not there, look-alike mug2 is -> keep; k_shelf: mug2 not there, mug1 is -> keep; ben believed in the
# kitchen but absent -> no room belief about ben. [ann,ben]: ben is not in the kitchen -> no
# look-around. Step 9 reach(ann,mug2). n = 10.
# should_give(ann,O) at 9 and 10: X = mug2 at k_table; ann believes mug2 at k_shelf; the
# look-alike she believes at k_table is mug1 -> I = mug1; wanted red mug + coffee. Suitable:
# mug1 (k_shelf, coffee); mug2 empty; mug3 white -> mug1.
agents: [ann, ben, cat]
rooms: [kitchen, living, hall]
places:
  k_table: {room: kitchen, open: true, pos: [0, 0]}
  k_shelf: {room: kitchen, open: true, pos: [4, 0]}
  k_cupboard: {room: kitchen, open: false, pos: [2, 2]}
  l_table: {room: living, open: true, pos: [20, 0]}
objects:
  mug1: {kind: mug, colour: red, content: coffee}
  mug2: {kind: mug, colour: red, content: coffee}
  mug3: {kind: mug, colour: white, content: tea}
  keys: {kind: keys, colour: silver}
initial:
  in: {ann: kitchen, ben: kitchen, cat: living}
  at: {mug1: k_table, mug2: k_shelf, mug3: l_table}
  held: {keys: ben}
events:
  - "exit(ann, kitchen)"
  - "enter(ann, hall)"
  - "swap(ben, mug1, mug2)"
  - "set(ben, mug2, content, empty)"
  - "put(ben, keys, k_cupboard)"
  - "exit(ben, kitchen)"
  - "enter(ben, living)"
  - "tell(ben, cat, at(keys, k_cupboard))"
  - "enter(ann, kitchen)"
  - "reach(ann, mug2)"
queries:
  - query: "at(mug1, P)"
    expect: [{P: k_shelf}]
  - query: "at(mug2, P)"
    expect: [{P: k_table}]
  - query: "val(mug2, content, V)"
    expect: [{V: empty}]
  - query: "believes(ann, at(mug1, P))"
    expect: [{P: k_table}]
  - query: "believes(ann, at(mug1, P)) @ 1"
    expect: [{P: k_table}]
  - query: "believes(ann, val(mug2, content, V))"
    expect: [{V: coffee}]
  - query: "believes(ben, val(mug2, content, V))"
    expect: [{V: empty}]
  - query: "false_belief(ann, mug1)"
    expect: yes
  - query: "false_belief(ann, mug2)"
    expect: yes
  - query: "believes(ann, held(keys, A))"
    expect: [{A: ben}]
  - query: "false_belief(ann, keys)"
    expect: yes
  - query: "believes(cat, at(keys, P))"
    expect: [{P: k_cupboard}]
  - query: "believes(cat, at(keys, P)) @ 7"
    expect: []
  - query: "false_belief(cat, keys)"
    expect: no
  - query: "believes(ben, believes(cat, at(keys, P)))"
    expect: [{P: k_cupboard}]
  - query: "believes(cat, at(mug3, P))"
    expect: [{P: l_table}]
  - query: "believes(ann, in(ben, R))"
    expect: []
  - query: "believes(ann, in(ben, R)) @ 8"
    expect: [{R: kitchen}]
  - query: "believes(ann, out(ben))"
    expect: no
  - query: "believes(cat, in(ben, R))"
    expect: [{R: living}]
  - query: "believes(ben, out(ann))"
    expect: yes
  - query: "believes(ann, believes(ben, at(mug1, P)))"
    expect: [{P: k_table}]
  - query: "should_give(ann, O)"
    expect: [{O: mug1}]
  - query: "should_give(ann, O) @ 9"
    expect: [{O: mug1}]
  - query: "should_give(ann, O) @ 8"
    expect: []
