:- module(aleph_constraints,
          [ induce_constraints/1    % -Constraints
          ]).
:- use_module(library(solution_sequences), [limit/2]).
:- use_module(library(lists), [member/2, append/3, reverse/2]).
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_coverage, [bounded_once/1]).
:- use_module(aleph_output, [say/2, pp_clause/1]).
:- use_module(aleph_goals, [list_conj/2]).

/** <module> induce_constraints: integrity constraints that hold

As the ALEPH manual describes constraint learning: a generate-and-test
enumeration of the clauses `false :- Body` of the mode language, kept
when they hold in the background: Body has no solution, or at most
`noise` of them (the falsifying substitutions tolerated). The head mode
is `modeh(1, false)` (or `modeh(1, aleph_false)`, as the module form
writes it: `false` is a built-in there); the body literals are those of the body modes of
the predicates determination(false/0, P) names, built from the modes
themselves (no bottom clause: a bottom clause holds only true literals,
and a constraint is made of literals that are never true together). A
`+` place takes a variable of its type already in the clause, a `-`
place a new one, a `#` place each value its type predicate gives. A
body mode `not(male(+person))` (with determination(false/0, (not)/1))
gives negated literals, proved by negation as failure. The constraints
found are also written to the `goodfile` when one is set.

Enumeration is breadth first, up to `clauselength` literals (the head
counted) and `nodes` clauses. A clause whose body has a solution is
extended; one whose body has none is a constraint, unless a constraint
found before subsumes it (so each reported constraint is minimal in
that sense: its body without its last literal has solutions; ALEPH
reports each order of the same literals). Proofs are bounded as all
proofs are (`proof_inferences`).
*/

%!  induce_constraints(-Constraints) is det.
%
%   Constraints is the list of constraints found, in the order found;
%   each is printed.
%   @error existence_error(head_mode, false/0) without modeh(_, false)
%   or modeh(_, aleph_false).
induce_constraints(Cs) :-
    problem_module(M),
    (   member(F, [false, aleph_false]), mode_decl(head, _, F, F/0) -> true
    ;   throw(error(existence_error(head_mode, false/0), _))
    ),
    findall(P, determination_(F/0, P), Ps),
    findall(md(T), ( mode_decl(body, _, T, P), memberchk(P, Ps) ), Ms),
    setting(noise, Noise),
    setting(clauselength, CL),
    setting(nodes, Nodes),
    MaxLits is CL - 1,
    say("[constraints]~n", []),
    nb_setval('$aleph_constraint_nodes', 0),
    nb_setval('$aleph_constraint_noise', Noise),
    nb_setval('$aleph_constraint_head', F),
    level([c([], [])], M, Ms, F, MaxLits, Nodes, [], Found),
    reverse(Found, Bodies),
    findall((F :- B), ( member(Ls, Bodies), list_conj(Ls, B) ), Cs),
    write_goodfile(Cs),
    nb_getval('$aleph_constraint_nodes', N),
    say("[clauses constructed] [~w]~n", [N]).


%   One breadth-first level: the children of every open clause; those
%   without solutions are constraints, the others the next level.
level([], _, _, _, _, _, F, F) :- !.
level(Open, M, Ms, Neg, Max, Nodes, F0, F) :-
    findall(C1, ( member(C, Open), child(C, M, Ms, Neg, Max, C1) ), Cs0),
    dedupe(Cs0, [], Cs),
    test_all(Cs, M, Nodes, F0, F1, Next),
    level(Next, M, Ms, Neg, Max, Nodes, F1, F).

test_all([], _, _, F, F, []).
test_all([c(Ls, Vs)|Cs], M, Nodes, F0, F, Next) :-
    nb_getval('$aleph_constraint_noise', Noise),
    nb_getval('$aleph_constraint_nodes', N0),
    (   N0 >= Nodes
    ->  F = F0, Next = []
    ;   N1 is N0 + 1, nb_setval('$aleph_constraint_nodes', N1),
        (   subsumed(Ls, F0)
        ->  F1 = F0, Next = Next1
        ;   body_holds(M, Noise, Ls)
        ->  F1 = F0, Next = [c(Ls, Vs)|Next1]
        ;   list_conj(Ls, B), nb_getval('$aleph_constraint_head', Hd), pp_clause((Hd :- B)),
            F1 = [Ls|F0], Next = Next1
        ),
        test_all(Cs, M, Nodes, F1, F, Next1)
    ).

%   A clause of one more literal. Vs: the clause's variables as V-Type.
child(c(Ls, Vs), M, Ms, _, Max, c(Ls1, Vs1)) :-
    length(Ls, N), N < Max,
    member(md(T), Ms),
    mode_literal(T, M, Vs, L, New),
    \+ ( member(L2, Ls), ( L2 == L ; L2 == not(L) ; L == not(L2) ) ),
    append(Ls, [L], Ls1),
    append(Vs, New, Vs1).

mode_literal(not(T), M, Vs, not(L), New) :- !,
    mode_literal(T, M, Vs, L, New).
mode_literal(T, M, Vs, L, New) :-
    T =.. [P|Places],
    literal_args(Places, M, Vs, Args, New),
    L =.. [P|Args].

literal_args([], _, _, [], []).
literal_args([Pl|Pls], M, Vs, [A|As], New) :-
    place_arg(Pl, M, Vs, A, New1),
    append(New1, New2, New),
    literal_args(Pls, M, Vs, As, New2).

place_arg(Pl, _, Vs, A, []) :- compound(Pl), Pl = +(T), !,
    member(A-T, Vs).
place_arg(Pl, _, _, A, [A-T]) :- compound(Pl), Pl = -(T), !.
place_arg(Pl, M, _, A, []) :- compound(Pl), compound_name_arguments(Pl, '#', [T]), !,
    functor(G, T, 1),
    findall(X, ( limit(1000, catch(M:G, _, fail)), arg(1, G, X) ), Xs0),
    sort(Xs0, Xs),
    member(A, Xs).
place_arg(Pl, _, _, Pl, []).

%   Body has more than Noise solutions (at least one when Noise is 0).
body_holds(M, Noise, Ls) :-
    list_conj(Ls, B0),
    negations(B0, B),
    K is Noise + 1,
    bounded_once(aggregate_all(count, limit(K, M:B), C)),
    C >= K.

write_goodfile(Cs) :-
    setting(goodfile, GF),
    (   GF == '' -> true
    ;   atom_concat(GF, '.tmp', Tmp),
        setup_call_cleanup(open(Tmp, write, S),
                           forall(member(C, Cs), portray_clause(S, C)),
                           close(S)),
        rename_file(Tmp, GF)
    ).

negations((A, B), (A1, B1)) :- !, negations(A, A1), negations(B, B1).
negations(not(G), \+ G) :- !.
negations(G, G).

%   Some constraint found before maps into Ls (theta-subsumption).
subsumed(Ls, Found) :-
    member(F, Found),
    \+ \+ ( copy_term(Ls, G), numbervars(G, 0, _),
            copy_term(F, F1), maps_into(F1, G) ), !.

maps_into([], _).
maps_into([L|Ls], G) :- member(L, G), maps_into(Ls, G).

%   Clauses equal up to variable renaming and literal order once.
dedupe([], _, []).
dedupe([c(Ls, Vs)|Cs], Seen, Out) :-
    msort_variant(Ls, Key),
    (   member(K, Seen), K =@= Key
    ->  Out = Rest, Seen1 = Seen
    ;   Out = [c(Ls, Vs)|Rest], Seen1 = [Key|Seen]
    ),
    dedupe(Cs, Seen1, Rest).

%   A key of a literal list that does not depend on the literals' order
%   when they differ in more than their variables.
msort_variant(Ls, Key) :-
    copy_term(Ls, Ls1),
    msort(Ls1, Key).

