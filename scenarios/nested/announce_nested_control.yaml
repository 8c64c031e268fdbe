name: a public announcement heard by everyone, third-order chains
description: >
  As announce_nested.yaml, but Carol is back before the announcement: every chain of Bob and
  Carol (with Anne anywhere but last) is updated.
# Derivation. Step 5 enter(bob). Step 6 enter(carol). Step 7 announce: witnesses anne, bob,
# carol; listeners bob, carol -> every chain whose last agent is bob or carol: basket. n = 8.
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
  - "enter(carol, room)"
  - "announce(anne, at(ball, basket))"
queries:
  - query: "believes(carol, at(ball, P))"
    expect: [{P: basket}]
  - query: "believes(bob, believes(carol, at(ball, P)))"
    expect: [{P: basket}]
  - query: "believes(anne, believes(bob, believes(carol, at(ball, P))))"
    expect: [{P: basket}]
  - query: "believes(carol, believes(anne, believes(bob, at(ball, P))))"
    expect: [{P: basket}]
  - query: "believes(anne, believes(bob, believes(carol, at(ball, P)))) @ 7"
    expect: [{P: box}]
  - query: "false_belief(carol, ball)"
    expect: no
  - query: "at(ball, P)"
    expect: [{P: basket}]
