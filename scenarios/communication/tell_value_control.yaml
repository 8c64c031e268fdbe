name: told the true state
description: >
  As tell_value.yaml, but Anne tells Bob the carton is empty: his belief is true.
# Derivation: step 2 tell(anne,bob,val(carton,content,empty)) -> [bob] empty. n = 3.
agents: [bob, anne]
rooms: [kitchen]
places:
  fridge: {room: kitchen, open: false}
objects:
  carton: {kind: carton, colour: white, content: milk}
initial:
  in: {bob: kitchen, anne: kitchen}
  at: {carton: fridge}
events:
  - "exit(bob, kitchen)"
  - "set(anne, carton, content, empty)"
  - "tell(anne, bob, val(carton, content, empty))"
queries:
  - query: "believes(bob, val(carton, content, V))"
    expect: [{V: empty}]
  - query: "false_belief(bob, carton)"
    expect: no
  - query: "false_belief(bob, carton) @ 2"
    expect: yes
  - query: "believes(anne, believes(bob, val(carton, content, V)))"
    expect: [{V: empty}]
  - query: "val(carton, content, V)"
    expect: [{V: empty}]
