name: a failed reach does not replace the last successful one
description: >
  Dan, back from a break, reaches for his mug M1 (emptied by Eve while he was out, believed
  full), then for mug M3, which is in the study, not in his room: that reach fails and does not
  count. should_give still answers for M1: the full look-alike M2 in the same room. (Had the
  failed reach counted, the answer would be M3.) Control: failed_reach_control.yaml.
# Derivation. t=0: dan, eve in the kitchen: counter {m1}, table {m2} learned; study unseen; every
# chain content tea. Step 0 exit(dan). Step 1 set(eve,m1,content,empty): eve. Step 2
# enter(dan): kept. Step 3 reach(dan,m1): succeeds. Step 4 reach(dan,m3): fails (m3 is at the
# desk, in the study). n = 5. should_give at 5: latest non-failed reach: m1; I = m1, wanted tea;
# suitable m2 (table: same room, 1), m3 (desk: other room, 2) -> m2.
agents: [dan, eve]
rooms: [kitchen, study]
places:
  counter: {room: kitchen, open: true}
  table: {room: kitchen, open: true}
  desk: {room: study, open: true}
objects:
  m1: {kind: mug, colour: blue, content: tea}
  m2: {kind: mug, colour: blue, content: tea}
  m3: {kind: mug, colour: blue, content: tea}
initial:
  in: {dan: kitchen, eve: kitchen}
  at: {m1: counter, m2: table, m3: desk}
events:
  - "exit(dan, kitchen)"
  - "set(eve, m1, content, empty)"
  - "enter(dan, kitchen)"
  - "reach(dan, m1)"
  - "reach(dan, m3)"
expect_failures:
  - "reach(dan, m3)"
queries:
  - query: "should_give(dan, O)"
    expect: [{O: m2}]
  - query: "should_give(dan, O) @ 3"
    expect: [{O: m2}]
  - query: "false_belief(dan, m1)"
    expect: yes
  - query: "believes(dan, at(m3, P))"
    expect: []
  - query: "val(m1, content, V)"
    expect: [{V: empty}]
  - query: "believes(eve, believes(dan, val(m1, content, V)))"
    expect: [{V: tea}]
