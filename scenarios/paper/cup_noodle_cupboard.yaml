name: cup noodle replaced by a look-alike, original hidden in a cupboard
description: >
  As cup_noodle.yaml, but H01 puts C00 away in a closed cupboard. Same-colour replacement: H00
  keeps her false belief. Control: cup_noodle_cupboard_control.yaml (different colour: she only
  learns that hers is gone, i.e. ignorance, which is not a false belief).
# Derivation as in cup_noodle.yaml; at step 7 the cupboard is closed and not observed; the
# microwave holds c01, a look-alike of the believed c00 -> keep; c01 is taken for c00. n = 8.
agents: [h00, h01]
rooms: [kitchen]
places:
  microwave: {room: kitchen, open: true}
  cupboard: {room: kitchen, open: false}
objects:
  c00: {kind: cup_noodle, colour: red}
  c01: {kind: cup_noodle, colour: red}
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
    expect: [{P: microwave}]
  - query: "false_belief(h00, c00)"
    expect: yes
  - query: "believes(h00, at(c01, P))"
    expect: []
  - query: "believes(h01, believes(h00, at(c00, P)))"          # never together
    expect: []
  - query: "believes(h00, at(c00, P)) @ 7"
    expect: [{P: microwave}]
