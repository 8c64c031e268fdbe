name: the latest reach counts; equal distances broken alphabetically
description: >
  Eve empties Dan's mug M1 while he is out. Back, Dan first reaches for mug M2 on the far desk,
  then for M1 on the counter, believing it full of tea. The latest reach counts: hand him a full
  look-alike closest to the counter. ZETA (left) and ALPHA (right) are equally close; ties are
  broken alphabetically: ALPHA. Control: latest_reach_control.yaml (Dan saw M1 emptied).
# Derivation. t=0: both in the kitchen; look-around learns each mug at its place; every chain
# believes content tea for all. Step 0 exit(dan). Step 1 set(eve,m1,content,empty): eve alone.
# Step 2 enter(dan): every place holds the one mug he believes there -> kept. Step 3
# reach(dan,m2). Step 4 reach(dan,m1). n = 5.
# should_give(dan,O) at 4 and 5: latest reach at a step <= T is step 4, X = m1; dan believes m1
# at the counter -> I = m1; wanted: blue mug + tea. Suitable: zeta, alpha, m2 (m1 is empty).
# d2 from the counter (0,0): zeta (-2,0) 4, alpha (2,0) 4, m2 (10,0) 100 -> tie -> alpha.
# At 3: latest reach is step 3, X = m2, believed at the desk, tea, really tea -> m2.
agents: [dan, eve]
rooms: [kitchen]
places:
  counter: {room: kitchen, open: true, pos: [0, 0]}
  left: {room: kitchen, open: true, pos: [-2, 0]}
  right: {room: kitchen, open: true, pos: [2, 0]}
  desk: {room: kitchen, open: true, pos: [10, 0]}
objects:
  m1: {kind: mug, colour: blue, content: tea}
  m2: {kind: mug, colour: blue, content: tea}
  zeta: {kind: mug, colour: blue, content: tea}
  alpha: {kind: mug, colour: blue, content: tea}
initial:
  in: {dan: kitchen, eve: kitchen}
  at: {m1: counter, zeta: left, alpha: right, m2: desk}
events:
  - "exit(dan, kitchen)"
  - "set(eve, m1, content, empty)"
  - "enter(dan, kitchen)"
  - "reach(dan, m2)"
  - "reach(dan, m1)"
queries:
  - query: "should_give(dan, O)"
    expect: [{O: alpha}]
  - query: "should_give(dan, O) @ 4"
    expect: [{O: alpha}]
  - query: "should_give(dan, O) @ 3"
    expect: [{O: m2}]
  - query: "should_give(dan, O) @ 2"
    expect: []
  - query: "false_belief(dan, m1)"
    expect: yes
  - query: "believes(dan, val(m1, content, V))"
    expect: [{V: tea}]
  - query: "val(m1, content, V)"
    expect: [{V: empty}]
  - query: "believes(eve, believes(dan, val(m1, content, V)))"
    expect: [{V: tea}]
