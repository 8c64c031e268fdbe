% world.lp -- the real world: event preconditions, effects and inertia.
%
% Defines:   time/1, key/2, value/3, holds/2, final_holds/1, ok/2, failed/3, effect/3, mentions/3,
%            room_of/3, on_place_here/3, within_reach/3, place_here/3
% Reads:     horizon/1, agent/1, object/1, place/1, room/1, in_room/2, init/1, happens/2,
%            init_believes/2 (for the values it mentions)
% Constants: none
% Paper:     Sec. III (object states s_t, held-by); event effects and preconditions are our extension
% Tested by: tests/rules/test_world.py
%
% Every key always has exactly one value (an agent in no room is `out(A)`), so each
% precondition is checked by a positive rule and its failure by another: the world is
% computed by the grounder alone, step by step, with no negation through time.

#defined init/1.
#defined happens/2.
#defined init_believes/2.

% --- time points 0..N --------------------------------------------------------
time(0..N) :- horizon(N).

% --- keys: each fluent has one key; a key has exactly one value at a time -----
key(at(O,P), loc(O)) :- object(O), place(P).
key(held(O,A), loc(O)) :- object(O), agent(A).
key(in(A,R), room(A)) :- agent(A), room(R).
key(out(A), room(A)) :- agent(A).
key(val(O,K,V), val(O,K)) :- value(O,K,V).

% Mutable values are those the scenario mentions: initial ones and those set later.
value(O,K,V) :- init(val(O,K,V)).
value(O,K,V) :- happens(set(A,O,K,V),T).
value(O,K,V) :- happens(tell(_,_,val(O,K,V)),_).
value(O,K,V) :- happens(announce(_,val(O,K,V)),_).
value(O,K,V) :- init_believes(_,val(O,K,V)).

% --- the initial state: an agent not placed in a room is in no room -----------
holds(F,0) :- init(F).
placed(A) :- init(in(A,R)).
holds(out(A),0) :- agent(A), not placed(A).

% --- where things are at T (only for the agents and objects events name) --------
room_of(A,R,T) :- holds(in(A,R),T).
asks(A,O,T) :- happens(take(A,O),T).
asks(A,O,T) :- happens(move(A,O,P),T).
asks(A,O1,T) :- happens(swap(A,O1,O2),T).
asks(A,O2,T) :- happens(swap(A,O1,O2),T).
asks(A,O,T) :- happens(set(A,O,K,V),T).
asks(A,O,T) :- happens(peek(A,O),T), object(O).
asks(A,O,T) :- happens(reach(A,O),T).
asks_place(A,P,T) :- happens(put(A,O,P),T).
asks_place(A,P,T) :- happens(move(A,O,P),T).
asks_place(A,P,T) :- happens(peek(A,P),T), place(P).
% O is at a place in A's room (positive), or provably not (the complement).
on_place_here(A,O,T) :- asks(A,O,T), holds(in(A,R),T), holds(at(O,P),T), in_room(P,R).
off_place_here(A,O,T) :- asks(A,O,T), holds(out(A),T).
off_place_here(A,O,T) :- asks(A,O,T), holds(in(A,R),T), holds(at(O,P),T), not in_room(P,R).
off_place_here(A,O,T) :- asks(A,O,T), holds(held(O,B),T).
% Within reach: at a place in A's room, or in A's hands.
within_reach(A,O,T) :- on_place_here(A,O,T).
within_reach(A,O,T) :- asks(A,O,T), holds(held(O,A),T).
not_held_by(A,O,T) :- asks(A,O,T), holds(at(O,P),T).
not_held_by(A,O,T) :- asks(A,O,T), holds(held(O,B),T), B != A.
out_of_reach(A,O,T) :- off_place_here(A,O,T), not_held_by(A,O,T).
% A place in A's room, or provably not.
place_here(A,P,T) :- asks_place(A,P,T), holds(in(A,R),T), in_room(P,R).
place_elsewhere(A,P,T) :- asks_place(A,P,T), holds(out(A),T).
place_elsewhere(A,P,T) :- asks_place(A,P,T), holds(in(A,R),T), not in_room(P,R).

% --- preconditions: ok/2 and failed/3 are complementary for every event --------
ok(enter(A,R),T) :- happens(enter(A,R),T), holds(out(A),T).
ok(enter(A,R),T) :- happens(enter(A,R),T), holds(in(A,R0),T), R0 != R.
failed(enter(A,R),T,already_in(A,R)) :- happens(enter(A,R),T), holds(in(A,R),T).
ok(exit(A,R),T) :- happens(exit(A,R),T), holds(in(A,R),T).
failed(exit(A,R),T,not_in(A,R)) :- happens(exit(A,R),T), holds(out(A),T).
failed(exit(A,R),T,not_in(A,R)) :- happens(exit(A,R),T), holds(in(A,R0),T), R0 != R.
ok(take(A,O),T) :- happens(take(A,O),T), on_place_here(A,O,T).
failed(take(A,O),T,out_of_reach(O)) :- happens(take(A,O),T), off_place_here(A,O,T).
ok(put(A,O,P),T) :- happens(put(A,O,P),T), holds(held(O,A),T), place_here(A,P,T).
failed(put(A,O,P),T,not_holding(O)) :- happens(put(A,O,P),T), holds(at(O,Q),T).
failed(put(A,O,P),T,not_holding(O)) :- happens(put(A,O,P),T), holds(held(O,B),T), B != A.
failed(put(A,O,P),T,place_elsewhere(P)) :- happens(put(A,O,P),T), place_elsewhere(A,P,T).
ok(move(A,O,P),T) :- happens(move(A,O,P),T), within_reach(A,O,T), place_here(A,P,T).
failed(move(A,O,P),T,out_of_reach(O)) :- happens(move(A,O,P),T), out_of_reach(A,O,T).
failed(move(A,O,P),T,place_elsewhere(P)) :- happens(move(A,O,P),T), place_elsewhere(A,P,T).
ok(swap(A,O1,O2),T) :- happens(swap(A,O1,O2),T), O1 != O2, on_place_here(A,O1,T), on_place_here(A,O2,T).
failed(swap(A,O,O),T,same_object(O)) :- happens(swap(A,O,O),T).
failed(swap(A,O1,O2),T,out_of_reach(O1)) :- happens(swap(A,O1,O2),T), off_place_here(A,O1,T).
failed(swap(A,O1,O2),T,out_of_reach(O2)) :- happens(swap(A,O1,O2),T), off_place_here(A,O2,T).
ok(set(A,O,K,V),T) :- happens(set(A,O,K,V),T), within_reach(A,O,T).
failed(set(A,O,K,V),T,out_of_reach(O)) :- happens(set(A,O,K,V),T), out_of_reach(A,O,T).
ok(peek(A,X),T) :- happens(peek(A,X),T), place_here(A,X,T).
failed(peek(A,X),T,place_elsewhere(X)) :- happens(peek(A,X),T), place_elsewhere(A,X,T).
ok(peek(A,X),T) :- happens(peek(A,X),T), within_reach(A,X,T).
failed(peek(A,X),T,out_of_reach(X)) :- happens(peek(A,X),T), out_of_reach(A,X,T).
ok(reach(A,O),T) :- happens(reach(A,O),T), within_reach(A,O,T).
failed(reach(A,O),T,out_of_reach(O)) :- happens(reach(A,O),T), out_of_reach(A,O,T).
ok(announce(A,F),T) :- happens(announce(A,F),T), room_of(A,R,T).
failed(announce(A,F),T,not_in_a_room(A)) :- happens(announce(A,F),T), holds(out(A),T).
ok(tell(A,B,F),T) :- happens(tell(A,B,F),T).
ok(reveal(P),T) :- happens(reveal(P),T).

% --- effects of events that did not fail ---------------------------------------
effect(enter(A,R),in(A,R),T) :- ok(enter(A,R),T).
effect(exit(A,R),out(A),T) :- ok(exit(A,R),T).
effect(take(A,O),held(O,A),T) :- ok(take(A,O),T).
effect(put(A,O,P),at(O,P),T) :- ok(put(A,O,P),T).
effect(move(A,O,P),at(O,P),T) :- ok(move(A,O,P),T).
effect(swap(A,O1,O2),at(O1,P2),T) :- ok(swap(A,O1,O2),T), holds(at(O2,P2),T).
effect(swap(A,O1,O2),at(O2,P1),T) :- ok(swap(A,O1,O2),T), holds(at(O1,P1),T).
effect(set(A,O,K,V),val(O,K,V),T) :- ok(set(A,O,K,V),T).

% --- inertia: one rule for every fluent, guarded by its key ---------------------
% A key keeps its value at step T unless an event of T that mentions it succeeds.
mentions(enter(A,R),room(A),T) :- happens(enter(A,R),T).
mentions(exit(A,R),room(A),T) :- happens(exit(A,R),T).
mentions(take(A,O),loc(O),T) :- happens(take(A,O),T).
mentions(put(A,O,P),loc(O),T) :- happens(put(A,O,P),T).
mentions(move(A,O,P),loc(O),T) :- happens(move(A,O,P),T).
mentions(swap(A,O1,O2),loc(O1),T) :- happens(swap(A,O1,O2),T).
mentions(swap(A,O1,O2),loc(O2),T) :- happens(swap(A,O1,O2),T).
mentions(set(A,O,K,V),val(O,K),T) :- happens(set(A,O,K,V),T).
mentioned(K,T) :- mentions(E,K,T).
holds(F,T+1) :- effect(E,F,T).
% The state at the last time point, handed to the next window of a long scenario.
final_holds(F) :- horizon(N), holds(F,N).
holds(F,T+1) :- holds(F,T), key(F,K), not mentioned(K,T), time(T+1).
% A key mentioned at T keeps its value when every event mentioning it failed: checked
% directly when one event mentions it (the usual case), else over all of them.
mentions_count(K,T,N) :- mentioned(K,T), N = #count{ E : mentions(E,K,T) }.
kept(K,T) :- mentions_count(K,T,1), mentions(E,K,T), failed(E,T,W).
kept(K,T) :- mentions_count(K,T,N), N > 1, failed(E,T,_) : mentions(E,K,T).
holds(F,T+1) :- kept(K,T), holds(F,T), key(F,K), time(T+1).
