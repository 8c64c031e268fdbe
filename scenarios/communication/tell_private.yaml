name: private telling (the wrong person is told)
description: >
  Sally and Bob see the marble put in the basket and go out to the hall. Anne moves it to the
  box and phones Bob (a private tell). Sally, standing next to Bob, does not hear it and keeps
  her false belief; she also thinks Bob still believes the basket.
  Control: tell_private_control.yaml (Anne tells Sally instead).
# Derivation. t=0: all in the room; look-around: Sally's hands -> every chain held(marble,sally).
# Step 0 put: all -> at(marble,basket). Step 1 exit(sally): all. Step 2 exit(bob): anne, bob.
# Step 3 enter(sally,hall): sally. Step 4 enter(bob,hall): bob, sally. Steps 5-6 anne alone:
# marble to the box. Step 7 tell(anne,bob,at(marble,box)): private, anne and bob witness; bob
# listens -> [bob], [anne,bob] at(marble,box). Chains containing sally did not witness. n = 8.
agents: [sally, anne, bob]
rooms: [room, hall]
places:
  basket: {room: room, open: false}
  box: {room: room, open: false}
  bench: {room: hall, open: true}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room, bob: room}
  held: {marble: sally}
events:
  - "put(sally, marble, basket)"
  - "exit(sally, room)"
  - "exit(bob, room)"
  - "enter(sally, hall)"
  - "enter(bob, hall)"
  - "take(anne, marble)"
  - "put(anne, marble, box)"
  - "tell(anne, bob, at(marble, box))"
queries:
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "believes(bob, at(marble, P))"
    expect: [{P: box}]
  - query: "believes(bob, at(marble, P)) @ 7"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: basket}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "false_belief(bob, marble)"
    expect: no
  - query: "false_belief(bob, marble) @ 7"
    expect: yes
  - query: "believes(sally, believes(bob, at(marble, P)))"    # the tell was private
    expect: [{P: basket}]
  - query: "believes(anne, believes(bob, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(bob, believes(sally, at(marble, P)))"
    expect: [{P: basket}]
  - query: "believes(sally, in(bob, R))"
    expect: [{R: hall}]
