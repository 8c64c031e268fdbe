name: a key carried through three rooms
description: >
  Anne takes the key from the open hook in the kitchen (Sally watching), walks through the hall
  into the bedroom (an enter from another room implies leaving it) and puts the key in the
  closed nightstand in front of Bob, then walks back to the kitchen. Sally believes Anne still
  has the key; Bob knows where it is. Control: three_rooms_control.yaml.
# Derivation. t=0: sally, anne in the kitchen: every chain of them at(key,hook); bob alone in the
# bedroom (nightstand closed: nothing seen). Step 0 take: sally, anne -> held(key,anne). Step 1
# enter(anne,hall): witnessed by anne; the implied exit(anne,kitchen) by sally too -> [sally]
# clears room(anne). Step 2 enter(anne,bedroom): anne, bob witness -> [bob] in(anne,bedroom);
# look-around is anne's (and chains with bob and anne), not [bob]'s. Step 3
# put(anne,key,nightstand): anne, bob -> [bob] at(key,nightstand). Step 4 exit(anne,bedroom):
# anne, bob. Step 5 enter(anne,kitchen): anne, sally -> [sally] in(anne,kitchen); [sally] does
# not look around (she did not enter), so her belief held(key,anne) stays. n = 6.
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
  - "put(anne, key, nightstand)"
  - "exit(anne, bedroom)"
  - "enter(anne, kitchen)"
queries:
  - query: "at(key, P)"
    expect: [{P: nightstand}]
  - query: "in(anne, R) @ 2"
    expect: [{R: hall}]
  - query: "believes(anne, at(key, P))"
    expect: [{P: nightstand}]
  - query: "believes(bob, at(key, P))"
    expect: [{P: nightstand}]
  - query: "false_belief(bob, key)"
    expect: no
  - query: "believes(bob, held(key, A)) @ 3"      # saw Anne come in, did not look at her hands
    expect: []
  - query: "believes(sally, held(key, A))"
    expect: [{A: anne}]
  - query: "believes(sally, at(key, P))"
    expect: []
  - query: "false_belief(sally, key)"
    expect: yes
  - query: "believes(sally, in(anne, R)) @ 2"     # implied exit from the kitchen, witnessed
    expect: []
  - query: "believes(sally, out(anne)) @ 2"       # cleared, not out(anne): she went elsewhere
    expect: no
  - query: "believes(sally, in(anne, R))"
    expect: [{R: kitchen}]
  - query: "believes(bob, in(anne, R)) @ 4"
    expect: [{R: bedroom}]
  - query: "believes(bob, in(anne, R))"
    expect: []
  - query: "believes(bob, believes(anne, at(key, P)))"
    expect: [{P: nightstand}]
  - query: "believes(sally, believes(bob, at(key, P)))"   # never together
    expect: []
