name: second-order belief, control (John tells Mary himself)
description: >
  As ice_cream_van.yaml up to the man telling John; then John walks to Mary's home and announces
  where the van is. Mary believes it, and John knows she heard it. (The speaker's own chain is
  not updated by what he says: [mary, john] keeps park_lot; see notes on docs/semantics.md.)
# Derivation as in ice_cream_van.yaml up to t=7. Step 7 exit(john,park): john alone. Step 8
# enter(john,home): john, mary witness; look-around for chains of {john,mary} (both in home):
# doorstep empty, empty hands, who is in home. Step 9 announce(john,...): witnesses john, mary;
# listener mary -> [mary], [john,mary] church_lot; [mary,john]: last agent is the speaker, not a
# listener -> unchanged (park_lot, as the take at step 2 was not seen by mary). n = 10.
agents: [john, mary, man]
rooms: [park, church, home]
places:
  park_lot: {room: park, open: true}
  church_lot: {room: church, open: true}
  doorstep: {room: home, open: true}
objects:
  van: {kind: van, colour: white}
initial:
  in: {john: park, mary: park, man: park}
  at: {van: park_lot}
events:
  - "exit(mary, park)"
  - "enter(mary, home)"
  - "take(man, van)"
  - "exit(man, park)"
  - "enter(man, church)"
  - "put(man, van, church_lot)"
  - "tell(man, john, at(van, church_lot))"
  - "exit(john, park)"
  - "enter(john, home)"
  - "announce(john, at(van, church_lot))"
queries:
  - query: "at(van, P)"
    expect: [{P: church_lot}]
  - query: "believes(mary, at(van, P))"
    expect: [{P: church_lot}]
  - query: "false_belief(mary, van)"
    expect: no
  - query: "believes(john, believes(mary, at(van, P)))"
    expect: [{P: church_lot}]
  - query: "believes(john, believes(mary, at(van, P))) @ 9"
    expect: [{P: park_lot}]
  - query: "believes(john, in(mary, R))"
    expect: [{R: home}]
  - query: "believes(mary, believes(john, at(van, P)))"     # speaker's chain not updated
    expect: [{P: park_lot}]
