/*  aleph_coverage: which examples a clause proves (clause_cover/5 and its
    early stop, by either strategy: the plain proof is the oracle the goal
    groups are checked against; with_candidate_strategy/2), recursion through the
    positives and the theory (rec_call/3, rewrite_body/4, theory_covers/1,
    theory_only/1), goal groups, bitsets and the proof bound, on trains
    and member.

    swipl -p library=aleph -g "load_test_files([])" -g run_tests -t halt \
          tests/prolog/test_aleph_coverage.pl
*/
:- module(test_aleph_coverage, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(aleph)).
:- use_module(library(aleph_settings), [set/2]).
:- use_module(library(aleph_state), [problem_module/1, add_theory_clause/2, clear_theory/0]).
:- use_module(library(aleph_coverage)).
:- use_module(library(aleph_group_proofs), [goal_components/3, with_goal_groups/3]).
:- use_module(library(aleph_group_cache), [with_group_cache/2]).
:- use_module(aleph_fixtures).

% The trains: east1..east5 positives 1-5, west6..west10 negatives 1-5.
% Long cars run in east1, east3, east5 and in every westbound train.
long_car((eastbound(A) :- has_car(A, B), long(B))).
short_closed((eastbound(A) :- has_car(A, B), short(B), closed(B))).

all5([1, 2, 3, 4, 5]).

whole_cover(S, Type, Ids, Cov) :-
    clause_cover(S, Type, Ids, inf, cover(Cov, _, _)).

% Clause (the candidate) proved by its goal groups, the group of its last
% literal the new one, the first Known of Ids known covered without it.
groups_cover_of(Clause, Type, Ids, Max, Known, Cover) :-
    Clause = (H :- B),
    problem_module(M),
    body_list(B, M, Gs),
    goal_components(H, Gs, comps(Comps, [])),
    last(Gs, Last),
    once(( member(New, Comps), member(G, New), G == Last )),
    with_goal_groups(comps(Comps, New), Gr,
                     clause_cover(groups(Gr, Known), Type, Ids, Max, Cover)).

body_list((A, B), M, Gs) :- !, body_list(A, M, G0), body_list(B, M, G1), append(G0, G1, Gs).
body_list(G, M, [M:G]).

% The second and third clauses have two goal groups each.
oracle_case(C, Type, Ids, Max) :-
    member(C, [ (eastbound(A) :- has_car(A, B), long(B)),
                (eastbound(A) :- has_car(A, B), short(B), has_car(A, D), closed(D)),
                (eastbound(A) :- has_car(A, B), long(B), has_car(A, D), short(D)) ]),
    member(Type, [pos, neg]),
    member(Ids, [[1, 2, 3, 4, 5], [2, 4], [5]]),
    member(Max, [inf, 1, 0]).

:- begin_tests(aleph_coverage).

test(covers_the_known_positives) :-
    read_fixture(trains),
    long_car(C), all5(Ids),
    with_candidate(C, clause_cover(plain, pos, Ids, inf, Cov)),
    assertion(Cov == cover([1, 3, 5], 3, [])).

test(covers_every_negative) :-
    read_fixture(trains),
    long_car(C), all5(Ids),
    with_candidate(C, clause_cover(plain, neg, Ids, inf, Cov)),
    assertion(Cov == cover([1, 2, 3, 4, 5], 5, [])).

test(the_trains_rule_covers_no_negative) :-
    read_fixture(trains),
    short_closed(C), all5(Ids),
    with_candidate(C, ( clause_cover(plain, pos, Ids, inf, P), clause_cover(plain, neg, Ids, inf, N) )),
    assertion(P == cover([1, 2, 3, 4, 5], 5, [])),
    assertion(N == cover([], 0, [])).

test(stops_once_the_count_passes_max) :-
    read_fixture(trains),
    long_car(C), all5(Ids),
    with_candidate(C, clause_cover(plain, neg, Ids, 1, Cov)),
    % the second negative covered passes Max = 1: the rest are untested
    assertion(Cov == cover([1, 2], 2, [3, 4, 5])).

test(covers_only_the_ids_given) :-
    read_fixture(trains),
    long_car(C),
    with_candidate(C, clause_cover(plain, pos, [2, 3, 4], inf, Cov)),
    assertion(Cov == cover([3], 1, [])).

test(candidate_strategy_tests_every_example) :-
    read_fixture(trains),
    long_car(C), all5(Ids),
    with_group_cache(fresh,
        with_candidate(C, with_candidate_strategy(S, ( whole_cover(S, pos, Ids, PC),
                                                       whole_cover(S, neg, Ids, NC) )))),
    assertion(S = groups(_, 0)),
    assertion(PC == [1, 3, 5]),
    assertion(NC == [1, 2, 3, 4, 5]).

test(candidate_strategy_without_split_proofs) :-
    read_fixture(trains, [split_proofs=false]),
    long_car(C), all5(Ids),
    with_group_cache(fresh,
        with_candidate(C, with_candidate_strategy(S, ( whole_cover(S, pos, Ids, PC),
                                                       whole_cover(S, neg, Ids, NC) )))),
    assertion(S == plain),
    assertion(PC == [1, 3, 5]),
    assertion(NC == [1, 2, 3, 4, 5]).

% The goal groups give the plain proof's cover, count and untested rest,
% for every clause, set and bound.
test(groups_agree_with_the_plain_proof, [forall(oracle_case(C, Type, Ids, Max))]) :-
    read_fixture(trains),
    with_group_cache(fresh,
        with_candidate(C, ( clause_cover(plain, Type, Ids, Max, Plain),
                            groups_cover_of(C, Type, Ids, Max, 0, Groups) ))),
    assertion(Groups == Plain).

% On the examples its parent covers, a refinement proves only the group
% of its last literal: the same cover as the plain proof's, which proves
% every literal (every eastbound train has a short car; the new group,
% a long car, is in trains 1, 3 and 5 only).
test(groups_prove_only_the_new_group_on_the_known) :-
    read_fixture(trains),
    all5(Ids),
    Parent = (eastbound(A) :- has_car(A, B), short(B)),
    Child = (eastbound(A1) :- has_car(A1, B1), short(B1), has_car(A1, D1), long(D1)),
    with_group_cache(fresh,
        ( with_candidate(Parent, clause_cover(plain, pos, Ids, inf, cover(PC, K, []))),
          with_candidate(Child, ( clause_cover(plain, pos, PC, inf, Plain),
                                  groups_cover_of(Child, pos, PC, inf, K, Known),
                                  groups_cover_of(Child, pos, PC, inf, all, All) )) )),
    assertion(K == 5),
    assertion(Plain == cover([1, 3, 5], 3, [])),
    assertion(Known == Plain),
    assertion(All == Plain).

test(groups_need_a_group_cache, [error(existence_error(group_cache, active), _)]) :-
    read_fixture(trains),
    long_car(C), all5(Ids),
    with_candidate(C, groups_cover_of(C, pos, Ids, inf, 0, _)).

test(a_fact_as_candidate) :-
    read_fixture(trains),
    all5(Ids),
    with_candidate(eastbound(east2), clause_cover(plain, pos, Ids, inf, Cov)),
    assertion(Cov == cover([2], 1, [])).

test(goal_components_split_on_shared_variables) :-
    goal_components(eastbound(X), [has_car(X, Y), long(Y), has_car(X, Z), short(Z), foo],
                    comps(Cs, New)),
    assertion(New == []),
    assertion(Cs == [[has_car(X, Y), long(Y)], [has_car(X, Z), short(Z)], [foo]]).

test(goal_components_join_through_a_variable) :-
    goal_components(p(X), [q(X, A), r(X, B), s(A, B)], comps(Cs, _)),
    assertion(Cs == [[q(X, A), r(X, B), s(A, B)]]).

test(bitsets) :-
    list_bits([1, 3], B),
    assertion(B == 10),
    bits_list(B, L), assertion(L == [1, 3]),
    bits_count(B, K), assertion(K == 2),
    bits_list(0, E), assertion(E == []),
    read_fixture(trains),
    all_bits(pos, All), assertion(All == 62),       % ids 1..5
    all_bits(neg, NAll), bits_list(NAll, NL), assertion(NL == [1, 2, 3, 4, 5]).

test(theory_covers_the_installed_theory) :-
    read_fixture(trains),
    short_closed(C),
    clear_theory, add_theory_clause(C, l(5, 0, 4, 0)),
    install_theory,
    assertion(theory_covers(eastbound(east3))),
    assertion(\+ theory_covers(eastbound(west7))),
    theory_bits(pos, PB), assertion(PB == 62),
    theory_bits(neg, NB), assertion(NB == 0).

test(rec_call_proves_from_the_positives) :-
    read_fixture(member),
    problem_module(M),
    assertion(rec_call(M, member(1, [1]), 10)),
    assertion(\+ rec_call(M, member(9, [9]), 10)),     % not a positive, no theory
    assertion(\+ rec_call(M, member(1, [1]), 0)).      % no depth left

test(rewrite_body_of_a_recursive_target) :-
    read_fixture(member),
    problem_module(M),
    rewrite_body(member/2, (L = [_|T], member(X, T)), 5, B),
    assertion(B = (L = [_|T], aleph_coverage:rec_call(M, member(X, T), 5))),
    read_fixture(trains),
    rewrite_body(eastbound/1, (has_car(A, C), eastbound(A)), 5, B2),
    assertion(B2 == (has_car(A, C), eastbound(A))).    % not recursive

test(recursive_theory_and_theory_only) :-
    read_fixture(member),
    clear_theory,
    add_theory_clause(member(X, [X|_]), l(1, 0, 1, 0)),
    add_theory_clause((member(X1, L) :- L = [_|T], member(X1, T)), l(1, 0, 3, 0)),
    install_theory,
    assertion(theory_covers(member(3, [1, 2, 3]))),
    assertion(theory_only(theory_covers(member(q, [p, q])))),
    assertion(\+ theory_covers(member(z, [a, b]))).

test(recursive_candidate_uses_the_positives) :-
    % member(2, [1,2]) recurses into member(2, [2]), which neither a
    % positive nor the empty theory proves (member(y, [q,r,y]) likewise);
    % with the base clause in the theory both are proved
    read_fixture(member),
    clear_theory, install_theory,
    C = (member(X, L) :- L = [_|T], member(X, T)),
    with_candidate(C, clause_cover(plain, pos, [2, 8], inf, C0)),
    assertion(C0 == cover([], 0, [])),
    add_theory_clause(member(Y, [Y|_]), l(1, 0, 1, 0)),
    install_theory,
    with_candidate(C, clause_cover(plain, pos, [2, 8], inf, C1)),
    assertion(C1 == cover([2, 8], 2, [])).

test(bounded_once_bounds_and_catches) :-
    read_fixture(trains, [proof_inferences=10000]),
    assertion(bounded_once(member(x, [a, x]))),
    assertion(\+ bounded_once(( between(1, inf, N), N < 0 ))),   % runs out
    assertion(\+ bounded_once(_ is foo + 1)),                   % an error fails
    set(proof_inferences, inf),
    assertion(bounded_once(member(x, [a, x]))).

test(with_hypothesis_for_constraints) :-
    read_fixture(trains),
    problem_module(M),
    with_hypothesis((eastbound(A) :- long(A)),
                    ( M:hypothesis(H, B, _), assertion(H-B =@= eastbound(Z)-long(Z)) )),
    assertion(\+ M:hypothesis(_, _, _)).

:- end_tests(aleph_coverage).
