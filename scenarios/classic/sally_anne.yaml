name: classic Sally-Anne
description: >
  Baron-Cohen et al. (1985). Sally puts her marble in the basket and leaves; Anne moves it to
  the box; Sally comes back. Both containers are closed, so Sally sees nothing on her return and
  keeps her (now false) belief. True-belief control: sally_anne_control.yaml.
# Derivation (docs/semantics.md). t=0: both in room, look-around shows Sally's hands, so every
# chain believes held(marble,sally). Step 0 put: witnessed by both -> every chain at(marble,basket).
# Step 1 exit: witnessed by both (room left) -> out(sally). Steps 2-3: Anne alone witnesses
# take/put -> only [anne] changes: at(marble,box). Step 4 Sally enters: look-around shows no open
# place and empty hands, so nothing about the marble changes. Horizon n = 5.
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
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "enter(sally, room)"
queries:
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "at(marble, P) @ 1"
    expect: [{P: basket}]
  - query: "held(marble, A) @ 3"
    expect: [{A: anne}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "believes(anne, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "false_belief(anne, marble)"
    expect: no
  - query: "false_belief(sally, marble) @ 2"    # take happens at step 2, effect at 3
    expect: no
  - query: "false_belief(sally, marble) @ 3"
    expect: yes
  - query: "believes(sally, held(marble, A)) @ 0"
    expect: [{A: sally}]
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(sally, believes(anne, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(sally, in(anne, R))"        # look-around on entering shows who is there
    expect: [{R: room}]
  - query: "believes(anne, in(sally, R)) @ 3"     # exit witnessed: Anne believes Sally nowhere
    expect: []
  - query: "believes(anne, out(sally)) @ 3"
    expect: yes
  - query: "out(sally) @ 3"
    expect: yes
  - query: "believes(anne, out(sally))"
    expect: no
  - query: "believes(anne, in(sally, R))"
    expect: [{R: room}]
  - query: "believes(sally, believes(sally, at(marble, P)))"   # [sally, sally] is [sally]
    expect: [{P: basket}]
  - query: "false_belief(A, marble)"
    expect: [{A: sally}]
  - query: "believes(A, at(marble, basket))"
    expect: [{A: sally}]
  - query: "believes(A, at(marble, P))"
    expect: [{A: sally, P: basket}, {A: anne, P: box}]
  - query: "at(O, P)"
    expect: [{O: marble, P: box}]
  - query: "believes(anne, believes(A, at(marble, box)))"   # only anne's own chain
    expect: [{A: anne}]
