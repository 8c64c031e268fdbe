name: every kind of failing precondition
description: >
  Sally is in the room, Anne in the hall, Tom in no room. Each event below fails its
  precondition (docs/semantics.md, event table) and changes neither the world nor anybody's
  beliefs: an announcement by someone in no room, a peek into a place in another room, setting,
  reaching for, moving and swapping objects in another room, leaving a room one is not in, a
  take by someone in no room, a swap of an object with itself. A failed reach does not count for should_give. A final,
  successful peek shows the episode went on normally. Control: failed_events_control.yaml.
# Derivation. t=0: [sally] look-around of the room: the box is closed -> no location belief;
# [anne] look-around of the hall: shelf {cup} learned. Every chain believes content tea.
# Steps 0-7 fail: announce (tom in no room); peek(sally,shelf) (shelf in the hall);
# set(sally,cup,...) and reach(sally,cup) (cup in the hall); move(sally,marble,shelf) (shelf not
# in her room); swap(sally,marble,cup) (cup not in her room); exit(anne,room) (anne is in the
# hall); take(tom,marble) (tom in no room). Step 8 peek(sally,box): the marble is in the box and
# sally has no belief about its location -> learnt: [sally] at(marble,box). Step 9 swap(anne,cup,cup) fails (O1 = O2). n = 10.
agents: [sally, anne, tom]
rooms: [room, hall]
places:
  box: {room: room, open: false}
  shelf: {room: hall, open: true}
objects:
  marble: {kind: marble, colour: blue}
  cup: {kind: cup, colour: red, content: tea}
initial:
  in: {sally: room, anne: hall}
  at: {marble: box, cup: shelf}
events:
  - "announce(tom, at(marble, shelf))"
  - "peek(sally, shelf)"
  - "set(sally, cup, content, empty)"
  - "reach(sally, cup)"
  - "move(sally, marble, shelf)"
  - "swap(sally, marble, cup)"
  - "exit(anne, room)"
  - "take(tom, marble)"
  - "peek(sally, box)"
  - "swap(anne, cup, cup)"
expect_failures:
  - "announce(tom, at(marble, shelf))"
  - "peek(sally, shelf)"
  - "set(sally, cup, content, empty)"
  - "reach(sally, cup)"
  - "move(sally, marble, shelf)"
  - "swap(sally, marble, cup)"
  - "exit(anne, room)"
  - "take(tom, marble)"
  - "swap(anne, cup, cup)"
queries:
  - query: "at(marble, P)"
    expect: [{P: box}]
  - query: "at(cup, P)"
    expect: [{P: shelf}]
  - query: "val(cup, content, V)"
    expect: [{V: tea}]
  - query: "in(anne, R)"
    expect: [{R: hall}]
  - query: "out(tom)"
    expect: yes
  - query: "believes(sally, val(cup, content, V))"
    expect: [{V: tea}]
  - query: "believes(sally, at(cup, P))"
    expect: []
  - query: "believes(anne, at(cup, P))"
    expect: [{P: shelf}]
  - query: "believes(anne, at(marble, P))"
    expect: []
  - query: "believes(sally, at(marble, P)) @ 8"
    expect: []
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "should_give(sally, O)"
    expect: []
  - query: "false_belief(sally, cup)"
    expect: no
  - query: "believes(sally, believes(anne, val(cup, content, V)))"   # initial vals: common knowledge
    expect: [{V: tea}]
