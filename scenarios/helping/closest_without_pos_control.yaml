name: helping without coordinates, control
description: >
  As closest_without_pos.yaml, but Dan sees Eve empty J1: he reaches for it knowing it is empty,
  so J1 is the object to hand him.
# Derivation. Step 0 set(eve,j1,content,empty): dan, eve witness -> [dan] val(j1,content,empty).
# Steps 1-2 exit/enter: nothing changes. Step 3 reach(dan,j1). should_give: I = j1, wanted
# content empty, j1 is empty -> j1. n = 4.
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
  - "set(eve, j1, content, empty)"
  - "exit(dan, kitchen)"
  - "enter(dan, kitchen)"
  - "reach(dan, j1)"
queries:
  - query: "believes(dan, val(j1, content, V))"
    expect: [{V: empty}]
  - query: "false_belief(dan, j1)"
    expect: no
  - query: "should_give(dan, O)"
    expect: [{O: j1}]
  - query: "val(j1, content, V)"
    expect: [{V: empty}]
  - query: "believes(eve, believes(dan, val(j1, content, V)))"
    expect: [{V: empty}]
  - query: "should_give(dan, O) @ 2"
    expect: []
