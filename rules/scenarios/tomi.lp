% tomi.lp -- ToMi's labelling conventions (the generator of Le et al., EMNLP 2019), on top of the core.
%
% Defines:   open/1 (every place), tomi_pair/3, tomi_late/2, also_observes/3 (at the horizon)
% Reads:     place/1, in_room/2, agent/1, happens/2, horizon/1; chain/1 (perception.lp)
% Constants: none
% Paper:     extension: benchmark conventions, documented in docs/benchmarks.md
% Tested by: tests/stories/test_benchmark_rules.py, tests/stories/test_tomi_differential.py,
%            tests/stories/test_golden.py
%
% Loaded by `beliefkb tomi` unless --strict. Neither rule is perceptual access as the core
% defines it; both restate how ToMi's generator computed its labels.

#defined happens/2.

% --- T1: containers are not enclosed --------------------------------------------
% The generator gives whoever enters a room the container of every object in it (and the
% pairs present then see each other see it): every container's contents are seen.
open(P) :- place(P).

% --- T2: late entries make the two agents' beliefs about each other the last state ------
% A two-agent chain [A,B], A and B distinct.
tomi_pair(c(A,c(B,nil)),A,B) :- chain(c(A,c(B,nil))), agent(A), agent(B), A != B.
% Someone other than A and B (ToMi's third agent) entered room R, at any point of the story:
% the generator applies that entrance after the whole story, with A and B as observers.
tomi_late(C,R) :- tomi_pair(C,A,B), happens(enter(A2,R),_), agent(A2), A2 != A, A2 != B.
% Someone entered R after the object was moved into one of R's containers: the generator
% records the returning agent's entrance with the mover as observer, even if the mover left.
tomi_late(C,R) :- tomi_pair(C,_,_), happens(enter(_,R),T), happens(move(_,_,P),TM),
                  in_room(P,R), TM < T.
% Such a chain sees every container of R at the last time point.
also_observes(C,P,T) :- tomi_late(C,R), in_room(P,R), horizon(T).
