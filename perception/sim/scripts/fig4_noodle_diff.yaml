# Paper Figure 4, bottom: as fig4_noodle_same, but h01's noodle n01 is BLUE;
# back in the room, h00 sees the microwave holds a noodle that is not hers and finds hers
# on the table: no false belief.
name: fig4_noodle_diff
description: cup noodle swapped in the microwave, different colour (no false belief)
objects:
  - {name: n00, kind: noodle, colour: red, material: paper}
  - {name: n01, kind: noodle, colour: blue, material: paper}
  - {name: c00, kind: cup, colour: blue, material: ceramic}
  - {name: c01, kind: cup, colour: white, material: plastic}
  - {name: c02, kind: cup, colour: black, material: ceramic}
agents: [h00, h01, h02]
initial:
  held: {n00: h00, n01: h01}
  at: {c00: table1, c01: table1, c02: counter1}
  agents: {h00: room1}
steps:
  - {agent: h00, do: put, object: n00, place: microwave1}
  - {agent: h00, do: exit}
  - {agent: h01, do: enter, room: room1, at: 320}
  - {agent: h01, do: move, object: n00, place: table1}
  - {agent: h01, do: put, object: n01, place: microwave1}
  - {agent: h01, do: exit}
  - {agent: h00, do: enter, room: room1, at: 1000}
  - {agent: h00, do: wait, frames: 90}
