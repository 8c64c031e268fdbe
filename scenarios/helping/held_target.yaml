name: reaching for an object one already holds
description: >
  Eve drinks the tea from Bob's mug while he is out. Back, Bob picks the mug up and reaches for
  it (to drink), believing it full. A held object is never suitable (suitable objects are at a
  place); the held mug stands in its holder's room, so the closest full look-alike is the one
  on the kitchen shelf (same room, 1), not the one on the study desk (another room, 2).
  Control: held_target_control.yaml.
# Derivation. t=0: bob, eve in the kitchen: counter {mug}, shelf {mug_b} learned (study unseen);
# every chain content tea. Step 0 exit(bob). Step 1 set(eve,mug,content,empty): eve alone.
# Step 2 enter(bob): kept. Step 3 take(bob,mug): bob, eve -> held(mug,bob). Step 4
# reach(bob,mug) (held by the actor: precondition holds). n = 5. should_give(bob,O): X = mug, its
# real site is bob's hands, believed -> I = mug; wanted blue mug + tea. Suitable: mug_b (shelf),
# mug_c (desk); mug is held and empty. Distance from the held mug: its holder's room (kitchen)
# -> shelf 1, desk 2 -> mug_b.
agents: [bob, eve]
rooms: [kitchen, study]
places:
  counter: {room: kitchen, open: true}
  shelf: {room: kitchen, open: true}
  desk: {room: study, open: true}
objects:
  mug: {kind: mug, colour: blue, content: tea}
  mug_b: {kind: mug, colour: blue, content: tea}
  mug_c: {kind: mug, colour: blue, content: tea}
initial:
  in: {bob: kitchen, eve: kitchen}
  at: {mug: counter, mug_b: shelf, mug_c: desk}
events:
  - "exit(bob, kitchen)"
  - "set(eve, mug, content, empty)"
  - "enter(bob, kitchen)"
  - "take(bob, mug)"
  - "reach(bob, mug)"
queries:
  - query: "held(mug, A)"
    expect: [{A: bob}]
  - query: "believes(bob, held(mug, A))"
    expect: [{A: bob}]
  - query: "false_belief(bob, mug)"
    expect: yes
  - query: "should_give(bob, O)"
    expect: [{O: mug_b}]
  - query: "believes(eve, believes(bob, val(mug, content, V)))"
    expect: [{V: tea}]
  - query: "should_give(bob, O) @ 4"                           # reach at step 4 <= 4
    expect: [{O: mug_b}]
  - query: "should_give(bob, O) @ 3"
    expect: []
