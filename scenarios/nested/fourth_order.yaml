name: fourth-order false belief
description: >
  Four agents; each move is seen by one agent fewer. Dave leaves first (ball in the box), then
  Carol (after moving it to the basket), then Bob (after moving it to the drawer); Anne moves it
  to the cupboard. Orders one to four each get a different answer.
  Control: fourth_order_control.yaml.
# Derivation. t=0: all four in the room; look-around: Anne's hands -> every chain
# held(ball,anne). Step 0 put box: all. Step 1 exit(dave): all. Steps 2-3 carol's take/put
# basket: anne, bob, carol. Step 4 exit(carol): anne, bob, carol. Steps 5-6 bob's take/put
# drawer: anne, bob. Step 7 exit(bob): anne, bob. Steps 8-9 anne's take/put cupboard: anne.
# A chain believes the last move witnessed by all of its agents. Closed places, no re-entry.
# n = 10.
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
  - "exit(dave, room)"
  - "take(carol, ball)"
  - "put(carol, ball, basket)"
  - "exit(carol, room)"
  - "take(bob, ball)"
  - "put(bob, ball, drawer)"
  - "exit(bob, room)"
  - "take(anne, ball)"
  - "put(anne, ball, cupboard)"
queries:
  - query: "at(ball, P)"
    expect: [{P: cupboard}]
  - query: "believes(anne, at(ball, P))"
    expect: [{P: cupboard}]
  - query: "believes(dave, at(ball, P))"
    expect: [{P: box}]
  - query: "believes(anne, believes(bob, at(ball, P)))"
    expect: [{P: drawer}]
  - query: "believes(anne, believes(bob, believes(carol, at(ball, P))))"
    expect: [{P: basket}]
  - query: "believes(anne, believes(bob, believes(carol, believes(dave, at(ball, P)))))"
    expect: [{P: box}]
  - query: "believes(dave, believes(carol, believes(bob, believes(anne, at(ball, P)))))"
    expect: [{P: box}]
  - query: "believes(bob, believes(anne, believes(bob, believes(anne, at(ball, P)))))"
    expect: [{P: drawer}]
  - query: "believes(carol, believes(anne, believes(carol, believes(bob, at(ball, P)))))"
    expect: [{P: basket}]
  - query: "believes(anne, believes(bob, believes(carol, believes(dave, held(ball, A))))) @ 0"
    expect: [{A: anne}]
  - query: "believes(anne, believes(bob, believes(carol, held(ball, A)))) @ 3"
    expect: [{A: carol}]
  - query: "believes(anne, believes(bob, believes(carol, at(ball, P)))) @ 5"
    expect: [{P: basket}]
  - query: "believes(anne, believes(bob, believes(carol, believes(dave, at(ball, P))))) @ 9"
    expect: [{P: box}]
  - query: "believes(anne, in(dave, R))"
    expect: []
  - query: "believes(anne, in(bob, R)) @ 7"
    expect: [{R: room}]
  - query: "false_belief(carol, ball)"
    expect: yes
  - query: "false_belief(dave, ball)"
    expect: yes
  - query: "false_belief(anne, ball)"
    expect: no
