name: a scenario's appearance keys decide what looks alike
description: >
  A glass and a plastic red cup are swapped while Bob is out. The scenario says only colour and
  kind are seen (`appearance: [colour, kind]`), so the cups look alike and Bob keeps both
  (false) beliefs; material becomes mutable state (val/3), believed from the start.
  Control: custom_appearance_control.yaml (default appearance keys: material is seen).
# Derivation. Look class = (colour, kind): both cups red cups. t=0: look-around learns cup_a left,
# cup_b right; vals: material glass / plastic are initial state, believed by every chain.
# Step 0 exit(bob). Step 1 swap: alice alone. Step 2 enter(bob): left: cup_a not there, its look-alike
# cup_b is -> keep; right likewise; nothing learnt. n = 3.
agents: [bob, alice]
rooms: [room]
places:
  left_tray: {room: room, open: true}
  right_tray: {room: room, open: true}
objects:
  cup_a: {kind: cup, colour: red, material: glass}
  cup_b: {kind: cup, colour: red, material: plastic}
appearance: [colour, kind]
initial:
  in: {bob: room, alice: room}
  at: {cup_a: left_tray, cup_b: right_tray}
events:
  - "exit(bob, room)"
  - "swap(alice, cup_a, cup_b)"
  - "enter(bob, room)"
queries:
  - query: "val(cup_a, material, V)"
    expect: [{V: glass}]
  - query: "believes(bob, val(cup_a, material, V))"
    expect: [{V: glass}]
  - query: "believes(bob, at(cup_a, P))"
    expect: [{P: left_tray}]
  - query: "false_belief(bob, cup_a)"
    expect: yes
  - query: "false_belief(bob, cup_b)"
    expect: yes
  - query: "believes(alice, believes(bob, at(cup_a, P)))"
    expect: [{P: left_tray}]
  - query: "believes(bob, at(cup_a, P)) @ 1"
    expect: [{P: left_tray}]
