name: a seen departure beats a claim at the same step
description: >
  As implied_exit.yaml without the blind fact: Sally sees Anne leave the kitchen. At the same
  step Tom phones Sally that Anne is in the kitchen. The clearing of room(anne) by the implied
  exit counts as a witnessed effect and wins over the claim: Sally believes nothing about
  Anne's room. Tom's model of Sally, which only got the call, takes the claim.
# Derivation. Step 0: enter(anne,hall) (implied exit(anne,kitchen), witnessed by sally) and
# tell(tom,sally,in(anne,kitchen)) (private: tom, sally). [sally]: stage 1 clears room(anne);
# stage 2's claim about the same key loses -> no belief. [tom,sally]: tom did not witness the
# exit; the tell reached both, last agent sally listens -> in(anne,kitchen). n = 1.
agents: [sally, anne, tom]
rooms: [kitchen, hall]
places:
  hook: {room: kitchen, open: true}
objects:
  key: {kind: key, colour: silver}
initial:
  in: {sally: kitchen, anne: kitchen}
  at: {key: hook}
events:
  - {t: 0, event: "enter(anne, hall)"}
  - {t: 0, event: "tell(tom, sally, in(anne, kitchen))"}
queries:
  - query: "in(anne, R)"
    expect: [{R: hall}]
  - query: "believes(sally, in(anne, R))"
    expect: []
  - query: "believes(sally, out(anne))"
    expect: no
  - query: "believes(tom, believes(sally, in(anne, R)))"
    expect: [{R: kitchen}]
  - query: "believes(sally, in(anne, R)) @ 0"
    expect: [{R: kitchen}]
  - query: "false_belief(sally, key)"
    expect: no
