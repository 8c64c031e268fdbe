name: a household morning, Ann watching (control)
description: >
  As household.yaml, but Ann sees Ben swap the mugs, drink MUG2 and put the keys away before she
  steps out. She reaches for MUG2 knowing it is the empty one: hand her MUG2.
# Derivation. Steps 0-2 (swap, set, put keys): ann, ben witness -> chains over {ann,ben}: mug1
# k_shelf, mug2 k_table, mug2 empty, keys k_cupboard. Step 3 exit(ann,kitchen): ann, ben. Step
# 4 enter(ann,hall). Step 5 exit(ben,kitchen): ben alone (ann is in the hall). Step 6
# enter(ben,living), step 7 tell(ben,cat,...) as before. Step 8 enter(ann,kitchen): look-around:
# mug2 on k_table and mug1 on k_shelf, as believed -> confirm; ben believed in the
# kitchen, absent -> dropped. Step 9 reach(ann,mug2): I = mug2, wanted empty, mug2 is empty ->
# mug2. n = 10.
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
  - "swap(ben, mug1, mug2)"
  - "set(ben, mug2, content, empty)"
  - "put(ben, keys, k_cupboard)"
  - "exit(ann, kitchen)"
  - "enter(ann, hall)"
  - "exit(ben, kitchen)"
  - "enter(ben, living)"
  - "tell(ben, cat, at(keys, k_cupboard))"
  - "enter(ann, kitchen)"
  - "reach(ann, mug2)"
queries:
  - query: "believes(ann, at(mug1, P))"
    expect: [{P: k_shelf}]
  - query: "believes(ann, val(mug2, content, V))"
    expect: [{V: empty}]
  - query: "false_belief(ann, mug1)"
    expect: no
  - query: "false_belief(ann, mug2)"
    expect: no
  - query: "false_belief(ann, keys)"
    expect: no
  - query: "believes(ann, at(keys, P))"
    expect: [{P: k_cupboard}]
  - query: "believes(ann, believes(ben, at(mug1, P)))"
    expect: [{P: k_shelf}]
  - query: "believes(ann, in(ben, R))"
    expect: []
  - query: "should_give(ann, O)"
    expect: [{O: mug2}]
  - query: "at(keys, P)"
    expect: [{P: k_cupboard}]
  - query: "believes(ann, in(ben, R)) @ 8"
    expect: [{R: kitchen}]
