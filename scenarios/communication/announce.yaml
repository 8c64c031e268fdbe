name: public announcement that misses the absent owner
description: >
  Sally and Bob leave; Anne moves the marble from the basket to the box. Bob comes back and Anne
  announces where the marble is: everyone in the room hears it, but Sally is still away.
  Control: announce_control.yaml (Sally is back in time).
# Derivation. t=0: every chain held(marble,sally). Step 0 put basket: all. Step 1 exit(sally):
# all. Step 2 exit(bob): anne, bob. Steps 3-4 anne alone: box. Step 5 enter(bob): anne, bob;
# closed places, empty hands. Step 6 announce(anne,at(marble,box)): witnesses anne, bob;
# listeners: bob -> [bob], [anne,bob] at(marble,box). n = 7.
agents: [sally, anne, bob]
rooms: [room]
places:
  basket: {room: room, open: false}
  box: {room: room, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room, bob: room}
  held: {marble: sally}
events:
  - "put(sally, marble, basket)"
  - "exit(sally, room)"
  - "exit(bob, room)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "enter(bob, room)"
  - "announce(anne, at(marble, box))"
queries:
  - query: "believes(bob, at(marble, P))"
    expect: [{P: box}]
  - query: "believes(bob, at(marble, P)) @ 6"
    expect: [{P: basket}]
  - query: "believes(anne, believes(bob, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "false_belief(bob, marble)"
    expect: no
  - query: "believes(sally, believes(bob, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(bob, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "at(marble, P) @ 2"
    expect: [{P: basket}]
