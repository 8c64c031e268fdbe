name: every wanted value must match
description: >
  Cat saw three identical bottles of cold milk: B1 on the counter, B2 on the table (then
  warmed up in front of her), B3 in the fridge. While Cat is out, Eve drinks B1. Cat comes back
  and reaches for B1 wanting cold milk (content and temperature are both state). B2 is closer
  but warm: only B3 has every wanted value. Control: two_properties_control.yaml.
# Derivation. t=0: cat, eve in the kitchen; look-around: counter {b1}, table {b2}; fridge closed.
# Every chain: content milk, temp cold for all. Step 0 set(eve,b2,temp,warm): cat, eve witness.
# Step 1 exit(cat). Step 2 set(eve,b1,content,empty): eve alone. Step 3 enter(cat): kept.
# Step 4 reach(cat,b1). n = 5. should_give: I = b1 (believed at the counter); wanted: clear
# bottle + content milk + temp cold (what cat believes of b1). Suitable: b3 only (b1 empty,
# b2 warm) -> b3, though d2 = 25 against b2's 1.
agents: [cat, eve]
rooms: [kitchen]
places:
  counter: {room: kitchen, open: true, pos: [0, 0]}
  table: {room: kitchen, open: true, pos: [1, 0]}
  fridge: {room: kitchen, open: false, pos: [5, 0]}
objects:
  b1: {kind: bottle, colour: clear, content: milk, temp: cold}
  b2: {kind: bottle, colour: clear, content: milk, temp: cold}
  b3: {kind: bottle, colour: clear, content: milk, temp: cold}
initial:
  in: {cat: kitchen, eve: kitchen}
  at: {b1: counter, b2: table, b3: fridge}
events:
  - "set(eve, b2, temp, warm)"
  - "exit(cat, kitchen)"
  - "set(eve, b1, content, empty)"
  - "enter(cat, kitchen)"
  - "reach(cat, b1)"
queries:
  - query: "believes(cat, val(b1, K, V))"
    expect: [{K: content, V: milk}, {K: temp, V: cold}]
  - query: "believes(cat, val(b2, temp, V))"
    expect: [{V: warm}]
  - query: "false_belief(cat, b1)"
    expect: yes
  - query: "false_belief(cat, b2)"
    expect: no
  - query: "should_give(cat, O)"
    expect: [{O: b3}]
  - query: "val(b1, content, V)"
    expect: [{V: empty}]
  - query: "believes(eve, believes(cat, val(b1, content, V)))"
    expect: [{V: milk}]
  - query: "believes(cat, val(b2, temp, V)) @ 0"
    expect: [{V: cold}]
