name: a reveal the owner does not see (blind wins over saw)
description: >
  Back in the room, Sally looks away while the narrator shows both containers: the rule file
  names her in both saw/3 and blind/3 for each reveal, and blind wins, so she does not witness
  the reveals and observes nothing. She keeps her false belief; Anne sees the basket.
  Control: blind_reveal_control.yaml (saw facts only).
# Derivation. t=0: every chain held(marble,sally). Step 0 put box: both. Step 1 exit(sally).
# Step 2 move(anne,marble,basket): anne alone. Step 3 enter(sally): closed places. Step 4
# reveal(box), reveal(basket): witnesses anne only (sally blind wins over saw) -> only chains of
# anne alone observe: [anne] confirms the marble in the basket. [sally], [anne,sally] observe
# nothing. n = 5.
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
  - {t: 3, event: "enter(sally, room)"}
  - {t: 4, event: "reveal(box)"}
  - {t: 4, event: "reveal(basket)"}
rules: [blind_reveal_hooks.lp]
queries:
  - query: "at(marble, P)"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(anne, at(marble, P))"
    expect: [{P: basket}]
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P)) @ 4"
    expect: [{P: box}]
