name: who is still there (room presence on return)
description: >
  Sally leaves Anne in the room with the marble in a closed box. While Sally is out, Anne takes
  the marble and leaves. Back in the room, Sally sees that Anne is no longer there (her belief
  about Anne's room is dropped, not replaced: she does not know where Anne went), but sees
  nothing of the box: her belief about the marble survives and is false.
  Control: who_is_there_control.yaml (the marble was on an open table).
# Derivation. t=0: both in the room; look-around: the box is closed, hands empty -> no location
# belief about the marble; who is in the room: in(sally,room), in(anne,room). Step 0 peek(sally,
# box): [sally] at(marble,box) at 1. Step 1 exit(sally): both -> out(sally). Step 2
# take(anne,marble), step 3 exit(anne,room): nobody else sees. Step 4 enter(sally,room):
# look-around; room presence: anne is believed in the room but absent -> believed nowhere; the
# box is closed -> at(marble,box) kept. n = 5.
agents: [sally, anne]
rooms: [room]
places:
  box: {room: room, open: false}
objects:
  marble: {kind: marble, colour: blue}
initial:
  in: {sally: room, anne: room}
  at: {marble: box}
events:
  - "peek(sally, box)"
  - "exit(sally, room)"
  - "take(anne, marble)"
  - "exit(anne, room)"
  - "enter(sally, room)"
queries:
  - query: "held(marble, A)"
    expect: [{A: anne}]
  - query: "believes(sally, at(marble, P)) @ 0"
    expect: []
  - query: "believes(sally, at(marble, P))"
    expect: [{P: box}]
  - query: "false_belief(sally, marble)"
    expect: yes
  - query: "believes(sally, in(anne, R)) @ 4"
    expect: [{R: room}]
  - query: "believes(sally, in(anne, R))"
    expect: []
  - query: "believes(sally, out(anne))"
    expect: no
  - query: "believes(anne, out(sally)) @ 2"
    expect: yes
  - query: "believes(anne, believes(sally, at(marble, P)))"    # the peek is private
    expect: []
