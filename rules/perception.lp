% perception.lp -- who witnesses each event, and which sites a chain observes when.
%
% Defines:   actor/2, acts/3, event_room/3, witnesses/3, leaves/3, sees_leave/3, lookalike/2, look/2,
%            chain/1, norm/2, chain_agent/2, chain_first/2, chain_last/2, all_witness/3, all_witness_sub/3,
%            shares/2, rep/2, bchain/1, lookaround/3, obs_site/3, obs_room/3, obs_vals/3, observing/2,
%            content/3
% Reads:     world.lp; agent/1, object/1, place/1, room/1, in_room/2, open/1, attr/3;
%            optional: perception_given/0, saw/3, blind/3, query_chain/1, query_raw/1,
%            init_believes/2, also_observes/3 (extra observations: chain, site, time)
% Constants: none
% Paper:     Sec. III, belief parse graph (Eq. eqn:mindpg): an agent keeps what it last observed
% Tested by: tests/rules/test_perception.py
%
% Witnessing is by co-presence unless video supplies `perception_given` and `saw/3`.

#defined perception_given/0.
#defined saw/3.
#defined blind/3.
#defined open/1.
#defined attr/3.
#defined query_chain/1.
#defined query_raw/1.
#defined also_observes/3.
#defined carried/0.
#defined init_believes/2.

% --- the actor of each event (its first argument) -----------------------------
actor(enter(A,R),A) :- happens(enter(A,R),_).
actor(exit(A,R),A) :- happens(exit(A,R),_).
actor(take(A,O),A) :- happens(take(A,O),_).
actor(put(A,O,P),A) :- happens(put(A,O,P),_).
actor(move(A,O,P),A) :- happens(move(A,O,P),_).
actor(swap(A,O1,O2),A) :- happens(swap(A,O1,O2),_).
actor(set(A,O,K,V),A) :- happens(set(A,O,K,V),_).
actor(peek(A,X),A) :- happens(peek(A,X),_).
actor(reach(A,O),A) :- happens(reach(A,O),_).
actor(tell(A,B,F),A) :- happens(tell(A,B,F),_).
actor(announce(A,F),A) :- happens(announce(A,F),_).

% --- where each event is seen from ---------------------------------------------
% Entering is seen from the room entered; leaving (explicitly or by entering elsewhere)
% from the room left; a narrator's reveal from the place's room; other events from the
% actor's room. A private tell is seen from nowhere.
event_room(enter(A,R),R,T) :- happens(enter(A,R),T).
event_room(exit(A,R),R,T) :- happens(exit(A,R),T).
event_room(reveal(P),R,T) :- happens(reveal(P),T), in_room(P,R).
acts(A,E,T) :- happens(E,T), actor(E,A).
event_room(E,R,T) :- acts(A,E,T), room_of(A,R,T), not own_room(E).
own_room(enter(A,R)) :- happens(enter(A,R),_).
own_room(exit(A,R)) :- happens(exit(A,R),_).
own_room(tell(A,B,F)) :- happens(tell(A,B,F),_).
% Entering another room while in one is a departure seen from the room left
% (those there see A go, not where A went).
leaves(A,R0,T) :- ok(enter(A,R),T), room_of(A,R0,T), R0 != R.

% --- witnessing: the actor, and everyone in the event's room ---------------------
default_witness(A,E,T) :- happens(E,T), actor(E,A).
default_witness(B,E,T) :- event_room(E,R,T), room_of(B,R,T).
default_witness(B,tell(A,B,F),T) :- happens(tell(A,B,F),T).
witnesses(A,E,T) :- default_witness(A,E,T), not perception_given, not blind(A,E,T).
witnesses(A,E,T) :- saw(A,E,T), not blind(A,E,T).

% --- appearance: look-alikes share every appearance attribute ------------------
differ(O1,O2) :- attr(O1,K,V), object(O2), not attr(O2,K,V).
differ(O1,O2) :- differ(O2,O1).
lookalike(O1,O2) :- object(O1), object(O2), not differ(O1,O2).
% Each look class is named by its alphabetically first member.
look(O,L) :- object(O), L = #min{ O2 : lookalike(O,O2) }.

% --- chains: [A1,...,Ak] as c(A1,c(A2,...c(Ak,nil))) ----------------------------
chain(c(A,nil)) :- agent(A).
chain(C) :- query_chain(C).
% Chains a query names may repeat an agent in a row ([a,a] is [a]): normalise them.
raw(R) :- raw(c(_,R)), R != nil.
raw(C) :- query_raw(C).
norm(c(A,nil),c(A,nil)) :- raw(c(A,nil)).
norm(c(A,R),N) :- raw(c(A,R)), norm(R,N), N = c(A,_).
norm(c(A,R),c(A,N)) :- raw(c(A,R)), norm(R,N), N = c(B,_), B != A.
chain(N) :- query_raw(C), norm(C,N).
chain(C) :- init_believes(C,_).
sub(C,C) :- chain(C).
sub(C,R) :- sub(C,c(_,R)), R != nil.
chain_agent(C,A) :- sub(C,c(A,_)).
chain_first(c(A,R),A) :- chain(c(A,R)).
chain_last(C,A) :- sub(C,c(A,nil)).

% Every agent of chain C witnessed event E at step T, built from the last agent outwards along
% the chain's suffixes; all_witness_sub/3 does the same for suffixes that are not chains.
sub_chain(R) :- sub(C,R).
other_sub(R) :- sub_chain(R), not chain(R).
all_witness(c(A,nil),E,T) :- chain(c(A,nil)), witnesses(A,E,T).
all_witness(c(A,R),E,T) :- chain(c(A,R)), R != nil, witnesses(A,E,T), all_witness(R,E,T).
all_witness(c(A,R),E,T) :- chain(c(A,R)), R != nil, witnesses(A,E,T), all_witness_sub(R,E,T).
all_witness_sub(c(A,nil),E,T) :- other_sub(c(A,nil)), witnesses(A,E,T).
all_witness_sub(c(A,R),E,T) :- other_sub(c(A,R)), R != nil, witnesses(A,E,T), all_witness(R,E,T).
all_witness_sub(c(A,R),E,T) :- other_sub(c(A,R)), R != nil, witnesses(A,E,T), all_witness_sub(R,E,T).

% The implied exit of an agent entering another room is seen like any event: by default
% from the room left; `saw`/`blind` facts name it as exit(A,R0).
default_witness(B,exit(A,R0),T) :- leaves(A,R0,T), room_of(B,R0,T).

% --- chains the rules treat alike ------------------------------------------------
% Everything a chain learns from reaches it through its set of agents (witnessing, look-around,
% reveal) and its last agent (listening). Chains alike in both, and in the per-chain hooks
% init_believes/2 and also_observes/3, hold the same beliefs at every time: one of them, the
% representative (bchain/1, the least term), is computed and rep(C,R) shares it with the others.
same_last(C1,C2) :- chain_last(C1,L), chain_last(C2,L), C1 != C2.
agents_differ(C1,C2) :- same_last(C1,C2), chain_agent(C1,A), not chain_agent(C2,A).
agents_differ(C1,C2) :- agents_differ(C2,C1).
hooks_differ(C1,C2) :- same_last(C1,C2), init_believes(C1,F), not init_believes(C2,F).
hooks_differ(C1,C2) :- same_last(C1,C2), also_observes(C1,X,T), not also_observes(C2,X,T).
hooks_differ(C1,C2) :- hooks_differ(C2,C1).
shares(C1,C2) :- same_last(C1,C2), not agents_differ(C1,C2), not hooks_differ(C1,C2).
rep(C,R) :- chain(C), R = #min{ C; C2 : shares(C,C2) }.
bchain(R) :- rep(C,R).

% Every agent of C saw A leave room R0 for another room at step T.
sees_leave(C,A,T) :- leaves(A,R0,T), all_witness(C,exit(A,R0),T), bchain(C).

% --- observation ------------------------------------------------------------------
% Observation is computed for representative chains only (bchain/1).
% Look-around: at 0, and after an agent of C enters R with every agent of C then in R.
arrives(A,R,T+1) :- ok(enter(A,R),T).
arrival(R,T) :- arrives(A,R,T).
all_in(c(A,nil),R,T) :- sub_chain(c(A,nil)), arrival(R,T), room_of(A,R,T).
all_in(c(A,C),R,T) :- sub_chain(c(A,C)), C != nil, arrival(R,T), room_of(A,R,T), all_in(C,R,T).
lookaround(C,R,T) :- arrives(A,R,T), chain_agent(C,A), all_in(C,R,T), bchain(C).
lookaround(C,R,0) :- not carried, bchain(C), chain_first(C,A), room_of(A,R,0),
                      room_of(B,R,0) : chain_agent(C,B).
obs_site(C,P,T) :- lookaround(C,R,T), in_room(P,R), open(P).
obs_site(C,B,T) :- lookaround(C,R,T), room_of(B,R,T).
obs_room(C,R,T) :- lookaround(C,R,T).
% Peek: the peeker alone sees into a place, or an object's state.
obs_site(c(A,nil),P,T+1) :- ok(peek(A,P),T), place(P).
obs_vals(c(A,nil),O,T+1) :- ok(peek(A,O),T), object(O).
% Reveal: everyone in the place's room sees into it, together.
obs_site(C,P,T+1) :- ok(reveal(P),T), all_witness(C,reveal(P),T), bchain(C).
% Hook for scenario rule files and video: chain C also observes site X at time point T.
obs_site(C,X,T) :- also_observes(C,X,T), bchain(C).
observing(C,T) :- obs_site(C,X,T).
observing(C,T) :- obs_room(C,R,T).
observing(C,T) :- obs_vals(C,O,T).

% What is really at a site (a place, or an agent's hands) at T, when someone looks.
looked_at(X,T) :- obs_site(C,X,T).
content(X,O,T) :- looked_at(X,T), holds(at(O,X),T).
content(X,O,T) :- looked_at(X,T), holds(held(O,X),T).
