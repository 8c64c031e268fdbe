name: a key carried through three rooms and brought back
description: >
  As three_rooms.yaml, but Anne carries the key back and hangs it on the hook in front of Sally:
  Sally's belief is true; Bob never learned anything about the key.
# Derivation. Steps 0-2 as in three_rooms.yaml. Step 3 exit(anne,bedroom): anne, bob -> [bob]
# out(anne). Step 4 enter(anne,kitchen): anne, sally. Step 5 put(anne,key,hook): anne,
# sally -> [sally] at(key,hook). n = 6.
agents: [sally, anne, bob]
rooms: [kitchen, hall, bedroom]
places:
  hook: {room: kitchen, open: true}
  bench: {room: hall, open: true}
  nightstand: {room: bedroom, open: false}
objects:
  key: {kind: key, colour: silver}
initial:
  in: {sally: kitchen, anne: kitchen, bob: bedroom}
  at: {key: hook}
events:
  - "take(anne, key)"
  - "enter(anne, hall)"
  - "enter(anne, bedroom)"
  - "exit(anne, bedroom)"
  - "enter(anne, kitchen)"
  - "put(anne, key, hook)"
queries:
  - query: "at(key, P)"
    expect: [{P: hook}]
  - query: "believes(sally, at(key, P))"
    expect: [{P: hook}]
  - query: "false_belief(sally, key)"
    expect: no
  - query: "believes(sally, held(key, A)) @ 5"
    expect: [{A: anne}]
  - query: "false_belief(sally, key) @ 5"
    expect: no
  - query: "believes(bob, at(key, P))"
    expect: []
  - query: "believes(bob, held(key, A))"
    expect: []
  - query: "false_belief(bob, key)"
    expect: no
  - query: "believes(bob, in(anne, R))"
    expect: []
  - query: "believes(sally, believes(anne, at(key, P)))"
    expect: [{P: hook}]
  - query: "believes(bob, out(anne))"
    expect: yes
