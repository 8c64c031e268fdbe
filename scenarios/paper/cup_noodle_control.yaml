name: cup noodle replaced by one of a different colour
description: >
  Yuan et al. 2020, Fig. 5 (bottom). As cup_noodle.yaml, but H01's cup noodle is yellow. On her
  return H00 sees that no red cup noodle is in the microwave (belief about C00 retracted), sees
  a yellow one there (learned) and a red one on the counter, which can now only be hers (learned):
  no false belief.
# Derivation as in cup_noodle.yaml up to step 6. Step 7 enter(h00): retraction first, at every
# observed site: microwave: c00 believed there, nothing red there -> retract. Then learning:
# c01 (no belief) in the microwave, no kept yellow look-alike there -> at(c01,microwave); c00
# (just retracted) on the counter, nothing kept there -> at(c00,counter). n = 8.
agents: [h00, h01]
rooms: [kitchen]
places:
  microwave: {room: kitchen, open: true}
  counter: {room: kitchen, open: true}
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
  - "put(h01, c00, counter)"
  - "put(h01, c01, microwave)"
  - "exit(h01, kitchen)"
  - "enter(h00, kitchen)"
queries:
  - query: "at(c00, P)"
    expect: [{P: counter}]
  - query: "believes(h00, at(c00, P))"
    expect: [{P: counter}]
  - query: "believes(h00, at(c00, P)) @ 7"
    expect: [{P: microwave}]
  - query: "false_belief(h00, c00) @ 7"
    expect: yes
  - query: "false_belief(h00, c00)"
    expect: no
  - query: "believes(h00, at(c01, P))"
    expect: [{P: microwave}]
  - query: "believes(h00, at(O, microwave))"
    expect: [{O: c01}]
  - query: "believes(h01, believes(h00, at(c00, P)))"          # never together
    expect: []
