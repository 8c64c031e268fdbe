name: cup noodle replaced by one of the same colour
description: >
  Yuan et al. 2020, Fig. 5 (top). H00 puts her cup noodle C00 in the microwave and leaves. H01
  takes C00 out onto the counter and puts his own cup noodle C01, of the same colour, in the
  microwave. When H00 returns she sees a red cup noodle in the microwave (glass door: an open
  place) and keeps believing it is hers. She also sees C00 on the counter but cannot know it is
  hers, since she believes hers is in the microwave. True-belief control: cup_noodle_control.yaml
  (C01 of a different colour).
# Derivation. t=0: [h00] look-around: her hands -> held(c00,h00); microwave and counter empty.
# h01 is in no room. Step 0 put -> [h00] at(c00,microwave). Step 1 exit(h00). Step 2
# enter(h01): [h01] learns at(c00,microwave) and held(c01,h01). Steps 3-5 (h01 alone): c00 to
# the counter, c01 into the microwave. Step 6 exit(h01). Step 7 enter(h00): look-around of open
# places. microwave: c00 not there, its look-alike c01 is -> keep. Learning: c01 (no belief) is in the
# microwave, where she keeps the look-alike c00 that is not really there -> taken for c00, not
# learnt; c00 on the counter has a believed location (microwave) -> not learnt. n = 8.
agents: [h00, h01]
rooms: [kitchen]
places:
  microwave: {room: kitchen, open: true}
  counter: {room: kitchen, open: true}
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
  - "put(h01, c00, counter)"
  - "put(h01, c01, microwave)"
  - "exit(h01, kitchen)"
  - "enter(h00, kitchen)"
queries:
  - query: "at(c00, P)"
    expect: [{P: counter}]
  - query: "at(c01, P)"
    expect: [{P: microwave}]
  - query: "at(c00, P) @ 3"
    expect: [{P: microwave}]
  - query: "held(c00, A) @ 4"
    expect: [{A: h01}]
  - query: "believes(h00, at(c00, P))"
    expect: [{P: microwave}]
  - query: "believes(h00, at(c00, P)) @ 7"
    expect: [{P: microwave}]
  - query: "false_belief(h00, c00)"
    expect: yes
  - query: "false_belief(h00, c00) @ 3"
    expect: no
  - query: "believes(h00, at(c01, P))"
    expect: []
  - query: "believes(h00, at(O, counter))"
    expect: []
  - query: "believes(h01, at(c00, P))"
    expect: [{P: counter}]
  - query: "false_belief(h01, c00)"
    expect: no
  - query: "believes(h01, believes(h00, at(c00, P)))"          # never together
    expect: []
