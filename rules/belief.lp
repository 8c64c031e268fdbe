% belief.lp -- beliefs of any order, by the Principle of Inertia.
%
% Defines:   bpoint/2, snap/2, bsnap/3, bv/4, believes/3, final_bv/3, bwhy/4, kept_lookalike/4,
%            retract/3
% Reads:     world.lp, perception.lp (bchain/1, rep/2, ...); communication.lp (heard/4);
%            optional: init_believes/2 (initial beliefs), need/2 (query demand: chain, time),
%            need_key/3 (demand of one key: chain, key, time), need_raw/2 (need/2 for chains
%            still to normalise), carried/0 (time 0 continues
%            an earlier window: init_believes/2 is the whole belief state, no defaults)
% Constants: none
% Paper:     Sec. III, Eq. (eqn:mindpg) and the Principle of Inertia; nested chains are our extension
% Tested by: tests/rules/test_belief.py
%
% A chain C = [A1,...,Ak] only learns through events and observations that reach all of
% its agents (docs/semantics.md). Its belief points (bpoint/2) are time 0 and the time points
% right after it received information. Beliefs are stored as bv(C,Key,Value,T), the value of
% Key from T on, until the next bv of that key (`unknown` until learnt): a snapshot of every
% location, room and state key at the chain's snapshot points (snap/2: time 0 and the points
% where it observes), and in between only the keys an event or a claim changed. Only the
% observation stage reads earlier beliefs, so only snapshots depend on snapshots; bsnap/3
% finds the snapshot in force at each time, and believes/3 is read off at demanded times.
% All of it is computed for representative chains (bchain/1, perception.lp) only; bv/4,
% bpoint/2, believes/3 and final_bv/3 of another chain are its representative's (rep/2).
#defined need/2.
#defined need_raw/2.
#defined need_key/3.
#defined carried/0.
#defined heard/4.

% --- belief points, snapshot points and the snapshot in force at each time ----------
bpoint(C,0) :- bchain(C).
bpoint(C,T+1) :- all_witness(C,E,T), bchain(C), ok(E,T).
bpoint(C,T+1) :- sees_leave(C,A,T).
bpoint(C,T) :- observing(C,T).
snap(C,0) :- bchain(C).
snap(C,T) :- observing(C,T).
bsnap(C,T,T) :- snap(C,T).
bsnap(C,T+1,J) :- bsnap(C,T,J), time(T+1), not snap(C,T+1).
% The snapshot before an observation at T.
psnap(C,T,J) :- observing(C,T), T > 0, bsnap(C,T-1,J).

% --- stage 0: initial beliefs ---------------------------------------------------
% Every location and room key has a believed value, `unknown` until something is learnt;
% object state is common knowledge at the start, unless the scenario says otherwise.
init_key(C,K) :- init_believes(C,F), bchain(C), key(F,K).
init_mid(C,K,F) :- init_believes(C,F), bchain(C), key(F,K).
init_mid(C,val(O,K),val(O,K,V)) :- bchain(C), init(val(O,K,V)), not init_key(C,val(O,K)), not carried.
init_mid(C,loc(O),unknown) :- bchain(C), object(O), not init_key(C,loc(O)).
init_mid(C,room(A),unknown) :- bchain(C), agent(A), not init_key(C,room(A)).
bv(C,K,V,0) :- init_mid(C,K,V), not observing(C,0).

% --- stage 1: effects of events seen by every agent of the chain ----------------
bsee(C,F,T+1,saw(E,T)) :- all_witness(C,E,T), bchain(C), effect(E,F,T).
sees_key(C,K,T) :- bsee(C,F,T,W), key(F,K).
bclear(C,room(A),T+1) :- sees_leave(C,A,T), not sees_key(C,room(A),T+1).
% --- stage 2: what the chain's last agent was told, unless something was seen ----
left_seen(C,room(A),T+1) :- sees_leave(C,A,T).
bhear(C,F,T+1,Why) :- heard(C,F,T,Why), key(F,K), not sees_key(C,K,T+1), not left_seen(C,K,T+1).
bnew(C,F,T,Why) :- bsee(C,F,T,Why).
bnew(C,F,T,Why) :- bhear(C,F,T,Why).
touched(C,K,T) :- sees_key(C,K,T).
touched(C,K,T) :- bhear(C,F,T,W), key(F,K).
touched(C,K,T) :- bclear(C,K,T).
% Between snapshots a belief changes only by these new values: dk(C,K,J,T) says key K
% changed at T, in the segment of snapshot J; dlast/4 is its last change there.
bv(C,K,F,T) :- bnew(C,F,T,W), key(F,K), not observing(C,T).
bv(C,K,unknown,T) :- bclear(C,K,T), not observing(C,T).
dk(C,K,J,T) :- touched(C,K,T), not observing(C,T), bsnap(C,T,J).
dkey(C,K,J) :- dk(C,K,J,T).
dlast(C,K,J,T) :- dkey(C,K,J), T = #max{ S : dk(C,K,J,S) }.
% Mid beliefs at an observation (before it): the new values, and for keys nothing touched
% then, their last change since the previous snapshot, or else that snapshot's value.
mid(C,K,F,T) :- bnew(C,F,T,W), key(F,K), observing(C,T).
mid(C,K,unknown,T) :- bclear(C,K,T), observing(C,T).
mid(C,K,V,T) :- psnap(C,T,J), dlast(C,K,J,S), bv(C,K,V,S), not touched(C,K,T).
mid(C,K,V,T) :- psnap(C,T,J), bv(C,K,V,J), not dkey(C,K,J), not touched(C,K,T).
mid(C,K,V,0) :- init_mid(C,K,V).

% --- stage 3: observation against the real state --------------------------------
% Every condition below is positive in the beliefs (negation only of facts about the
% world), so the grounder computes beliefs outright, point after point.
site_fluent(at(O,P),O,P) :- key(at(O,P),K).
site_fluent(held(O,A),O,A) :- key(held(O,A),K).
% A location belief whose site the chain now looks at.
looks_at(C,O,X,T) :- obs_site(C,X,T), mid(C,loc(O),F,T), site_fluent(F,O,X).
% Confirmed: the object is there. Kept: a look-alike stands there instead (people see
% appearance, not identity). Retracted: nothing that looks like it is there.
alike_at(X,O,T) :- looked_at(X,T), content(X,Y,T), lookalike(O,Y), object(O).
confirmed(C,O,T) :- looks_at(C,O,X,T), content(X,O,T).
kept_lookalike(C,O,X,T) :- looks_at(C,O,X,T), not content(X,O,T), alike_at(X,O,T).
retract(C,O,T) :- looks_at(C,O,X,T), not alike_at(X,O,T).
% Free: no location belief (unknown, or just retracted). A free object seen at Y is
% learnt there unless the chain keeps a look-alike at Y that is not there (it takes the
% seen object for that one).
free(C,O,T) :- observing(C,T), mid(C,loc(O),unknown,T).
free(C,O,T) :- retract(C,O,T).
seen_at(C,O,Y,T) :- obs_site(C,Y,T), content(Y,O,T).
takes_for(C,O,Y,T) :- free(C,O,T), seen_at(C,O,Y,T), kept_lookalike(C,O2,Y,T), lookalike(O,O2).
not_taken(C,O,O2,Y,T) :- free(C,O,T), seen_at(C,O,Y,T), lookalike(O,O2), O2 != O,
                         mid(C,loc(O2),F,T), not site_fluent(F,O2,Y).
not_taken(C,O,O2,Y,T) :- free(C,O,T), seen_at(C,O,Y,T), lookalike(O,O2), O2 != O, content(Y,O2,T).
learnt(C,O,F,Y,T) :- free(C,O,T), seen_at(C,O,Y,T), site_fluent(F,O,Y),
                     not_taken(C,O,O2,Y,T) : lookalike(O,O2), O2 != O.
unseen(C,O,T) :- free(C,O,T), not seen_obj(C,O,T).
seen_obj(C,O,T) :- seen_at(C,O,Y,T).

% --- beliefs at each snapshot: bv(C,Key,Value,T), Value a fluent or unknown -----------
% Locations, when observing.
bv(C,loc(O),F,T) :- confirmed(C,O,T), mid(C,loc(O),F,T).
bv(C,loc(O),F,T) :- kept_lookalike(C,O,X,T), mid(C,loc(O),F,T).
bv(C,loc(O),F,T) :- observing(C,T), mid(C,loc(O),F,T), site_fluent(F,O,X), not obs_site(C,X,T).
bv(C,loc(O),F,T) :- learnt(C,O,F,Y,T).
bv(C,loc(O),unknown,T) :- unseen(C,O,T).
bv(C,loc(O),unknown,T) :- free(C,O,T), takes_for(C,O,Y,T).
% Room presence, when observing: who is in the looked-at room, and who is not where believed.
looked_room_value(C,in(B,R),T) :- obs_room(C,R,T), agent(B).
seen_in(C,B,R,T) :- obs_room(C,R,T), room_of(B,R,T).
bv(C,room(B),in(B,R),T) :- seen_in(C,B,R,T).
bv(C,room(B),unknown,T) :- mid(C,room(B),in(B,R),T), obs_room(C,R,T), not room_of(B,R,T).
bv(C,room(B),V,T) :- observing(C,T), mid(C,room(B),V,T), not seen_in(C,B,_,T),
                     not looked_room_value(C,V,T).
% State, when observing: a peeked object's values replace the believed ones.
peeked_key(C,val(O,K),T) :- obs_vals(C,O,T), holds(val(O,K,V),T).
bv(C,val(O,K),F,T) :- observing(C,T), mid(C,val(O,K),F,T), not peeked_key(C,val(O,K),T).
bv(C,val(O,K),val(O,K,V),T) :- obs_vals(C,O,T), holds(val(O,K,V),T).

% --- why each belief is held from its point -----------------------------------------
bwhy(C,F,T,Why) :- bnew(C,F,T,Why), key(F,K), bv(C,K,F,T).
bwhy(C,F,T,observed(Y,T)) :- learnt(C,O,F,Y,T).
bwhy(C,in(B,R),T,observed(R,T)) :- seen_in(C,B,R,T), not mid(C,room(B),in(B,R),T).
bwhy(C,val(O,K,V),T,peeked(O,T)) :- obs_vals(C,O,T), holds(val(O,K,V),T), not mid(C,val(O,K),val(O,K,V),T).
bwhy(C,F,0,initial) :- init_mid(C,K,F), bv(C,K,F,0), F != unknown.

% --- beliefs at demanded times (queries, the last time point) ------------------------
% need(C,T) demands every key, need_key(C,K,T) one key (a query about one object or agent).
% At T in the segment of snapshot J: a key's last change at or before T, else J's value.
need(N,T) :- need_raw(C,T), norm(C,N).
kname(K) :- key(F,K).
wantk(R,K,T) :- need(C,T), rep(C,R), kname(K).
wantk(R,K,T) :- need_key(C,K,T), rep(C,R).
wantk(C,K,N) :- bchain(C), horizon(N), kname(K).
want(C,T) :- wantk(C,K,T).
wseg(C,T,J) :- want(C,T), bsnap(C,T,J).
wlast(C,K,T,S) :- wantk(C,K,T), wseg(C,T,J), dkey(C,K,J), S = #max{ S2 : dk(C,K,J,S2), S2 <= T }, S > J.
wchanged(C,K,T) :- wlast(C,K,T,S).
bat(C,K,V,T) :- wlast(C,K,T,S), bv(C,K,V,S).
bat(C,K,V,T) :- wantk(C,K,T), wseg(C,T,J), bv(C,K,V,J), not wchanged(C,K,T).
believes(C,F,T) :- need(C,T), rep(C,R), bat(R,K,F,T), F != unknown.
believes(C,F,T) :- need_key(C,K,T), rep(C,R), bat(R,K,F,T), F != unknown.

% --- the state at the last time point, handed to the next window of a long scenario ---
final_bv(C,K,V) :- horizon(N), rep(C,R), bat(R,K,V,N), V != unknown.

% --- the other chains: their representative's belief points and values -----------------
bpoint(C,T) :- rep(C,R), C != R, bpoint(R,T).
bv(C,K,V,T) :- rep(C,R), C != R, bv(R,K,V,T).
