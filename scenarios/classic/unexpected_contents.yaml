name: unexpected contents (Smarties tube holding pencils)
description: >
  Perner, Leekam & Wimmer (1987). A Smarties tube on the table really holds pencils; the child
  and her friend both expect Smarties (initial beliefs that differ from reality). The child looks
  inside; the friend, who comes in later, never does and keeps the false belief. The child, who
  did not share her look, still attributes the Smarties belief to the friend.
  True-belief control: unexpected_contents_control.yaml.
# Derivation. Initial val facts are believed by every chain (content = pencils) except where
# `beliefs` overrides the key: [child], [friend] and [child,friend] believe smarties.
# t=0: the child is in the room; look-around of the open table: [child] learns at(tube,table).
# The friend is in no room: no look-around. Step 0 peek(child,tube): [child] observes the tube's
# val at t=1 -> val(tube,content,pencils). Step 1 enter(friend): look-around for every chain of
# child/friend (both now in the room) shows the open table -> at(tube,table) learned by [friend]
# and [child,friend]. Look-around never shows val state, so the friend keeps smarties. n = 2.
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
queries:
  - query: "val(tube, content, V)"
    expect: [{V: pencils}]
  - query: "believes(child, val(tube, content, V)) @ 0"
    expect: [{V: smarties}]
  - query: "false_belief(child, tube) @ 0"
    expect: yes
  - query: "believes(child, val(tube, content, V))"
    expect: [{V: pencils}]
  - query: "false_belief(child, tube)"
    expect: no
  - query: "believes(friend, val(tube, content, V))"
    expect: [{V: smarties}]
  - query: "false_belief(friend, tube)"
    expect: yes
  - query: "believes(child, believes(friend, val(tube, content, V)))"
    expect: [{V: smarties}]
  - query: "believes(friend, at(tube, P)) @ 1"     # friend not yet in the room
    expect: []
  - query: "out(friend) @ 0"                        # absent from `initial.in`: in no room
    expect: yes
  - query: "out(friend)"
    expect: no
  - query: "believes(friend, at(tube, P))"
    expect: [{P: table}]
  - query: "believes(child, at(tube, P)) @ 0"
    expect: [{P: table}]
