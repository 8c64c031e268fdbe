name: fourth-order belief, control (everyone sees every move)
description: >
  Same four moves as fourth_order.yaml, but the others leave only after the last move: every
  chain up to order four believes the ball is in the cupboard.
# Derivation: steps 0-6 witnessed by all four -> every chain at(ball,cupboard) from t=7. The
# exits at steps 7-9 change only room beliefs. n = 10.
agents: [anne, bob, carol, dave]
rooms: [room]
places:
  box: {room: room, open: false}
  basket: {room: room, open: false}
  drawer: {room: room, open: false}
  cupboard: {room: room, open: false}
objects:
  ball: {kind: ball, colour: green}
initial:
  in: {anne: room, bob: room, carol: room, dave: room}
  held: {ball: anne}
events:
  - "put(anne, ball, box)"
  - "take(carol, ball)"
  - "put(carol, ball, basket)"
  - "take(bob, ball)"
  - "put(bob, ball, drawer)"
  - "take(anne, ball)"
  - "put(anne, ball, cupboard)"
  - "exit(dave, room)"
  - "exit(carol, room)"
  - "exit(bob, room)"
queries:
  - query: "believes(dave, at(ball, P))"
    expect: [{P: cupboard}]
  - query: "believes(anne, believes(bob, believes(carol, believes(dave, at(ball, P)))))"
    expect: [{P: cupboard}]
  - query: "believes(dave, believes(carol, believes(bob, believes(anne, at(ball, P)))))"
    expect: [{P: cupboard}]
  - query: "believes(anne, believes(bob, believes(carol, believes(dave, at(ball, P))))) @ 5"
    expect: [{P: drawer}]
  - query: "false_belief(dave, ball)"
    expect: no
  - query: "false_belief(carol, ball)"
    expect: no
  - query: "at(ball, P)"
    expect: [{P: cupboard}]
