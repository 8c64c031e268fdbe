# Paper Figure 3 (and Figure 1, middle): two visually identical red cups.
# h00 puts red cup c00 on table1 and leaves; h01 puts the identical c01 beside it and leaves;
# h02 carries c00 to room2. When h00 returns, she still believes her cup is on table1.
name: fig3_twin_cups
description: two identical red cups, one carried to room2 while its owner is away
initial:
  held: {c00: h00, c01: h01}
  at: {c04: table1, c08: table1, c11: table1, c02: shelf1, c05: shelf1, c09: shelf1,
       c12: counter1, c03: table2, c06: table2, c10: table2, c07: shelf2, c13: shelf2}
  agents: {h00: room1}
steps:
  - {agent: h00, do: put, object: c00, place: table1}
  - {agent: h01, do: enter, room: room1, at: 60}
  - {agent: h01, do: put, object: c01, place: table1}
  - {agent: h00, do: exit, at: 330}
  - {agent: h01, do: exit, at: 360}
  - {agent: h02, do: enter, room: room1, at: 620}
  - {agent: h02, do: take, object: c00}
  - {agent: h02, do: goto, room: room2}
  - {agent: h02, do: put, object: c00, place: table2}
  - {agent: h00, do: enter, room: room1, at: 1150}
  - {agent: h00, do: wait, frames: 120}
