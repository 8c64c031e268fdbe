name: classic Sally-Anne (built-in demo)
description: Sally puts her marble in the basket and leaves; Anne moves it to the box; Sally comes back.
agents: [sally, anne]
places:
  basket: room
  box: room
objects:
  marble: {colour: blue, kind: marble}
initial:
  in: {sally: room, anne: room}
  held: {marble: sally}
events:
  - put(sally, marble, basket)
  - exit(sally, room)
  - take(anne, marble)
  - put(anne, marble, box)
  - enter(sally, room)
queries:
  - query: believes(sally, at(marble, P))
    expect: [{P: basket}]
  - query: at(marble, P)
    expect: [{P: box}]
  - query: believes(anne, believes(sally, at(marble, P)))
    expect: [{P: basket}]
  - query: false_belief(sally, marble)
    expect: yes
  - query: false_belief(anne, marble)
    expect: no
