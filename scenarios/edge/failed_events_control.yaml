name: the same kinds of events with preconditions holding
description: >
  Control for failed_events.yaml: Sally goes to the hall first, so her set, reach and peek there
  succeed; Tom enters before announcing. No failures expected.
# Derivation. t=0 as in failed_events.yaml. Step 0 exit(sally,room). Step 1 enter(sally,hall):
# sally, anne witness; [sally] look-around: shelf {cup} learned. Step 2
# set(sally,cup,content,empty): sally, anne -> empty. Step 3 reach(sally,cup). Step 4
# enter(tom,hall): tom, sally, anne. Step 5 announce(tom,at(marble,box)): listeners sally, anne
# -> both believe at(marble,box). n = 6. should_give(sally,O): I = cup (believed at the
# shelf), wanted red cup + empty, cup is empty -> cup.
agents: [sally, anne, tom]
rooms: [room, hall]
places:
  box: {room: room, open: false}
  shelf: {room: hall, open: true}
objects:
  marble: {kind: marble, colour: blue}
  cup: {kind: cup, colour: red, content: tea}
initial:
  in: {sally: room, anne: hall}
  at: {marble: box, cup: shelf}
events:
  - "exit(sally, room)"
  - "enter(sally, hall)"
  - "set(sally, cup, content, empty)"
  - "reach(sally, cup)"
  - "enter(tom, hall)"
  - "announce(tom, at(marble, box))"
expect_failures: []
queries:
  - query: "val(cup, content, V)"
    expect: [{V: empty}]
  - query: "believes(anne, val(cup, content, V))"
    expect: [{V: empty}]
  - query: "should_give(sally, O)"
    expect: [{O: cup}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "believes(anne, at(marble, P))"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P)) @ 5"
    expect: []
  - query: "false_belief(sally, cup)"
    expect: no
  - query: "believes(anne, believes(sally, val(cup, content, V)))"
    expect: [{V: empty}]
