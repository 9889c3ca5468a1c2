% Breadth-first forward STRIPS search for Reknit (tuProlog 3.3.0).
%
% States live in the Java library StripsSearchLibrary and are named here by integer handles. The
% library does what tuProlog is slow at: the visited set (a hash of the canonical state), the
% applicability index over ground actions, successor construction and the bounds. This theory owns
% the search control, the goal test and the derived predicates.
%
% Per problem, Java adds:
%   goal(S)            the goal literals, with the state threaded into every fluent test;
%   derived_pre(I, S)  the derived-predicate part of ground action I's precondition;
%   'p$d'(Args..., S)  the rules for derived predicate p, rewritten the same way.
%
% Library predicates:
%   rk_initial(S)           handle of the initial state
%   rk_applicable(S, As)    ground actions applicable in S on fluents alone, in problem order;
%                           an element d(I) still needs derived_pre(I, S)
%   rk_next(S, I, S2)       S2 = result of action I in S if that state is new; fails on a duplicate;
%                           S2 = stop when a bound (states or time) was reached
%   rk_holds(S, A)          ground fluent A is true in S
%   rk_atoms(S, A, L)       L = the true atoms of S with A's predicate (for non-ground tests)

rk_fluent(S, A) :- ground(A), !, rk_holds(S, A).
rk_fluent(S, A) :- rk_atoms(S, A, L), member(A, L).

% plan_bfs(+MaxLength, -Result): Result is found(S), exhausted, length_limit, stopped or error(E).
plan_bfs(Max, Result) :-
    rk_initial(S0),
    (   goal(S0)
    ->  Result = found(S0)
    ;   layers([S0], 0, Max, Result)
    ).

layers([], _, _, exhausted) :- !.
layers(_, Depth, Max, length_limit) :- Depth >= Max, !.
layers(Layer, Depth, Max, Result) :-
    catch(expand_layer(Layer, Next), Thrown, true),
    (   var(Thrown)
    ->  after_layer(next(Next), Depth, Max, Result)
    ;   after_layer(Thrown, Depth, Max, Result)
    ).
% (tuProlog 3.3 keeps bindings made before a throw and does not resolve builtins in a recovery
% goal, so the outcome is bound only after catch/3 returns.)

after_layer(found(S), _, _, found(S)) :- !.
after_layer(stopped, _, _, stopped) :- !.
after_layer(next(Next), Depth, Max, Result) :- !,
    Depth1 is Depth + 1,
    layers(Next, Depth1, Max, Result).
% anything else thrown (say, an arithmetic error in a rule) is reported, not swallowed
after_layer(Error, _, _, error(Error)).

% The goal is tested when a state is generated: the first goal state met in a layer, in problem
% order, ends the search, so the plan is a shortest one and always the same one.
expand_layer(Layer, Next) :-
    findall(S2, (member(S, Layer), successor(S, S2)), Next).

successor(S, S2) :-
    rk_applicable(S, Actions),
    member(A, Actions),
    admissible(A, S, I),
    rk_next(S, I, S2),
    judge(S2).

admissible(d(I), S, I) :- !, derived_pre(I, S).
admissible(I, _, I).

judge(stop) :- !, throw(stopped).
judge(S) :- goal(S), !, throw(found(S)).
judge(_).
