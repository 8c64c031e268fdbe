# The classic Sally-Anne test (paper Figure 1, left): Sally (h00) puts her marble in the
# closed box and leaves; Anne (h01) moves it to the open basket; Sally comes back.
name: fig1_sally_anne
description: Sally-Anne with a marble, a closed box and an open basket
objects:
  - {name: m00, kind: ball, colour: red, material: ceramic}
  - {name: c00, kind: cup, colour: blue, material: plastic}
  - {name: c01, kind: cup, colour: white, material: ceramic}
  - {name: c02, kind: cup, colour: black, material: paper}
agents: [h00, h01, h02]
initial:
  held: {m00: h00}
  at: {c00: table1, c01: table1, c02: shelf1}
  agents: {h00: room1, h01: room1}
steps:
  - {agent: h00, do: put, object: m00, place: box1}
  - {agent: h00, do: exit, at: 200}
  - {agent: h01, do: move, object: m00, place: basket1, at: 380}
  - {agent: h00, do: enter, room: room1, at: 700}
  - {agent: h00, do: wait, frames: 90}
