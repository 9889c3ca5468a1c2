% Breadth-first forward STRIPS search for Reknit (tuProlog 3.3.0).
%
% States live in the Java library StripsSearchLibrary and are named here by integer handles. The
% library does what tuProlog is slow at: the visited set (a hash of the canonical state), the
% applicability index over ground actions, successor construction, the next layer and the bounds.
% This theory owns the search control, the goal test and the derived predicates.
%
% Per problem, Java adds:
%   goal(S)            the goal literals, with the state threaded into every fluent test;
%   derived_pre(I, S)  the derived-predicate part of ground action I's precondition;
%   'p$d'(Args..., S)  the rules for derived predicate p, rewritten the same way.
%
% Library predicates:
%   rk_initial(S)           handle of the initial state
%   rk_applicable(S, N)     N = the number of ground actions applicable in S on fluents alone whose
%                           result is not a state already generated; they are remembered, in problem
%                           order, for rk_action/3
%   rk_action(S, K, A)      A = the K-th of those actions (from 0); d(I) still needs derived_pre(I, S)
%   rk_next(S, I, S2)       S2 = result of action I in S if that state is new (it joins the next
%                           layer); fails on a duplicate; S2 = stop once a bound (states, time) is hit
%   rk_take_layer(F, T)     the states generated since the last call are the handles F .. T-1
%   rk_goal(S)              the goal holds in S (used by goal/1 when the goal is ground fluents only)
%   rk_holds(S, A)          ground fluent A is true in S
%   rk_atoms(S, A, L)       L = the true atoms of S with A's predicate (for non-ground tests)
%
% tuProlog runs findall/3, member/2, ->/2 and ;/2 as Prolog code and is slow at them, so the loops
% below are deterministic recursions with first-argument indexing and cuts. They count over integer
% handles rather than walk lists: tuProlog checks occurrences when it matches a clause head (whatever
% its occursCheck flag says), so passing the tail of a long list costs the length of that tail, and a
% loop over a list of n actions or states costs n squared.

rk_fluent(S, A) :- ground(A), !, rk_holds(S, A).
rk_fluent(S, A) :- rk_atoms(S, A, L), member(A, L).

% plan_bfs(+MaxLength, -Result): found(S), exhausted, length_limit, stopped or error(E).
plan_bfs(Max, Result) :-
    catch(search(Max, Found), Error, true),
    outcome(Error, Found, Result).

% (tuProlog 3.3 keeps bindings made before a throw, so the result is bound only after catch/3.)
outcome(Error, _, error(Error)) :- nonvar(Error), !.
outcome(_, Result, Result).

search(Max, Result) :-
    rk_initial(S0),
    start(S0, Max, Result).

start(S0, _, found(S0)) :- goal(S0), !.
start(S0, Max, Result) :- S1 is S0 + 1, layers(S0, S1, 0, Max, Result).

% layers(+From, +To, +Depth, +Max, -Result): the states From .. To-1 form the layer at Depth.
layers(From, To, _, _, exhausted) :- From >= To, !.
layers(_, _, Depth, Max, length_limit) :- Depth >= Max, !.
layers(From, To, Depth, Max, Result) :-
    expand_all(From, To, Outcome),
    after_layer(Outcome, Depth, Max, Result).

after_layer(found(S), _, _, found(S)) :- !.
after_layer(stopped, _, _, stopped) :- !.
after_layer(open, Depth, Max, Result) :-
    rk_take_layer(From, To),
    Depth1 is Depth + 1,
    layers(From, To, Depth1, Max, Result).

% The goal is tested when a state is generated: the first goal state met in a layer, in problem
% order, ends the search, so the plan is a shortest one and always the same one.
expand_all(S, To, open) :- S >= To, !.
expand_all(S, To, Outcome) :-
    rk_applicable(S, N),
    try_all(0, N, S, First),
    more_states(First, S, To, Outcome).

more_states(open, S, To, Outcome) :- !, S1 is S + 1, expand_all(S1, To, Outcome).
more_states(Outcome, _, _, Outcome).

try_all(K, N, _, open) :- K >= N, !.
try_all(K, N, S, Outcome) :-
    rk_action(S, K, A),
    try_one(A, S, First),
    more_actions(First, K, N, S, Outcome).

more_actions(open, K, N, S, Outcome) :- !, K1 is K + 1, try_all(K1, N, S, Outcome).
more_actions(Outcome, _, _, _, Outcome).

try_one(A, S, Outcome) :-
    admissible(A, S, I),
    rk_next(S, I, S2), !,
    judge(S2, Outcome).
try_one(_, _, open).

admissible(d(I), S, I) :- !, derived_pre(I, S).
admissible(I, _, I).

judge(stop, stopped) :- !.
judge(S, found(S)) :- goal(S), !.
judge(_, open).
