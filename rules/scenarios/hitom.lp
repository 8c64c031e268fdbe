% hitom.lp -- Hi-ToM's stated assumptions (note.txt of He et al., Findings of EMNLP 2023), on top of the core.
%
% Defines:   open/1 (every place), distrust/3, hitom_claim/1, hitom_exit/3, hitom_before/2,
%            hitom_last_exit/2, hitom_chapter/3, hitom_left/3
% Reads:     place/1, happens/2 (enter/2, exit/2, tell/3, announce/2 events)
% Constants: none
% Paper:     extension: benchmark conventions, documented in docs/benchmarks.md
% Tested by: tests/stories/test_benchmark_rules.py, tests/stories/test_hitom_differential.py,
%            tests/stories/test_golden.py
%
% Loaded by `beliefkb hitom` unless --strict. The note's other assumptions are the core's
% defaults: witnessing by co-presence until one exits (1), beliefs about others from shared
% presence or communication only (2), claims leave the speaker's belief unchanged (3),
% private tells heard by the listener alone and public claims by everyone present (4).

#defined happens/2.

% --- H1: containers are not enclosed --------------------------------------------
% The generator gives everyone who enters a room the container of every object in it.
open(P) :- place(P).

% --- H2: trust by exit order ("an agent tends to trust an agent that exited the room later
% than himself; the exit order is known to all agents") -----------------------------
hitom_claim(T) :- happens(announce(_,_),T).
hitom_claim(T) :- happens(tell(_,_,_),T).
% Explicit exits from a chapter's room (the waiting room ends a chapter and is never left).
hitom_exit(A,R,T) :- happens(exit(A,R),T), R != waiting_room.
% The chapter a claim refers to: the last exit before it, its room, and the last entry into
% that room before that exit (the chapter's start).
hitom_before(T,T1) :- hitom_claim(T), hitom_exit(_,_,T1), T1 < T.
hitom_last_exit(T,TE) :- hitom_claim(T), hitom_before(T,_), TE = #max{ T1 : hitom_before(T,T1) }.
hitom_chapter(T,R,TS) :- hitom_last_exit(T,TE), hitom_exit(_,R,TE),
                         TS = #max{ T0 : happens(enter(_,R),T0), T0 < TE }.
% When each agent of that chapter left its room.
hitom_left(T,A,TA) :- hitom_chapter(T,R,TS), hitom_last_exit(T,TE), happens(exit(A,R),TA),
                      TS < TA, TA <= TE.
% Listener B distrusts speaker A when A left the chapter's room before B did; one who was
% not in the chapter (or left later) is trusted.
distrust(B,A,T) :- hitom_left(T,B,TB), hitom_left(T,A,TA), TA < TB.
