name: contents revealed while the owner is out
description: >
  Anne moves Sally's marble from the closed box to the closed basket (a single move event); the
  narrator then shows the contents of both containers, but only to those in the room, and Sally
  is out. She comes back to closed containers and keeps her false belief.
  Control: reveal_control.yaml (the reveal happens after Sally is back).
# Derivation. t=0: both in the room; look-around: Sally's hands -> every chain held(marble,sally).
# Step 0 put box: both. Step 1 exit(sally): both -> out(sally). Step 2
# move(anne,marble,basket): anne alone (precondition: basket in her room, marble at a place in
# her room). Step 3: reveal(box) and reveal(basket) at once: every chain all of whose agents are
# in the room at t=3 observes both as if open at t=4; sally is out, so only [anne]: the marble is
# in the basket, as believed -> confirm. Step 4 enter(sally): closed places, empty
# hands. n = 5.
agents: [sally, anne]
rooms: [room]
places:
  box: {room: room, open: false}
  basket: {room: room, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room}
  held: {marble: sally}
events:
  - {t: 0, event: "put(sally, marble, box)"}
  - {t: 1, event: "exit(sally, room)"}
  - {t: 2, event: "move(anne, marble, basket)"}
  - {t: 3, event: "reveal(box)"}
  - {t: 3, event: "reveal(basket)"}
  - {t: 4, event: "enter(sally, room)"}
queries:
  - query: "at(marble, P)"
    expect: [{P: basket}]
  - query: "at(marble, P) @ 2"
    expect: [{P: box}]
  - query: "believes(anne, at(marble, P))"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
