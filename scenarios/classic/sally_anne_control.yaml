name: classic Sally-Anne, true-belief control
description: >
  Same world as sally_anne.yaml, but Sally watches Anne move the marble and only then goes out
  and comes back: she believes what is real.
# Derivation: t=0 every chain held(marble,sally). Step 0 put, steps 1-2 take/put: witnessed by
# both -> every chain at(marble,box) from t=3. Step 3 exit and step 4 enter change only room
# beliefs. n = 5.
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
  - "exit(sally, room)"
  - "enter(sally, room)"
queries:
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "believes(sally, held(marble, A)) @ 2"
    expect: [{A: anne}]
  - query: "believes(sally, at(marble, P)) @ 1"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: no
  - query: "false_belief(anne, marble)"
    expect: no
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(sally, believes(anne, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(sally, in(sally, R)) @ 4"    # own exit witnessed: no room belief
    expect: []
