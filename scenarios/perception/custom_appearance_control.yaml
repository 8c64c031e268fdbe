name: default appearance keys (material is seen)
description: >
  As custom_appearance.yaml without the `appearance` key: the default appearance keys include
  material, so glass and plastic cups look different and Bob, back in the room, revises both
  beliefs.
# Derivation. Look classes: (red, cup, glass) = {cup_a}, (red, cup, plastic) = {cup_b}. Step 2
# enter(bob): left: cup_a believed, no glass red cup there -> retract; right: cup_b believed, no
# plastic one there -> retract; then cup_b (left) and cup_a (right), now without a believed
# location and with no kept look-alike there -> learnt. n = 3.
agents: [bob, alice]
rooms: [room]
places:
  left_tray: {room: room, open: true}
  right_tray: {room: room, open: true}
objects:
  cup_a: {kind: cup, colour: red, material: glass}
  cup_b: {kind: cup, colour: red, material: plastic}
initial:
  in: {bob: room, alice: room}
  at: {cup_a: left_tray, cup_b: right_tray}
events:
  - "exit(bob, room)"
  - "swap(alice, cup_a, cup_b)"
  - "enter(bob, room)"
queries:
  - query: "believes(bob, at(cup_a, P))"
    expect: [{P: right_tray}]
  - query: "believes(bob, at(cup_b, P))"
    expect: [{P: left_tray}]
  - query: "false_belief(bob, cup_a)"
    expect: no
  - query: "at(cup_a, P)"
    expect: [{P: right_tray}]
  - query: "believes(alice, believes(bob, at(cup_a, P)))"
    expect: [{P: right_tray}]
  - query: "believes(bob, at(cup_a, P)) @ 2"
    expect: [{P: left_tray}]
