name: events sharing a step are checked against the state before the step
description: >
  Anne takes the marble from the basket and, at the same step, puts it in the box (as a video
  might report both in one step). Preconditions of events at one step are all checked against
  the state at that step: she does not hold the marble yet, so the put fails; the take succeeds.
  Control: same_step_control.yaml (two steps).
# Derivation. t=0: every chain held(marble,sally). Step 0 put basket: both. Step 1:
# take(anne,marble) (marble at the basket in her room at t=1: ok) and put(anne,marble,box)
# (marble not held by anne at t=1: fails). n = 2. Both witness the take -> held(marble,anne).
agents: [sally, anne]
rooms: [room]
places:
  basket: {room: room, open: false}
  box: {room: room, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room}
  held: {marble: sally}
events:
  - {t: 0, event: "put(sally, marble, basket)"}
  - {t: 1, event: "take(anne, marble)"}
  - {t: 1, event: "put(anne, marble, box)"}
expect_failures:
  - "put(anne, marble, box)"
queries:
  - query: "held(marble, A)"
    expect: [{A: anne}]
  - query: "at(marble, P)"
    expect: []
  - query: "believes(sally, held(marble, A))"
    expect: [{A: anne}]
  - query: "believes(anne, at(marble, P))"
    expect: []
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(sally, believes(anne, held(marble, A)))"
    expect: [{A: anne}]
  - query: "at(marble, P) @ 1"
    expect: [{P: basket}]
