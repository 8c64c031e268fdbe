name: a lie is believed
description: >
  Sally puts the marble in the basket herself; Anne then tells her it is in the box. A listener
  believes what she is told (replacing her old value of the key), so Sally now holds a false
  belief she would not have from perception. Control: lie_control.yaml (Sally distrusts Anne).
# Derivation. t=0: both in the room; look-around: Sally's hands -> held(marble,sally). Step 0
# put: both -> at(marble,basket). Step 1 tell(anne,sally,at(marble,box)): anne, sally witness;
# sally listens, no distrust -> [sally], [anne,sally] at(marble,box). The speaker's chains
# ([anne], [sally,anne]) are unchanged. n = 2.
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
queries:
  - query: "at(marble, P)"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P)) @ 1"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(anne, at(marble, P))"
    expect: [{P: basket}]
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(sally, believes(anne, at(marble, P)))"
    expect: [{P: basket}]
