name: unexpected contents, true-belief control
description: >
  As unexpected_contents.yaml, but the friend also looks into the tube and so believes it holds
  pencils. The child watched the friend look, yet [child, friend] keeps smarties: a peek is
  private to the peeker's one-agent chain (docs/semantics.md, "what they do not model").
# Derivation: as in unexpected_contents.yaml up to t=2. Step 2 peek(friend,tube): [friend]
# observes the tube's val at t=3 -> pencils. [child,friend] is not a one-agent chain: unchanged.
# n = 3.
agents: [child, friend]
rooms: [room]
places:
  table: {room: room, open: true}
objects:
  tube: {kind: tube, colour: blue, pattern: smarties_logo, content: pencils}
initial:
  in: {child: room}
  at: {tube: table}
beliefs:
  - {chain: [child], believe: "val(tube, content, smarties)"}
  - {chain: [friend], believe: "val(tube, content, smarties)"}
  - {chain: [child, friend], believe: "val(tube, content, smarties)"}
events:
  - "peek(child, tube)"
  - "enter(friend, room)"
  - "peek(friend, tube)"
queries:
  - query: "believes(friend, val(tube, content, V))"
    expect: [{V: pencils}]
  - query: "false_belief(friend, tube)"
    expect: no
  - query: "believes(friend, val(tube, content, V)) @ 2"
    expect: [{V: smarties}]
  - query: "false_belief(friend, tube) @ 2"
    expect: yes
  - query: "believes(child, val(tube, content, V))"
    expect: [{V: pencils}]
  - query: "false_belief(child, tube)"
    expect: no
  - query: "believes(child, believes(friend, val(tube, content, V)))"   # peek is private
    expect: [{V: smarties}]
  - query: "val(tube, content, V)"
    expect: [{V: pencils}]
  - query: "at(tube, P)"
    expect: [{P: table}]
