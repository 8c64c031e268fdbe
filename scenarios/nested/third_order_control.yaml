name: third-order belief, control (everyone sees every move)
description: >
  Same moves as third_order.yaml; Carol and Bob leave only after the last one, so every chain,
  of any order, believes the ball is in the drawer.
# Derivation: steps 0-4 witnessed by all three -> every chain at(ball,drawer) from t=5. The
# exits at steps 5-6 change only room beliefs. n = 7.
agents: [anne, bob, carol]
rooms: [room]
places:
  box: {room: room, open: false}
  basket: {room: room, open: false}
  drawer: {room: room, open: false}
objects:
  ball: {kind: ball, colour: green}
initial:
  in: {anne: room, bob: room, carol: room}
  held: {ball: anne}
events:
  - "put(anne, ball, box)"
  - "take(bob, ball)"
  - "put(bob, ball, basket)"
  - "take(anne, ball)"
  - "put(anne, ball, drawer)"
  - "exit(carol, room)"
  - "exit(bob, room)"
queries:
  - query: "believes(carol, at(ball, P))"
    expect: [{P: drawer}]
  - query: "believes(anne, believes(bob, believes(carol, at(ball, P))))"
    expect: [{P: drawer}]
  - query: "believes(carol, believes(bob, believes(anne, at(ball, P))))"
    expect: [{P: drawer}]
  - query: "believes(anne, believes(bob, believes(carol, at(ball, P)))) @ 3"
    expect: [{P: basket}]
  - query: "false_belief(carol, ball)"
    expect: no
  - query: "false_belief(bob, ball)"
    expect: no
  - query: "believes(anne, believes(bob, in(carol, R)))"
    expect: []
  - query: "at(ball, P)"
    expect: [{P: drawer}]
