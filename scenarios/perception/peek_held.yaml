name: peeking into the wrong mug
description: >
  Eve drinks Bob's mug while he is out. Back, Bob picks it up, moves it (a move of a held
  object) to the counter and looks into the other mug on the shelf, not his own: he still
  believes his is full. Control: peek_held_control.yaml (he looks into the mug in his hand).
# Derivation. t=0: both in the kitchen: shelf {mug_b}, table {mug} learned; every chain tea.
# Step 0 exit(bob). Step 1 set(eve,mug,content,empty): eve alone. Step 2 enter(bob): kept.
# Step 3 take(bob,mug): both. Step 4 peek(bob,mug_b) (at a place in his room): [bob] observes
# mug_b's val at 5: tea (unchanged). Step 5 move(bob,mug,counter) (held by the actor, counter in
# his room): both -> at(mug,counter). n = 6.
agents: [bob, eve]
rooms: [kitchen]
places:
  table: {room: kitchen, open: true}
  shelf: {room: kitchen, open: true}
  counter: {room: kitchen, open: true}
objects:
  mug: {kind: mug, colour: blue, content: tea}
  mug_b: {kind: mug, colour: blue, content: tea}
initial:
  in: {bob: kitchen, eve: kitchen}
  at: {mug: table, mug_b: shelf}
events:
  - "exit(bob, kitchen)"
  - "set(eve, mug, content, empty)"
  - "enter(bob, kitchen)"
  - "take(bob, mug)"
  - "peek(bob, mug_b)"
  - "move(bob, mug, counter)"
queries:
  - query: "at(mug, P)"
    expect: [{P: counter}]
  - query: "believes(bob, at(mug, P))"
    expect: [{P: counter}]
  - query: "believes(bob, val(mug, content, V))"
    expect: [{V: tea}]
  - query: "false_belief(bob, mug)"
    expect: yes
  - query: "believes(eve, believes(bob, at(mug, P)))"
    expect: [{P: counter}]
  - query: "believes(bob, held(mug, A)) @ 5"
    expect: [{A: bob}]
  - query: "believes(bob, val(mug_b, content, V)) @ 5"
    expect: [{V: tea}]
