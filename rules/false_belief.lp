% false_belief.lp -- an agent believes something about an object that is not so.
%
% Defines:   false_belief/3 (A, O, T), false_about/4 (A, O, F, T)
% Reads:     world.lp, belief.lp (believes/3, on demand through need/2)
% Constants: none
% Paper:     Sec. I and V-D: (false-)belief, whether a belief parse graph matches the true state
% Tested by: tests/rules/test_false_belief.py
%
% Ignorance (no belief about the object) is not a false belief.

about(F,O) :- key(F,loc(O)).
about(F,O) :- key(F,val(O,_)).
false_about(A,O,F,T) :- believes(c(A,nil),F,T), about(F,O), not holds(F,T).
false_belief(A,O,T) :- false_about(A,O,_,T).
