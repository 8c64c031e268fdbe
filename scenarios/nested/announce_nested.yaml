name: a public announcement and third-order chains
description: >
  Anne moves the ball while Bob and Carol are out. Bob comes back and Anne announces where it is;
  Carol comes back only afterwards. Chains whose agents all witnessed the announcement and end
  in a listener are updated; any chain that includes Carol is not.
  Control: announce_nested_control.yaml (Carol is back in time).
# Derivation. t=0: every chain held(ball,anne). Step 0 put box: all. Step 1 exit(bob): all.
# Step 2 exit(carol): anne, carol. Steps 3-4 anne alone: basket. Step 5 enter(bob): anne, bob.
# Step 6 announce(anne,at(ball,basket)): witnesses anne, bob; listener bob -> [bob], [anne,bob],
# [bob,anne,bob], [anne,bob,anne,bob] basket. Step 7 enter(carol): closed places. n = 8.
agents: [anne, bob, carol]
rooms: [room]
places:
  box: {room: room, open: false}
  basket: {room: room, open: false}
objects:
  ball: {kind: ball, colour: green}
initial:
  in: {anne: room, bob: room, carol: room}
  held: {ball: anne}
events:
  - "put(anne, ball, box)"
  - "exit(bob, room)"
  - "exit(carol, room)"
  - "take(anne, ball)"
  - "put(anne, ball, basket)"
  - "enter(bob, room)"
  - "announce(anne, at(ball, basket))"
  - "enter(carol, room)"
queries:
  - query: "believes(bob, at(ball, P))"
    expect: [{P: basket}]
  - query: "believes(carol, at(ball, P))"
    expect: [{P: box}]
  - query: "believes(anne, believes(bob, at(ball, P)))"
    expect: [{P: basket}]
  - query: "believes(bob, believes(anne, believes(bob, at(ball, P))))"
    expect: [{P: basket}]
  - query: "believes(bob, believes(carol, at(ball, P)))"
    expect: [{P: box}]
  - query: "believes(anne, believes(bob, believes(carol, at(ball, P))))"
    expect: [{P: box}]
  - query: "believes(carol, believes(anne, believes(bob, at(ball, P))))"
    expect: [{P: box}]
  - query: "false_belief(carol, ball)"
    expect: yes
  - query: "at(ball, P)"
    expect: [{P: basket}]
  - query: "believes(bob, at(ball, P)) @ 6"
    expect: [{P: box}]
