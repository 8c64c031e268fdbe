name: a lie is not believed by a listener who distrusts the speaker
description: >
  As lie.yaml, with a scenario rule file saying Sally distrusts Anne: the tell changes nobody's
  beliefs, Sally keeps her true belief.
# Derivation: as lie.yaml, but at step 1 the listener distrusts the speaker, so stage 2 adds
# nothing for any chain ending in sally. n = 2.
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
  - "put(sally, marble, basket)"
  - "tell(anne, sally, at(marble, box))"
rules: [distrust_anne.lp]
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "at(marble, P)"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P)) @ 1"
    expect: [{P: basket}]
