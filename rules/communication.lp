% communication.lp -- private tells and public announcements change the listener's belief.
%
% Defines:   speaker/2, listener/3, heard/4
% Reads:     world.lp, perception.lp (all_witness/3, chain_last/2, bchain/1);
%            optional: distrust/3 (Listener, Speaker, step)
% Constants: none
% Paper:     extension (the paper's conclusion names communication as future work)
% Tested by: tests/rules/test_communication.py
%
% A chain hears a claim when every agent of the chain witnessed it (a private tell is
% witnessed by speaker and listener only) and the chain's last agent is a listener who
% does not distrust the speaker. The speaker's own beliefs do not change. heard/4 is derived
% for representative chains (bchain/1) only: belief.lp shares their beliefs with the others.

#defined distrust/3.

speaker(tell(A,B,F),A) :- happens(tell(A,B,F),_).
speaker(announce(A,F),A) :- happens(announce(A,F),_).
claim(tell(A,B,F),F) :- happens(tell(A,B,F),_).
claim(announce(A,F),F) :- happens(announce(A,F),_).
% The one listener of a private tell; every other witness of an announcement.
listener(tell(A,B,F),B,T) :- ok(tell(A,B,F),T), A != B.
listener(announce(A,F),L,T) :- ok(announce(A,F),T), witnesses(L,announce(A,F),T), L != A.

heard(C,F,T,heard(E,S,T)) :- all_witness(C,E,T), bchain(C), claim(E,F), speaker(E,S),
                            chain_last(C,L), listener(E,L,T), not distrust(L,S,T).
