:- module(aleph_hypothesis,
          [ rdhyp/0,
            hypothesis/1,           % -Clause
            covers/0,
            covers/1,               % -Examples
            coversn/0,
            coversn/1,              % -Examples
            coverage/0,
            coverage/2,             % -P, -N
            addhyp/0,
            sphyp/0,
            sphyp/1,                % -Clauses
            addgcws/0,
            addgcws/1,              % -Clauses
            gcws_hypothesis/1       % -Clauses
          ]).
:- use_module(library(lists), [member/2, nth1/3]).
:- use_module(library(apply), [maplist/3]).
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_coverage, [bits_list/2, install_theory/0, reset_negative_hits/0]).
:- use_module(aleph_cover_loop, [induce/1 as cover_induce, rule_cover_bits/3]).
:- use_module(aleph_output, [say/2, pp_clause/1]).
:- use_module(aleph_subproblem, [with_subproblem/5]).

/** <module> The current hypothesis: rdhyp, covers, coverage, sphyp, addgcws

The current hypothesis is the clause of the last reduce/0 or the one
rdhyp/0 read. covers/0 and coverage/0 show what it proves of the
examples, addhyp/0 adds it to the theory.

sphyp/0 specialises it by generalised closed-world specialisation
(GCWS, as the ALEPH manual describes, after Bain and Muggleton): when
the clause `H :- B` proves negatives, it becomes `H :- B, \+ ab_K(V)`,
V the head's variables, and ab_K is learned by the cover loop with the
proved negatives as its positives and the proved positives as its
negatives (the same body predicates as the target's determinations),
its clauses allowed to prove any number of its negatives (`noise` is
their count, `minacc` 0): what the cover loop cannot generalise stays a
ground fact of ab_K, so the exception is closed-world, and an ab clause
that proves some of its negatives is specialised the same way in turn,
at most five levels deep (ALEPH's calendar example: `normal(A) :- \+
ab_1(A)`, `ab_1(A) :- div4(A), \+ ab_2(A)`, `ab_2(A) :- div100(A), \+
ab_3(A)`, `ab_3(A) :- div400(A)`).
addgcws/0 adds the specialised clause and the ab definitions to the
theory. The ab clauses are also background of the problem, so the
specialised clause is proved with them.
*/

%!  rdhyp is det.
%
%   Reads a clause from the current input and makes it the current
%   hypothesis.
%   @error syntax_error from the reader; type_error(clause, T) when the
%   term read is not a clause.
rdhyp :-
    read_term(C, []),
    (   C == end_of_file -> throw(error(existence_error(hypothesis, end_of_file), _)) ; true ),
    clause_parts(C, H, _),
    (   callable(H) -> true ; throw(error(type_error(clause, C), _)) ),
    set_last_reduced(C),
    say("[hypothesis]~n", []), pp_clause(C).

%!  hypothesis(-Clause) is det.
%
%   The current hypothesis.
%   @error existence_error(hypothesis, current) before reduce/0 or rdhyp/0.
hypothesis(C) :-
    (   last_reduced(C0) -> C = C0
    ;   throw(error(existence_error(hypothesis, current),
                    context(_, 'no hypothesis: call reduce/0 or rdhyp/0 first')))
    ).

clause_parts((H :- B), H, B) :- !.
clause_parts(H, H, true).

%   The positives and negatives (example terms) Clause proves.
proved(C, Ps, Ns) :-
    reset_negative_hits,                % sized for this problem's negatives
    rule_cover_bits(C, PB, NB),
    bits_list(PB, PC), bits_list(NB, NC),
    findall(E, ( member(I, PC), example(pos, I, E) ), Ps),
    findall(E, ( member(I, NC), example(neg, I, E) ), Ns).

%!  covers is det.
%!  covers(-Examples) is det.
%
%   The positive examples the current hypothesis proves (printed, one a
%   line, by covers/0).
covers :-
    covers(Ps),
    length(Ps, N),
    forall(member(E, Ps), say("~q.~n", [E])),
    say("[pos cover = ~w]~n", [N]).
covers(Ps) :-
    hypothesis(C),
    proved(C, Ps, _).

%!  coversn is det.
%!  coversn(-Examples) is det.
%
%   The negative examples the current hypothesis proves.
coversn :-
    coversn(Ns),
    length(Ns, N),
    forall(member(E, Ns), say("~q.~n", [E])),
    say("[neg cover = ~w]~n", [N]).
coversn(Ns) :-
    hypothesis(C),
    proved(C, _, Ns).

%!  coverage is det.
%!  coverage(-P, -N) is det.
%
%   How many positives and negatives the current hypothesis proves.
coverage :-
    coverage(P, N),
    say("[pos cover = ~w neg cover = ~w]~n", [P, N]).
coverage(P, N) :-
    hypothesis(C),
    proved(C, Ps, Ns),
    length(Ps, P), length(Ns, N).

%!  addhyp is det.
%
%   Adds the current hypothesis to the theory.
addhyp :-
    hypothesis(C),
    coverage(P, N),
    add_theory_clause(C, l(P, N, 0, 0)),
    install_theory.

%!  sphyp is det.
%!  sphyp(-Clauses) is det.
%
%   Specialises the current hypothesis by GCWS (above); Clauses is the
%   specialised clause followed by the ab definitions, printed by sphyp/0
%   and added to the theory by addgcws/0.
sphyp :-
    sphyp(Cs),
    say("[specialised hypothesis]~n", []),
    forall(member(C, Cs), pp_clause(C)).
sphyp(Cs) :-
    hypothesis(C),
    problem_module(M),
    gcws(C, M, 5, Cs),
    set_command_result(gcws, Cs).

%!  gcws_hypothesis(-Clauses) is det.
%
%   The clauses of the last sphyp/0 (show(gcws)).
%   @error existence_error(gcws_hypothesis, current) before sphyp/0.
gcws_hypothesis(Cs) :-
    (   command_result(gcws, Cs0) -> Cs = Cs0
    ;   throw(error(existence_error(gcws_hypothesis, current),
                    context(_, 'no specialised hypothesis: call sphyp/0 first')))
    ).

%!  addgcws is det.
%!  addgcws(-Clauses) is det.
%
%   Adds the clauses of the last sphyp/0 to the theory.
%   @error existence_error(gcws_hypothesis, current) before sphyp/0.
addgcws :- addgcws(_).
addgcws(Cs) :-
    gcws_hypothesis(Cs),
    forall(member(C, Cs), add_theory_clause(C, l(0, 0, 0, 0))),
    install_theory.

gcws(C, M, Depth, Cs) :-
    proved(C, Ps, Ns),
    (   Ns == [] -> Cs = [C]
    ;   Depth =< 0 -> Cs = [C]
    ;   clause_parts(C, H, B),
        term_variables(H, Vs),
        length(Vs, NV),
        new_ab_name(M, NV, Ab),
        AbH =.. [Ab|Vs],
        (   B == true -> Spec = (H :- \+ AbH) ; Spec = (H :- (B, \+ AbH)) ),
        findall(A, ( member(E, Ns), copy_term(H-AbH, E-A) ), AbPos),
        findall(A, ( member(E, Ps), copy_term(H-AbH, E-A) ), AbNeg),
        ab_modes(H, Vs, Ab, Modes),
        learn_ab(Ab/_, Modes, AbPos, AbNeg, M, Depth, AbCs),
        forall(member(AC, AbCs), M:assertz(AC)),
        Cs = [Spec|AbCs]
    ).

%   A name no predicate of the problem has, reserved at once (declared
%   dynamic) so that the ab predicates of deeper levels get their own.
new_ab_name(M, A, Ab) :-
    between(1, inf, K),
    format(atom(Ab), 'ab_~w', [K]),
    \+ current_predicate(M:Ab/_), !,
    M:dynamic(Ab/A).

%   The head mode of ab: the target head mode's types at the places of
%   the head's variables, all inputs; its body modes are the target's
%   determinations.
ab_modes(H, Vs, Ab, modes(AbMode, Bodies)) :-
    functor(H, N, A),
    (   mode_decl(head, _, HT, N/A) -> true
    ;   throw(error(existence_error(head_mode, N/A), _))
    ),
    maplist(var_type(H, HT), Vs, Ts),
    AbMode =.. [Ab|Ts],
    findall(P, determination_(N/A, P), Bodies).

var_type(H, HT, V, +T) :-
    H =.. [_|As], HT =.. [_|Ms],
    (   nth1(I, As, X), X == V, nth1(I, Ms, M)
    ->  strip_mode(M, T)
    ;   T = any
    ).

strip_mode(M, T) :-
    (   compound(M), compound_name_arguments(M, F, [T0]), memberchk(F, [+, -, #])
    ->  T = T0
    ;   T = M
    ).

%   The cover loop on the ab problem (aleph_subproblem), the ab clauses
%   that prove some of their negatives specialised in turn.
learn_ab(Ab/A, modes(AbMode, Bodies), AbPos, AbNeg, M, Depth, Cs) :-
    functor(AbMode, Ab, A),
    findall((Ab/A)-P, member(P, Bodies), Dets),
    D1 is Depth - 1,
    length(AbNeg, NN),
    with_subproblem(modeh(1, AbMode), Dets, AbPos, AbNeg,
                    ( with_settings([verbose=0, noise=NN, minacc=0.0], cover_induce(Cs0)),
                      specialise_all(Cs0, M, D1, Cs) )).

specialise_all([], _, _, []).
specialise_all([C|Cs], M, D, Out) :-
    (   C = (_ :- _)
    ->  gcws(C, M, D, Sp), append_list(Sp, Rest, Out)
    ;   Out = [C|Rest]
    ),
    specialise_all(Cs, M, D, Rest).

append_list([], L, L).
append_list([X|Xs], L, [X|R]) :- append_list(Xs, L, R).
