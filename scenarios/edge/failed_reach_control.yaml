name: a successful later reach replaces the earlier one (control)
description: >
  As failed_reach.yaml, but Dan walks into the study before reaching for M3: the reach succeeds
  and is the latest, so the answer is M3 itself (full, as he believes).
# Derivation. Steps 0-3 as in failed_reach.yaml. Step 4 exit(dan,kitchen). Step 5
# enter(dan,study): look-around: desk {m3} learned. Step 6 reach(dan,m3). n = 7. At 7: X = m3,
# believed at the desk -> I = m3, wanted tea, m3 is full -> m3. At 4 (latest reach m1) -> m2.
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
  - "exit(dan, kitchen)"
  - "enter(dan, study)"
  - "reach(dan, m3)"
expect_failures: []
queries:
  - query: "should_give(dan, O)"
    expect: [{O: m3}]
  - query: "should_give(dan, O) @ 4"
    expect: [{O: m2}]
  - query: "believes(dan, at(m3, P))"
    expect: [{P: desk}]
  - query: "false_belief(dan, m1)"
    expect: yes
  - query: "in(dan, R)"
    expect: [{R: study}]
  - query: "believes(eve, believes(dan, val(m1, content, V)))"
    expect: [{V: tea}]
