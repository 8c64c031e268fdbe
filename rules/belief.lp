% belief.lp -- beliefs of any order, by the Principle of Inertia.
%
% Defines:   bpoint/2, blast/3, bel/3, believes/3, bwhy/4, kept_lookalike/4
% Reads:     world.lp, perception.lp; communication.lp (heard/4);
%            optional: init_believes/2 (initial beliefs), need/2 (query demand: chain, time)
% Constants: none
% Paper:     Sec. III, Eq. (eqn:mindpg) and the Principle of Inertia; nested chains are our extension
% Tested by: tests/rules/test_belief.py
%
% A chain C = [A1,...,Ak] only learns through events and observations that reach all of
% its agents (docs/semantics.md). Beliefs are stored only at the chain's belief points
% (time 0 and the time points right after it received information), bel(C,F,T);
% between two points they are unchanged, and blast/3 finds the point in force.

#defined need/2.
#defined heard/4.

% --- belief points and the point in force at each time ------------------------
bpoint(C,0) :- chain(C).
bpoint(C,T+1) :- all_witness(C,E,T), ok(E,T).
bpoint(C,T+1) :- sees_leave(C,_,T).
bpoint(C,T) :- observing(C,T).
blast(C,T,T) :- bpoint(C,T).
blast(C,T+1,L) :- blast(C,T,L), time(T+1), not bpoint(C,T+1).
bprev(C,T,L) :- bpoint(C,T), T > 0, blast(C,T-1,L).

% --- stage 0: initial beliefs ---------------------------------------------------
% Object state is common knowledge at the start, unless the scenario says otherwise.
init_key(C,K) :- init_believes(C,F), key(F,K).
mid(C,val(O,K,V),0) :- chain(C), init(val(O,K,V)), not init_key(C,val(O,K)).
mid(C,F,0) :- init_believes(C,F).

% --- stage 1: effects of events seen by every agent of the chain ----------------
bsee(C,F,T+1,saw(E,T)) :- all_witness(C,E,T), effect(E,F,T).
bclear(C,room(A),T+1) :- sees_leave(C,A,T), not sees_key(C,room(A),T+1).
sees_key(C,K,T) :- bsee(C,F,T,_), key(F,K).
% --- stage 2: what the chain's last agent was told, unless something was seen ----
bhear(C,F,T+1,Why) :- heard(C,F,T,Why), key(F,K), not sees_key(C,K,T+1).
bnew(C,F,T,Why) :- bsee(C,F,T,Why).
bnew(C,F,T,Why) :- bhear(C,F,T,Why).
touched(C,K,T) :- bnew(C,F,T,_), key(F,K).
touched(C,K,T) :- bclear(C,K,T).
% Mid beliefs: the new ones, and the carried ones whose key nothing touched.
mid(C,F,T) :- bnew(C,F,T,_).
mid(C,F,T) :- bprev(C,T,L), bel(C,F,L), key(F,K), not touched(C,K,T).

% --- stage 3: observation against the real state --------------------------------
% B = objects of look class L believed at site X; S = those really there.
bat(C,X,O,T) :- obs_site(C,X,T), mid(C,at(O,X),T).
bat(C,X,O,T) :- obs_site(C,X,T), mid(C,held(O,X),T).
group(C,X,L,T) :- bat(C,X,O,T), look(O,L).
group(C,X,L,T) :- obs_site(C,X,T), content(X,O,T), look(O,L).
nb(C,X,L,T,N) :- group(C,X,L,T), N = #count{ O : bat(C,X,O,T), look(O,L) }.
ns(C,X,L,T,N) :- group(C,X,L,T), N = #count{ O : content(X,O,T), look(O,L) }.
% Retract: fewer look-alikes seen than believed; those not really there are dropped.
retract(C,O,T) :- bat(C,X,O,T), look(O,L), nb(C,X,L,T,NB), ns(C,X,L,T,NS), NS < NB,
                  not content(X,O,T).
% A look-alike stands where the chain believes its object: the belief is kept.
kept_lookalike(C,O,X,T) :- bat(C,X,O,T), not content(X,O,T), not retract(C,O,T).
% Learn: seen objects the chain has no location belief about, if no more of them than
% the seen objects its beliefs leave unexplained.
located(C,O,T) :- mid(C,F,T), key(F,loc(O)), not retract(C,O,T).
cand(C,X,O,T) :- obs_site(C,X,T), content(X,O,T), not located(C,O,T).
nkept(C,X,L,T,N) :- group(C,X,L,T), N = #count{ O : bat(C,X,O,T), look(O,L), not retract(C,O,T) }.
ncand(C,X,L,T,N) :- group(C,X,L,T), N = #count{ O : cand(C,X,O,T), look(O,L) }.
learn(C,X,O,T) :- cand(C,X,O,T), look(O,L), ncand(C,X,L,T,NC), ns(C,X,L,T,NS),
                  nkept(C,X,L,T,NK), NC <= NS - NK.
seen(C,at(O,X),T,observed(X,T)) :- learn(C,X,O,T), place(X).
seen(C,held(O,X),T,observed(X,T)) :- learn(C,X,O,T), agent(X).
% Room presence: who is in the observed room, and who is not where believed.
seen(C,in(B,R),T,observed(R,T)) :- obs_room(C,R,T), room_of(B,R,T).
gone(C,room(B),T) :- obs_room(C,R,T), mid(C,in(B,R),T), not room_of(B,R,T).
% A peeked object's state.
seen(C,val(O,K,V),T,peeked(O,T)) :- obs_vals(C,O,T), holds(val(O,K,V),T).
overruled(C,K,T) :- seen(C,F,T,_), key(F,K).
overruled(C,loc(O),T) :- retract(C,O,T).
overruled(C,K,T) :- gone(C,K,T).

% --- beliefs at each point -------------------------------------------------------
bel(C,F,T) :- mid(C,F,T), key(F,K), not overruled(C,K,T).
bel(C,F,T) :- seen(C,F,T,_).
% Why a belief is held from this point: what was seen, heard or observed.
bwhy(C,F,T,Why) :- seen(C,F,T,Why), not mid(C,F,T).
bwhy(C,F,T,Why) :- bnew(C,F,T,Why), bel(C,F,T).
bwhy(C,F,0,initial) :- mid(C,F,0), bel(C,F,0).

% --- beliefs at the times queries ask about ---------------------------------------
believes(C,F,T) :- need(C,T), blast(C,T,L), bel(C,F,L).
