name: a glance from outside at the new container only
description: >
  While Sally is out, Anne moves the marble from the closed box to the closed basket. Sally
  then sees the basket on a video link (an also_observes/3 fact from a scenario rule file): a
  marble is there, but she believes hers is in the box, so it is not learnt (learning only places
  objects with no believed location). Control: glance_control.yaml (she sees both containers).
# Derivation. t=0: every chain held(marble,sally). Step 0 put box: both. Step 1 exit(sally).
# Steps 2-3 anne alone: basket. At t=4 [sally] observes the basket: the marble there has a
# believed location (box) -> not learnt; nothing is believed at the basket. Step 4
# enter(sally,room): closed places, empty hands. n = 5.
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
  - "put(sally, marble, box)"
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "put(anne, marble, basket)"
  - "enter(sally, room)"
rules: [glance_basket.lp]
queries:
  - query: "at(marble, P)"
    expect: [{P: basket}]
  - query: "believes(sally, at(marble, P)) @ 4"
    expect: [{P: box}]
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(anne, believes(sally, at(marble, P)))"
    expect: [{P: box}]
