name: third-order false belief
description: >
  Anne, Bob and Carol see the ball put in the box. Carol leaves; Bob moves the ball to the
  basket in front of Anne and leaves; Anne moves it to the drawer. Anne thinks Bob thinks Carol
  thinks the ball is in the box. Control: third_order_control.yaml.
# Derivation. t=0: all in the room; look-around: Anne's hands -> every chain held(ball,anne).
# Step 0 put(anne,ball,box): all witness. Step 1 exit(carol). Steps 2-3 take/put by bob: anne,
# bob witness -> chains over {anne,bob} at(ball,basket). Step 4 exit(bob). Steps 5-6 anne alone
# -> [anne] at(ball,drawer). All places closed; no re-entries. n = 7.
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
  - "exit(carol, room)"
  - "take(bob, ball)"
  - "put(bob, ball, basket)"
  - "exit(bob, room)"
  - "take(anne, ball)"
  - "put(anne, ball, drawer)"
queries:
  - query: "at(ball, P)"
    expect: [{P: drawer}]
  - query: "believes(anne, at(ball, P))"
    expect: [{P: drawer}]
  - query: "believes(bob, at(ball, P))"
    expect: [{P: basket}]
  - query: "believes(carol, at(ball, P))"
    expect: [{P: box}]
  - query: "believes(anne, believes(bob, at(ball, P)))"
    expect: [{P: basket}]
  - query: "believes(anne, believes(bob, believes(carol, at(ball, P))))"
    expect: [{P: box}]
  - query: "believes(bob, believes(anne, believes(bob, at(ball, P))))"
    expect: [{P: basket}]
  - query: "believes(carol, believes(bob, believes(anne, at(ball, P))))"
    expect: [{P: box}]
  - query: "believes(anne, believes(carol, believes(bob, at(ball, P))))"
    expect: [{P: box}]
  - query: "believes(anne, believes(bob, believes(carol, held(ball, A)))) @ 0"
    expect: [{A: anne}]
  - query: "believes(anne, believes(bob, believes(carol, at(ball, P)))) @ 1"
    expect: [{P: box}]
  - query: "believes(bob, believes(anne, held(ball, A))) @ 3"
    expect: [{A: bob}]
  - query: "false_belief(bob, ball)"
    expect: yes
  - query: "false_belief(anne, ball)"
    expect: no
