:- module(aleph_conditional,
          [ conditional_step/5,     % +Directive, +Module, +Line, +Stack0, -Stack
            conditional_active/1,   % +Stack
            conditional_end/2,      % +Stack, +File
            declare_arithmetic_function/2, % +Module, +NameArity
            arithmetic_clause/3     % +Module, +Clause0, -Clause
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(library(error), [type_error/2]).
:- use_module(library(apply), [maplist/3, maplist/4]).
:- use_module(library(pairs), [pairs_keys/2, pairs_values/2]).
:- use_module(library(lists), [append/3]).
:- use_module(aleph_goals, [list_conj/2]).

/** <module> Compile-time directives of background files

A background file is read term by term (aleph_read), not compiled, so the
directives SWI-Prolog's compiler handles itself are handled here:

  - Conditional compilation: `:- if(Goal).`, `:- elif(Goal).`, `:-
    else.`, `:- endif.`, nested. Goal runs in the problem module when
    the reader reaches it (after the terms before it); the terms of a
    branch not taken are skipped, directives included. An `elif`, `else`
    or `endif` without its `if`, or an `if` left open at the end of the
    file, is an error with the file and line.
  - `:- arithmetic_function(Name/Arity).`: Name/Arity may then be used
    in arithmetic (is/2 and the comparisons) of the clauses after it, as
    library(arithmetic) allows: an expression Name(X1, ..., Xn) is
    evaluated by calling Name(V1, ..., Vn, V) on the values of its
    arguments, before the arithmetic goal.

A conditional stack lists c(State, Line), innermost first: State is
`active` (in the branch taken), `waiting` (no branch taken yet), `done`
(a branch was taken before) or `dead` (inside a branch not taken).
*/


%!  conditional_step(+Directive, +M, +Line, +Stack0, -Stack) is semidet.
%
%   Stack after the conditional directive Directive (fails for any other
%   directive).
%   @error syntax_error(Directive) for elif, else or endif without if.
conditional_step(if(G), M, Line, S0, [c(State, Line)|S0]) :- !,
    (   conditional_active(S0)
    ->  ( holds(M, G) -> State = active ; State = waiting )
    ;   State = dead
    ).
conditional_step(elif(G), M, _, [c(S, L)|Up], [c(S1, L)|Up]) :- !,
    (   S == waiting -> ( holds(M, G) -> S1 = active ; S1 = waiting )
    ;   S == active -> S1 = done
    ;   S1 = S
    ).
conditional_step(else, _, _, [c(S, L)|Up], [c(S1, L)|Up]) :- !,
    (   S == waiting -> S1 = active
    ;   S == active -> S1 = done
    ;   S1 = S
    ).
conditional_step(endif, _, _, [_|Up], Up) :- !.
conditional_step(D, _, _, [], _) :-
    memberchk(D, [elif(_), else, endif]),
    D =.. [F|_],
    throw(error(syntax_error(F-without_if), _)).

holds(M, G) :-
    catch(M:G, E, true),
    (   var(E) -> true ; throw(E) ).

%!  conditional_active(+Stack) is semidet.
%
%   The terms read now count: outside any conditional, or in the branch
%   taken.
conditional_active([]).
conditional_active([c(active, _)|_]).

%!  conditional_end(+Stack, +File) is det.
%
%   @error syntax_error(unterminated_if) with context file(File, Line,
%          0, 0), Line the innermost open if's.
conditional_end([], _) :- !.
conditional_end(Stack, File) :-
    last_open(Stack, Line),
    throw(error(syntax_error(unterminated_if), file(File, Line, 0, 0))).

last_open([c(_, L)], L) :- !.
last_open([_|S], L) :- last_open(S, L).

%!  declare_arithmetic_function(+M, +NameArity) is det.
declare_arithmetic_function(M, NA) :-
    (   NA = N/A, atom(N), integer(A), A >= 0 -> true
    ;   type_error(predicate_indicator, NA)
    ),
    (   arithmetic_function_(M, NA) -> true ; assertz(M:'$aleph_arithmetic_function'(NA)) ).

%   Kept in the problem module itself, so that it goes with it.
arithmetic_function_(M, NA) :-
    current_predicate(M:'$aleph_arithmetic_function'/1),
    M:'$aleph_arithmetic_function'(NA).

%!  arithmetic_clause(+M, +Clause0, -Clause) is det.
%
%   Clause0 with its arithmetic over M's arithmetic functions made into
%   calls of their predicates.
arithmetic_clause(M, C0, C) :-
    (   arithmetic_function_(M, _), C0 = (H :- B0)
    ->  body(M, B0, B), C = (H :- B)
    ;   C = C0
    ).

body(_, G, G) :- var(G), !.
body(M, (A, B), (A1, B1)) :- !, body(M, A, A1), body(M, B, B1).
body(M, (A ; B), (A1 ; B1)) :- !, body(M, A, A1), body(M, B, B1).
body(M, (A -> B), (A1 -> B1)) :- !, body(M, A, A1), body(M, B, B1).
body(M, (A *-> B), (A1 *-> B1)) :- !, body(M, A, A1), body(M, B, B1).
body(M, \+ A, \+ A1) :- !, body(M, A, A1).
body(M, G, G1) :-
    compound(G),
    G =.. [Op, X, Y],
    memberchk(Op, [is, =:=, =\=, <, >, =<, >=]), !,
    ( Op == is -> X1 = X, Pre1 = true ; expr(M, X, Pre1, X1) ),
    expr(M, Y, Pre2, Y1),
    G2 =.. [Op, X1, Y1],
    conj([Pre1, Pre2, G2], G1).
body(_, G, G).

%   expr(+M, +Expr, -Pre, -Expr1): Pre computes the user functions of
%   Expr, Expr1 the rest.
expr(_, E, true, E) :- ( var(E) ; number(E) ; atom(E) ), !.
expr(M, E, Pre, V) :-
    compound(E),
    functor(E, N, A),
    arithmetic_function_(M, N/A), !,
    E =.. [N|Args],
    maplist(arg_value(M), Args, ArgGoals, Xs),
    append(Xs, [V], CallArgs),
    Call =.. [N|CallArgs],
    append(ArgGoals, [Call], Gs),
    conj(Gs, Pre).
expr(M, E, Pre, E1) :-
    compound(E), !,
    E =.. [F|Args],
    maplist(expr_pair(M), Args, Pairs),
    pairs_keys(Pairs, Pres),
    pairs_values(Pairs, Args1),
    E1 =.. [F|Args1],
    conj(Pres, Pre).
expr(_, E, true, E).

expr_pair(M, A, Pre-A1) :- expr(M, A, Pre, A1).

%   An argument of a user function is evaluated first: its value is X.
arg_value(M, A, Goal, X) :-
    expr(M, A, Pre, A1),
    (   ( var(A1) ; number(A1) )
    ->  Goal = Pre, X = A1
    ;   conj([Pre, X is A1], Goal)
    ).

conj(Gs, G) :-
    exclude_true(Gs, Gs1),
    (   Gs1 == [] -> G = true ; list_conj(Gs1, G) ).

exclude_true([], []).
exclude_true([G|Gs], Out) :-
    (   G == true -> Out = Out1 ; Out = [G|Out1] ),
    exclude_true(Gs, Out1).

