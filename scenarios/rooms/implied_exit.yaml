name: an unseen departure by entering another room
description: >
  Anne walks from the kitchen into the hall (an enter from another room: an implied exit from
  the kitchen). Sally, in the kitchen, has her back turned (blind/3 on the implied exit), so she
  still believes Anne is in the kitchen. Control: implied_exit_control.yaml (she sees Anne go,
  while Tom's outdated call claims Anne is still in the kitchen).
# Derivation. t=0: sally, anne in the kitchen; look-around: hook {key}, in(sally,kitchen),
# in(anne,kitchen) for every chain of them. Tom is in no room. Step 0 enter(anne,hall): the enter
# is witnessed by anne only (hall empty); the implied exit(anne,kitchen) would be witnessed by
# sally, but she is blind to it -> [sally] keeps in(anne,kitchen); [anne,sally] too (not every
# agent witnessed). n = 1.
agents: [sally, anne, tom]
rooms: [kitchen, hall]
places:
  hook: {room: kitchen, open: true}
objects:
  key: {kind: key, colour: silver}
initial:
  in: {sally: kitchen, anne: kitchen}
  at: {key: hook}
events:
  - "enter(anne, hall)"
rules: [implied_exit_blind.lp]
queries:
  - query: "in(anne, R)"
    expect: [{R: hall}]
  - query: "believes(anne, in(anne, R))"
    expect: [{R: hall}]
  - query: "believes(sally, in(anne, R))"
    expect: [{R: kitchen}]
  - query: "believes(sally, out(anne))"
    expect: no
  - query: "believes(anne, believes(sally, in(anne, R)))"
    expect: [{R: kitchen}]
  - query: "believes(sally, at(key, P))"
    expect: [{P: hook}]
  - query: "false_belief(sally, key)"
    expect: no
  - query: "believes(sally, in(anne, R)) @ 0"
    expect: [{R: kitchen}]
