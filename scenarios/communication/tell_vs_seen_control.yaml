name: a witnessed effect wins over a tell at the same step
description: >
  As tell_vs_seen.yaml, but Carol's call arrives at the very step Anne puts the marble in the box
  (two events at one step). Witnessed effects win over communication about the same key at the
  same step (docs/semantics.md, stage 2): Sally believes the box.
# Derivation. Steps 0, 1 as before. Step 2 holds put(anne,marble,box) and
# tell(carol,sally,at(marble,basket)); preconditions checked at t=2 (marble held by anne, box in
# anne's room): both succeed. Stage 1 gives [sally] at(marble,box); stage 2 would give basket
# for the same key and loses. [carol,sally]: carol did not witness the put, so for this chain
# only the tell counts -> basket. n = 3.
agents: [sally, anne, carol]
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
  - {t: 2, event: "put(anne, marble, box)"}
  - {t: 2, event: "tell(carol, sally, at(marble, basket))"}
queries:
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(carol, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(sally, held(marble, A)) @ 2"
    expect: [{A: anne}]
