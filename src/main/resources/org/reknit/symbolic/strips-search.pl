% Forward STRIPS search for Reknit (tuProlog 3.3.0): breadth-first (the default) or A* with h_max.
%
% States live in the Java library StripsSearchLibrary and are named here by integer handles. The
% library does what tuProlog is slow at: the state store and visited set, applicability, successor
% construction, the next layer, the A* open list with h_max, and the bounds. This theory owns the search
% control (layers, ranges, when to stop), the goal test and the derived predicates.
%
% Per problem, Java adds:
%   goal(S)            the goal literals, with the state threaded into every fluent test;
%   derived_pre(I, S)  the derived-predicate part of ground action I's precondition;
%   'p$d'(Args..., S)  the rules for derived predicate p, rewritten the same way.
%
% Library predicates:
%   rk_initial(S)           handle of the initial state
%   rk_strategy(X)          bfs(E) or astar(E); E = java when no action has a derived precondition (whole
%                           states are expanded in Java), prolog when this theory must judge them
%   rk_expand(F, T, R)      bfs, java: expands the states F .. T-1 in order; R = found(S) (the first goal
%                           state generated, when the goal is ground fluents), open(G0, G1) or stop(G0, G1)
%                           (a bound was hit): G0 .. G1-1 are the states generated that goal/1 must still
%                           test (none when the library tested them)
%   rk_applicable(S, N)     prolog: N = the number of ground actions applicable in S on fluents alone whose
%                           result is worth trying; they are remembered, in problem order, for rk_action/3
%   rk_action(S, K, A)      A = the K-th of those actions (from 0); d(I) still needs derived_pre(I, S)
%   rk_next(S, I, S2)       bfs: S2 = result of action I in S if that state is new (it joins the next
%                           layer); fails on a duplicate; S2 = stop once a bound (states, time) is hit
%   rk_take_layer(F, T)     bfs: the states generated since the last call are the handles F .. T-1
%   rk_astar_steps(R)       astar, java: pops, tests and expands up to 64 states when the goal is ground
%                           fluents (R = found(S), open, exhausted, length_limit or stop), else pops one
%                           (R = test(S)) for goal/1 and rk_expand_astar/2
%   rk_pop(P)               astar, prolog: P = the open state of least f = g + h, or exhausted / length_limit
%   rk_expand_astar(S, R)   astar, java: pushes the successors of S; R = open or stop
%   rk_push(S, I, R)        astar, prolog: pushes the result of action I in S; R = open or stop
%   rk_goal(S)              the goal holds in S (used by goal/1 when the goal is ground fluents only)
%   rk_holds(S, A)          ground fluent A is true in S
%   rk_atoms(S, A, L)       L = the true atoms of S with A's predicate (for non-ground tests)
%
% tuProlog runs findall/3, member/2, ->/2 and ;/2 as Prolog code and is slow at them, so the loops
% below are deterministic recursions with first-argument indexing and cuts, halving their range (see
% range/4). They count over integer handles rather than walk lists: tuProlog checks occurrences when it
% matches a clause head (whatever its occursCheck flag says), so passing the tail of a long list costs the
% length of that tail, and a loop over a list of n actions or states costs n squared.

rk_fluent(S, A) :- ground(A), !, rk_holds(S, A).
rk_fluent(S, A) :- rk_atoms(S, A, L), member(A, L).

% plan(+MaxLength, -Result): found(S), exhausted, length_limit, stopped or error(E).
plan(Max, Result) :-
    catch(search(Max, Found), Error, true),
    outcome(Error, Found, Result).

% (tuProlog 3.3 keeps bindings made before a throw, so the result is bound only after catch/3.)
outcome(Error, _, error(Error)) :- nonvar(Error), !.
outcome(_, Result, Result).

search(Max, Result) :-
    rk_initial(S0),
    rk_strategy(Strategy),
    start(Strategy, S0, Max, Result).

start(bfs(_), S0, _, found(S0)) :- goal(S0), !.
start(bfs(E), S0, Max, Result) :- S1 is S0 + 1, layers(E, S0, S1, 0, Max, Result).
% A* tests the goal when a state is popped; rk_pop/1 also ends the search when the open list is empty
start(astar(E), _, _, Result) :- rounds(astar(E), 1, Outcome), astar_end(Outcome, Result).

% rounds(+Kind, +N, -Outcome): N more elements of an open-ended range (the pops of A*), then twice as many,
% until one gives an outcome other than open. A single range over 0 .. 2^31 would cost 31 halvings before
% its first pop, and a problem of a few states would pay them all: a few hundred resolution steps.
rounds(Kind, N, Outcome) :- range(Kind, 0, N, First), more_rounds(First, Kind, N, Outcome).

more_rounds(open, Kind, N, Outcome) :- !, N2 is N * 2, rounds(Kind, N2, Outcome).
more_rounds(Outcome, _, _, Outcome).

astar_end(open, stopped) :- !.
astar_end(Result, Result).

% ---- breadth-first ----

% layers(+E, +From, +To, +Depth, +Max, -Result): the states From .. To-1 form the layer at Depth.
% (The common case first: tuProlog tries clauses in order, and each failed one is a resolution step.)
layers(E, From, To, Depth, Max, Result) :-
    From < To, Depth < Max, !,
    layer(E, From, To, Outcome),
    after_layer(Outcome, E, Depth, Max, Result).
layers(_, From, To, _, _, exhausted) :- From >= To, !.
layers(_, _, _, _, _, length_limit).

% a layer of at most one leaf in one call, without the halving (most layers of a repair problem are small)
layer(java, From, To, Outcome) :- Size is To - From, Size =< 64, !, rk_expand(From, To, R), expanded(R, Outcome).
layer(E, From, To, Outcome) :- range(layer(E), From, To, Outcome).

after_layer(open, E, Depth, Max, Result) :- !,
    rk_take_layer(From, To),
    Depth1 is Depth + 1,
    layers(E, From, To, Depth1, Max, Result).
after_layer(Outcome, _, _, _, Outcome).

% The goal is tested when a state is generated: the first goal state met in a layer, in problem order,
% ends the search, so the plan is a shortest one and always the same one.
%
% Ranges (the states of a layer, the actions of a state, the states to test, the pops of A*) are walked
% by halving rather than by recursing once per element: tuProlog keeps the whole chain of open calls (it
% has no last-call optimisation) and walks it from the failing call to the root on every backtrack, and a
% goal test or a derived precondition fails for almost every state generated. A recursion per element made
% each backtrack cost the number of elements done so far; halving keeps the chain logarithmic.

% range(+Kind, +From, +To, -Outcome): does the elements From .. To-1 of Kind in order, until one gives an
% outcome other than open. leaf/4 says how many elements one step takes at most, step/4 does them.
range(Kind, From, To, Outcome) :-
    Size is To - From,
    leaf(Kind, Leaf),
    split(Size, Leaf, Kind, From, To, Outcome).

split(0, _, _, _, _, open) :- !.
split(Size, Leaf, Kind, From, To, Outcome) :- Size =< Leaf, !, step(Kind, From, To, Outcome).
split(Size, _, Kind, From, To, Outcome) :-
    Middle is From + Size // 2,
    range(Kind, From, Middle, First),
    after_half(First, Kind, Middle, To, Outcome).

% the second half only when the first left the search open
after_half(open, Kind, From, To, Outcome) :- !, range(Kind, From, To, Outcome).
after_half(Outcome, _, _, _, Outcome).

% Expanding in Java takes up to 64 states per call (rk_expand/3 here, rk_astar_steps/1 for A*): one
% tuProlog resolution step (clause copy with fresh variable names, unification) costs more than expanding
% a state of a small task, and a round of calls per state would be most of the search time.
leaf(layer(java), 64) :- !.
leaf(_, 1).

step(layer(java), From, To, Outcome) :- !, rk_expand(From, To, R), expanded(R, Outcome).
step(layer(prolog), S, _, Outcome) :- !, rk_applicable(S, N), range(actions(S), 0, N, Outcome).
step(actions(S), K, _, Outcome) :- !, rk_action(S, K, A), try_one(A, S, Outcome).
step(goals, S, _, Outcome) :- !, judge(S, Outcome).
step(astar(java), _, _, Outcome) :- !, rk_astar_steps(R), astar_stepped(R, Outcome).
step(astar(prolog), _, _, Outcome) :- !, rk_pop(P), popped(P, prolog, Outcome).
step(pushes(S), K, _, Outcome) :- rk_action(S, K, A), push_one(A, S, Outcome).

push_one(A, S, Outcome) :- admissible(A, S, I), !, rk_push(S, I, R), pushed(R, Outcome).
push_one(_, _, open).

pushed(open, open) :- !.
pushed(stop, stopped).

expanded(found(S), found(S)) :- !.
expanded(open(G, G), open) :- !. % nothing left to test: the library tested the goal, or no state is new
expanded(open(G0, G1), Outcome) :- !, range(goals, G0, G1, Outcome).
expanded(stop(G0, G1), Outcome) :- range(goals, G0, G1, Tested), stopped_after(Tested, Outcome).

stopped_after(found(S), found(S)) :- !.
stopped_after(_, stopped).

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

% ---- A* ----

astar_stepped(test(S), Outcome) :- !, popped(S, java, Outcome).
astar_stepped(stop, stopped) :- !.
astar_stepped(Outcome, Outcome).

popped(exhausted, _, exhausted) :- !.
popped(length_limit, _, length_limit) :- !.
popped(S, _, found(S)) :- goal(S), !.
popped(S, java, Outcome) :- !, rk_expand_astar(S, R), pushed(R, Outcome).
popped(S, prolog, Outcome) :- rk_applicable(S, N), range(pushes(S), 0, N, Outcome).
