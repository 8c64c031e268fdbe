% helping.lp -- which object to hand to someone who reaches for one.
%
% Defines:   target/3, intended/4, wants/4, suitable/3, should_give/3, help_dist/4, final_reach/2
% Reads:     world.lp, perception.lp (lookalike/2), belief.lp (believes/3 via need/2);
%            optional: pos/3 (integer place coordinates), carried_reach/2 (the latest reach
%            before this window of a long scenario)
% Constants: none
% Paper:     Sec. V-D, the helping task (Fig. 5): if the recipient holds a false belief about
%            what they reach for, hand over another suitable object, the closest one
% Tested by: tests/rules/test_helping.py

#defined pos/3.
#defined carried_reach/2.

% --- what A reaches for: the latest reach before T -------------------------------
reach_step(A,T,S) :- need(c(A,nil),T), agent(A), S = #max{ S2 : ok(reach(A,_),S2), S2 <= T },
                     S >= 0.
target(A,X,T) :- reach_step(A,T,S), ok(reach(A,X),S).
% A reach from before this window of a long scenario (handed over as carried_reach/2).
reached_here(A,T) :- reach_step(A,T,_).
target(A,X,T) :- need(c(A,nil),T), carried_reach(A,X), not reached_here(A,T).
% The latest reach at the last time point, handed to the next window.
final_reach(A,X) :- agent(A), horizon(N), S = #max{ S2 : ok(reach(A,_),S2) }, S >= 0,
                    ok(reach(A,X),S), S < N.
final_reach(A,X) :- carried_reach(A,X), not reached_in_window(A).
reached_in_window(A) :- ok(reach(A,_),_).

% --- what A takes it for: X, or a look-alike A believes stands where X is ----------
site(O,X,T) :- target(_,O,T), holds(at(O,X),T).
site(O,X,T) :- target(_,O,T), holds(held(O,X),T).
believed_at(A,O,X,T) :- target(A,_,T), believes(c(A,nil),at(O,X),T).
believed_at(A,O,X,T) :- target(A,_,T), believes(c(A,nil),held(O,X),T).
knows_target(A,X,T) :- target(A,X,T), site(X,S,T), believed_at(A,X,S,T).
mistaken_for(A,X,O,T) :- target(A,X,T), not knows_target(A,X,T), site(X,S,T),
                         believed_at(A,O,S,T), lookalike(O,X), O != X.
taken_for(A,X,T) :- mistaken_for(A,X,_,T).
intended(A,X,I,T) :- taken_for(A,X,T), I = #min{ O : mistaken_for(A,X,O,T) }.
intended(A,X,X,T) :- target(A,X,T), not taken_for(A,X,T).

% --- what A wants: the intended object's look, and the state A believes it has ----
wants(A,K,V,T) :- intended(A,_,I,T), believes(c(A,nil),val(I,K,V),T).
lacks(A,Y,T) :- intended(A,_,I,T), lookalike(Y,I), wants(A,K,V,T), not holds(val(Y,K,V),T).
suitable(A,Y,T) :- intended(A,_,I,T), lookalike(Y,I), holds(at(Y,_),T), not lacks(A,Y,T).

% --- the answer: X if suitable, else the suitable object closest to X -------------
should_give(A,X,T) :- target(A,X,T), suitable(A,X,T).
place_dist(P,Q,(X1-X2)*(X1-X2)+(Y1-Y2)*(Y1-Y2)) :- pos(P,X1,Y1), pos(Q,X2,Y2).
has_pos(P) :- pos(P,_,_).
place_dist(P,P,0) :- place(P), not has_pos(P).
place_dist(P,Q,1) :- in_room(P,R), in_room(Q,R), P != Q, not both_pos(P,Q).
place_dist(P,Q,2) :- in_room(P,R1), in_room(Q,R2), R1 != R2, not both_pos(P,Q).
both_pos(P,Q) :- has_pos(P), has_pos(Q), place(P), place(Q).
from_place(A,P0,T) :- target(A,X,T), not suitable(A,X,T), holds(at(X,P0),T).
help_dist(A,Y,D,T) :- from_place(A,P0,T), suitable(A,Y,T), holds(at(Y,P),T), place_dist(P0,P,D).
% A held X stands in its holder's room: 1 to a place there, 2 elsewhere (or if nowhere).
from_room(A,R,T) :- target(A,X,T), not suitable(A,X,T), holds(held(X,B),T), room_of(B,R,T).
help_dist(A,Y,1,T) :- from_room(A,R,T), suitable(A,Y,T), holds(at(Y,P),T), in_room(P,R).
help_dist(A,Y,2,T) :- target(A,X,T), not suitable(A,X,T), not from_place(A,_,T), suitable(A,Y,T),
                      holds(at(Y,P),T), in_room(P,R), not from_room(A,R,T).
best_dist(A,D,T) :- help_dist(A,_,_,T), D = #min{ D2 : help_dist(A,_,D2,T) }.
should_give(A,Y,T) :- best_dist(A,D,T), Y = #min{ Y2 : help_dist(A,Y2,D,T) }.
