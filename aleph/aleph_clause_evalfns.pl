:- module(aleph_clause_evalfns,
          [ clause_evalfn/1,        % ?EvalFn
            clause_score/6          % +EvalFn, +Module, +Clause, +PosIds, +Label, -Score
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(library(lists), [nth1/3, sum_list/2]).
:- use_module(library(apply), [maplist/3, foldl/4]).
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_coverage, [bounded_once/1]).
:- use_module(aleph_modes, [dependent_place/3]).

/** <module> Evaluation functions that need more than a clause's counts

The evalfns user, sd and mse score a clause by the clause itself or by
the values of the examples it covers, not by its label alone:

  - user: -Cost, Cost from the problem's `cost(Clause, [P, N, L], Cost)`
    (the ALEPH manual, "User-defined cost specification"). A cost that
    fails, raises or is not a number scores -inf (never acceptable).
  - sd: minus the standard deviation of the dependent values of the
    positives the clause covers (regression: each example's numeric
    `dependent` place, by default the head mode's first `-` or `#`
    place).
  - mse: minus the mean square error of the clause's predictions on the
    positives it covers: the value the clause gives the dependent place
    of the example with that place left open (the mean of the covered
    values when the clause leaves it open).

As in ALEPH, `minpos` is the least number of positives an acceptable
clause covers and `noise` the most negatives (regression problems
usually have none), and `minscore` bounds the score. None of the three
has an admissible bound for pruning (ALEPH leaves that to prune/1), so
the searches refine every clause that covers `minpos` positives (two at
least for sd and mse, whose score cannot improve on one example) up to
`nodes`; clauses are scored exactly, positives counted even past the
noise bound.
*/

%!  clause_evalfn(?EvalFn) is nondet.
clause_evalfn(user).
clause_evalfn(sd).
clause_evalfn(mse).

%!  clause_score(+EvalFn, +M, +Clause, +PosIds, +Label, -Score) is det.
clause_score(user, M, C, _, l(P, N, L, _), S) :- !,
    (   catch(bounded_once(M:cost(C, [P, N, L], Cost)), _, fail),
        number(Cost)
    ->  S is -Cost
    ;   S = -inf
    ).
clause_score(sd, _, _, PosIds, _, S) :- !,
    (   PosIds == [] -> S = -inf
    ;   dependent_values(PosIds, Vs),
        sd(Vs, SD),
        S is -SD
    ).
clause_score(mse, M, C, PosIds, _, S) :-
    (   PosIds == [] -> S = -inf
    ;   dependent_values(PosIds, Vs),
        mean(Vs, Mean),
        dependent_place_of_target(Dep),
        foldl(square_error(M, C, Dep, Mean), PosIds, 0.0, SSE),
        length(PosIds, K),
        S is -(SSE / K)
    ).

square_error(M, C, Dep, Mean, Id, E0, E) :-
    example(pos, Id, Ex),
    arg(Dep, Ex, Actual),
    copy_term(C, C1),
    (   C1 = (H :- B) -> true ; H = C1, B = true ),
    Ex =.. [F|As], nth1(Dep, As, _, Rest), nth1(Dep, As1, Open, Rest), Ex1 =.. [F|As1],
    (   catch(bounded_once((H = Ex1, M:B)), _, fail), number(Open)
    ->  Pred = Open
    ;   Pred = Mean
    ),
    value(Actual, A),
    E is E0 + (Pred - A) ** 2.

dependent_values(Ids, Vs) :-
    dependent_place_of_target(Dep),
    maplist(dependent_value(Dep), Ids, Vs).

dependent_value(Dep, Id, V) :-
    example(pos, Id, E),
    arg(Dep, E, V0),
    value(V0, V).

value(V0, V) :-
    (   number(V0) -> V = V0 ; type_error(number, V0) ).

dependent_place_of_target(Dep) :-
    target(NA),
    dependent_place(NA, dependent_place, Dep).

mean(Vs, M) :- sum_list(Vs, S), length(Vs, N), M is S / N.

sd(Vs, SD) :-
    mean(Vs, M),
    foldl(add_square_from(M), Vs, 0.0, SS),
    length(Vs, N),
    SD is sqrt(SS / N).

% Named, not a lambda: M is the caller's (a lambda's outer variable is
% lost when library(yall) expands it at compile time).
add_square_from(M, V, A0, A) :- A is A0 + (V - M) ** 2.
