name: witnessing given by video
description: >
  With perception_given, only the given saw/3 facts count as witnessing (co-presence is
  ignored). Both are in the room, but the video shows Sally did not see Anne's take and put.
  Every actor is given an explicit saw fact, so the result does not depend on whether actors
  witness their own events under perception_given. Control: video_only_control.yaml.
# Derivation. t=0: look-around (observation is not witnessing): every chain
# held(marble,sally). Step 0: saw by both -> every chain at(marble,basket). Steps 1-2: anne only
# -> [anne] at(marble,box). n = 3.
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
rules: [video_partial.lp]
queries:
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "believes(anne, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P)) @ 1"
    expect: [{P: basket}]
