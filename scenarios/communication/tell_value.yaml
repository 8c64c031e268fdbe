name: told a state that never was
description: >
  While Bob is out, Anne pours the milk away. Bob phones and asks; Anne tells him the carton now
  holds juice (a value the carton never has). Bob believes what he is told: a false belief about
  the carton's state. Control: tell_value_control.yaml (Anne tells the truth).
# Derivation. t=0: both in the kitchen; the fridge is closed (location unseen); every chain
# believes the initial val content = milk. Step 0 exit(bob): both -> out(bob). Step 1
# set(anne,carton,content,empty): anne alone. Step 2 tell(anne,bob,val(carton,content,juice)):
# anne, bob witness; bob listens -> [bob], [anne,bob] val(carton,content,juice). n = 3.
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
  - "tell(anne, bob, val(carton, content, juice))"
queries:
  - query: "val(carton, content, V)"
    expect: [{V: empty}]
  - query: "believes(bob, val(carton, content, V))"
    expect: [{V: juice}]
  - query: "believes(bob, val(carton, content, V)) @ 2"
    expect: [{V: milk}]
  - query: "false_belief(bob, carton)"
    expect: yes
  - query: "believes(anne, val(carton, content, V))"
    expect: [{V: empty}]
  - query: "believes(anne, believes(bob, val(carton, content, V)))"
    expect: [{V: juice}]
  - query: "believes(bob, at(carton, P))"
    expect: []
