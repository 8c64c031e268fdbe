name: helping without coordinates (same place, same room, other room)
description: >
  No place has coordinates, so "closest" falls back to 0 for the same place, 1 for the same room,
  2 for another room. Dan saw his juice bottle J1 full on the counter, left, and Eve drank it.
  Back, Dan reaches for J1 believing it full. Full look-alikes: J2 in the pantry (another room)
  and J3 on the kitchen table (same room); J4 is full but a different colour; J5, a look-alike
  on the counter itself, is empty. The answer is J3.
  Control: closest_without_pos_control.yaml (Dan watched Eve drink it).
# Derivation. t=0: dan, eve in the kitchen: look-around learns counter {j1,j5} (no prior
# beliefs, nothing kept -> both learnt), table {j3, j4}. Pantry unseen. Initial vals are common
# knowledge: content full for every bottle except j5 (empty). Step 0 exit(dan). Step 1
# set(eve,j1,content,empty): eve alone. Step 2 enter(dan): every bottle is where he believes
# it -> confirm. Step 3 reach(dan,j1). n = 4. should_give(dan,O): I = j1 (believed at the counter,
# its real site); wanted: orange juice_bottle, content full. Suitable: j2 (pantry), j3 (table);
# not j1, j5 (empty), not j4 (green). Distance from the counter: j3 same room 1, j2 other room 2
# -> j3.
agents: [dan, eve]
rooms: [kitchen, pantry]
places:
  counter: {room: kitchen, open: true}
  table: {room: kitchen, open: true}
  pantry_shelf: {room: pantry, open: true}
objects:
  j1: {kind: juice_bottle, colour: orange, content: full}
  j2: {kind: juice_bottle, colour: orange, content: full}
  j3: {kind: juice_bottle, colour: orange, content: full}
  j4: {kind: juice_bottle, colour: green, content: full}
  j5: {kind: juice_bottle, colour: orange, content: empty}
initial:
  in: {dan: kitchen, eve: kitchen}
  at: {j1: counter, j5: counter, j3: table, j4: table, j2: pantry_shelf}
events:
  - "exit(dan, kitchen)"
  - "set(eve, j1, content, empty)"
  - "enter(dan, kitchen)"
  - "reach(dan, j1)"
queries:
  - query: "believes(dan, val(j1, content, V))"
    expect: [{V: full}]
  - query: "false_belief(dan, j1)"
    expect: yes
  - query: "believes(dan, at(O, counter))"
    expect: [{O: j1}, {O: j5}]
  - query: "should_give(dan, O)"
    expect: [{O: j3}]
  - query: "val(j1, content, V)"
    expect: [{V: empty}]
  - query: "believes(eve, believes(dan, val(j1, content, V)))"
    expect: [{V: full}]
  - query: "should_give(dan, O) @ 2"                           # reach at step 3
    expect: []
