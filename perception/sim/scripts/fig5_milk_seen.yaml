# Paper Figure 5, bottom: as fig5_milk_unseen, but h02 is in the room and watches
# b01 being emptied; reaching for it (to throw it away) is no false belief.
name: fig5_milk_seen
description: milk box emptied while the recipient watches (no false belief)
objects:
  - {name: b00, kind: milk, colour: white, material: paper, content: full}
  - {name: b01, kind: milk, colour: white, material: paper, content: full}
  - {name: c00, kind: cup, colour: red, material: ceramic}
  - {name: c01, kind: cup, colour: blue, material: plastic}
agents: [h00, h01, h02]
initial:
  at: {b00: counter1, b01: table1, c00: table1, c01: shelf1}
  agents: {h00: room1, h02: room1}
steps:
  - {agent: h01, do: enter, room: room1, at: 30}
  - {agent: h01, do: empty, object: b01}
  - {agent: h01, do: exit}
  - {agent: h02, do: reach, object: b01, frames: 40, at: 520}
  - {agent: h00, do: wait, frames: 700}
