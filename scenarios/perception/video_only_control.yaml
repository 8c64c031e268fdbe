name: witnessing given by video, everything seen
description: >
  As video_only.yaml, but the video shows both agents seeing every event.
# Derivation: every event witnessed by both -> every chain at(marble,box). n = 3.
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
  - "take(anne, marble)"
  - "put(anne, marble, box)"
rules: [video_full.lp]
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "believes(sally, believes(anne, at(marble, P)))"
    expect: [{P: box}]
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "believes(sally, held(marble, A)) @ 2"
    expect: [{A: anne}]
