name: cup noodle replaced by a different colour, original hidden in a cupboard
description: >
  As cup_noodle_cupboard.yaml with a yellow replacement. H00 sees no red cup noodle in the
  microwave: her belief about C00's location is dropped and nothing tells her where it went.
  Ignorance is not a false belief.
# Derivation: step 7, microwave: c00 believed there, nothing red there -> retract; c01 (no
# belief), no kept yellow look-alike there -> learnt. The cupboard is closed: c00 is not seen anywhere. n = 8.
agents: [h00, h01]
rooms: [kitchen]
places:
  microwave: {room: kitchen, open: true}
  cupboard: {room: kitchen, open: false}
objects:
  c00: {kind: cup_noodle, colour: red}
  c01: {kind: cup_noodle, colour: yellow}
initial:
  in: {h00: kitchen}
  held: {c00: h00, c01: h01}
events:
  - "put(h00, c00, microwave)"
  - "exit(h00, kitchen)"
  - "enter(h01, kitchen)"
  - "take(h01, c00)"
  - "put(h01, c00, cupboard)"
  - "put(h01, c01, microwave)"
  - "exit(h01, kitchen)"
  - "enter(h00, kitchen)"
queries:
  - query: "at(c00, P)"
    expect: [{P: cupboard}]
  - query: "believes(h00, at(c00, P))"
    expect: []
  - query: "believes(h00, held(c00, A))"
    expect: []
  - query: "false_belief(h00, c00)"
    expect: no
  - query: "false_belief(h00, c00) @ 7"
    expect: yes
  - query: "believes(h00, at(c01, P))"
    expect: [{P: microwave}]
  - query: "believes(h01, believes(h00, at(c00, P)))"          # never together
    expect: []
