name: second-order false belief (Perner & Wimmer's ice-cream van)
description: >
  Perner & Wimmer (1985). John and Mary see the ice-cream van in the park. Mary goes home. John
  sees the van man drive off; the man tells John, and later Mary, privately, that the van is now
  at the church. Both know where the van is, but John does not know that Mary was told: John
  thinks Mary thinks the van is still in the park. Control: ice_cream_van_control.yaml.
# Derivation. t=0: all three in the park; look-around of the open park lot -> every chain over
# {john,mary,man} believes at(van,park_lot). Step 0 exit(mary,park): all witness. Step 1
# enter(mary,home): mary alone. Step 2 take(man,van): man, john -> held(van,man). Step 3
# exit(man,park): man, john. Step 4 enter(man,church), step 5 put(man,van,church_lot): man.
# Step 6 tell(man,john,...): private, man and john witness, john listens -> [john] and
# [man,john] at(van,church_lot). Step 7 tell(man,mary,...): [mary], [man,mary] church_lot.
# [john,mary] needs events witnessed by both: none after step 0 -> park_lot. [mary,john]: mary
# did not witness the take -> park_lot. n = 8.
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
  - "tell(man, mary, at(van, church_lot))"
queries:
  - query: "at(van, P)"
    expect: [{P: church_lot}]
  - query: "believes(john, at(van, P))"
    expect: [{P: church_lot}]
  - query: "believes(mary, at(van, P))"
    expect: [{P: church_lot}]
  - query: "believes(mary, at(van, P)) @ 7"
    expect: [{P: park_lot}]
  - query: "false_belief(mary, van)"
    expect: no
  - query: "false_belief(mary, van) @ 7"
    expect: yes
  - query: "believes(john, held(van, A)) @ 6"
    expect: [{A: man}]
  - query: "believes(john, believes(mary, at(van, P)))"     # the test question
    expect: [{P: park_lot}]
  - query: "believes(mary, believes(john, at(van, P)))"
    expect: [{P: park_lot}]
  - query: "believes(man, believes(mary, at(van, P)))"
    expect: [{P: church_lot}]
  - query: "believes(man, believes(john, at(van, P)))"
    expect: [{P: church_lot}]
  - query: "believes(man, believes(john, believes(mary, at(van, P))))"
    expect: [{P: park_lot}]
