/*  Split proofs and the group cache (aleph_group_proofs: the groups
    strategy of aleph_coverage:clause_cover/5; aleph_group_cache): a
    clause proved as independent goal groups, a refinement proving only its new group, results kept across clauses,
    induces and problems, must learn what the whole-body proofs learn:
    the same theories and the same number of clauses, on every fixture
    problem and on the bench's planes problem (clauselength 6).

    swipl -p library=aleph -p library=prolog -g "load_test_files([])" \
          -g run_tests -t halt tests/prolog/test_aleph_split.pl
*/
:- module(test_aleph_split, []).
:- use_module(library(plunit)).
:- use_module(library(aleph)).
:- use_module(aleph_fixtures, [fixture_stem/2]).
:- use_module(library(lists)).
:- use_module(library(yall)).
:- use_module(library(filesex), [directory_file_path/3, delete_directory_and_contents/1]).

:- prolog_load_context(directory, D),
   directory_file_path(D, '../../bench/ilp/generate_planes', G),
   use_module(G).

learn_stem(Stem, Settings, Theory, Clauses) :-
    with_output_to(string(_),
                   ( read_all(Stem),
                     aleph_induce([verbose=0|Settings], Theory) )),
    aleph_state:clauses_constructed(Clauses).

same(T0-N0, T1-N1) :-
    N0 == N1,
    length(T0, K), length(T1, K),
    maplist([A, B]>>(A =@= B), T0, T1).

% Non-recursive fixtures (a recursive target is proved whole, as before).
problem(trains, []).
problem(grandparent, []).
problem(animals, []).
problem(threshold, []).
problem(noise, [noise=0]).
problem(noise, [noise=1]).
problem(stairs, []).

:- begin_tests(aleph_split).

test(fixtures_same_theory_and_clauses, [forall(problem(P, S))]) :-
    fixture_stem(P, Stem),
    learn_stem(Stem, [split_proofs=false|S], T0, N0),
    learn_stem(Stem, [split_proofs=true|S], T1, N1),
    assertion(T1 \== []),
    assertion(same(T0-N0, T1-N1)).

% The planes: objects with 3 to 8 planes each, so clauses with several
% has_plane/2 literals have independent groups; the planted rule at
% clauselength 6 and some 19000 clauses.
test(planes_same_theory_and_clauses) :-
    tmp_file(split_planes, Dir),
    setup_call_cleanup(
        write_planes_problem(Dir, 1, []),
        ( directory_file_path(Dir, planes, Stem),
          Settings = [clauselength=6, nodes=50000],
          learn_stem(Stem, [split_proofs=false|Settings], T0, N0),
          learn_stem(Stem, [split_proofs=true|Settings], T1, N1),
          % again in this thread: the group cache of the first run is used
          learn_stem(Stem, [split_proofs=true|Settings], T2, N2) ),
        delete_directory_and_contents(Dir)),
    assertion(N0 > 1000),
    assertion(same(T0-N0, T1-N1)),
    assertion(same(T0-N0, T2-N2)).

% Problems from other files in between do not disturb the cache.
test(cache_across_problems) :-
    fixture_stem(animals, A), fixture_stem(trains, Tr),
    learn_stem(A, [], T0, N0),
    learn_stem(Tr, [], _, _),
    learn_stem(A, [], T1, N1),
    learn_stem(A, [proof_inferences=100000], T2, N2),
    assertion(same(T0-N0, T1-N1)),
    assertion(same(T0-N0, T2-N2)).

% The theory's summary (each rule's cover of all the examples, the
% training set's confusion matrix) is the same whether the rules are
% proved by their goal groups and the theory's cover is the union of
% theirs, or each rule and the installed theory are proved whole.
test(summary_same_both_ways, [forall(problem(P, S))]) :-
    fixture_stem(P, Stem),
    summary_lines(Stem, [split_proofs=false|S], L0),
    summary_lines(Stem, [split_proofs=true|S], L1),
    assertion(memberchk("[Training set summary]"-_, L1)),
    assertion(L0 == L1).

summary_lines(Stem, Settings, Lines) :-
    with_output_to(string(Out),
                   ( read_all(Stem),
                     aleph_induce([verbose=1|Settings], _) )),
    split_string(Out, "\n", "", All),
    findall(K-L, ( member(L, All),
                   member(K, ["[Rule", "[Training set summary]"]),
                   sub_string(L, 0, _, _, K) ), Lines).

% The summary keeps each rule's cover of all the examples: the counts
% rule_cover/3 proves again, for every rule of the theory, in order; none
% in a thread that has not induced yet.
test(summary_rule_covers, [forall(problem(P, S))]) :-
    fixture_stem(P, Stem),
    with_output_to(string(_), ( read_all(Stem), aleph_induce([verbose=0|S], T) )),
    aleph:aleph_rule_covers(Covers),
    assertion(T \== []),
    findall(C-cover(P1, N1), ( member(C, T), aleph_cover_loop:rule_cover(C, P1, N1) ), Proved),
    assertion(Covers =@= Proved),
    thread_create(( aleph:aleph_rule_covers(Fresh), Fresh == [] ), Id, []),
    thread_join(Id, Status),
    assertion(Status == true).

test(goal_components, [true(Comps == [[m:member(A, S), m:member(B, S), m:angle(B, A, x)],
                                      [m:member(C, S), m:size(C, big)],
                                      [m:flat(S)],
                                      [m:p(D), m:q(E), m:r(D, E)]])]) :-
    aleph_group_proofs:goal_components(
        class(c, S),
        [m:member(A, S), m:member(B, S), m:member(C, S), m:flat(S), m:angle(B, A, x),
         m:size(C, big), m:p(D), m:q(E), m:r(D, E)],
        comps(Comps, [])).

% The proofs of the jobs above stopped at no bound.
test(no_limit_hits) :-
    aleph_coverage:limit_hits(H),
    assertion(H =:= 0).

% The walk of a clause's examples (aleph_native's group_split/10) on
% hand-made records: examples 1..4 with ids 10..13, two groups.
with_results(Goal) :-
    setup_call_cleanup(aleph_native:group_results_new(R),
                       call(Goal, R),
                       aleph_native:group_results_free(R)).

walk_all(R, Hs, New, Ids, K, Max, Match, Asked, Cov, N, Rest) :-
    aleph_native:group_split(R, Hs, New, Ids, K, Max, 0, x(10, 11, 12, 13), Match, Res),
    walk_on(Res, R, Hs, New, Max, Match, Asked, Cov, N, Rest).

%   Each unknown answered by the table proves/2 (group index, example).
walk_on(done(Cov, N, Rest), _, _, _, _, _, [], Cov, N, Rest).
walk_on(unknown(G, I, XI, Cov, Tail, N0, K, Is), R, Hs, New, Max, Match, [G-I|Asked], Cov, N, Rest) :-
    nth0(G, Hs, H),
    (   proves(G, I) -> P = true ; P = false ),
    aleph_native:group_results_set(R, H, XI, P),
    aleph_native:group_split(R, Hs, New, Is, K, Max, N0, x(10, 11, 12, 13), Match, Res),
    walk_on(Res, R, Hs, New, Max, Match, Asked, Tail, N, Rest).

proves(0, I) :- I =\= 2.        % group 0 proves all but example 2
proves(1, I) :- I =\= 4.        % group 1 all but example 4

test(walk_asks_each_unknown_once, [true(Got == [[0-1, 1-1, 0-2, 0-3, 1-3, 0-4, 1-4], [1, 3], 2, []])]) :-
    with_results([R]>>( aleph_native:group_results_add(R, A),
                        aleph_native:group_results_add(R, B),
                        walk_all(R, [A, B], -1, [1, 2, 3, 4], 0, 100, any, Asked, Cov, N, Rest),
                        % known now: the same walk asks nothing
                        walk_all(R, [A, B], -1, [1, 2, 3, 4], 0, 100, any, Asked2, Cov2, N2, Rest2),
                        assertion(Asked2-Cov2-N2-Rest2 == []-Cov-N-Rest),
                        aleph_native:group_results_ids(R, A, false, FA),
                        assertion(FA == [11]),
                        nb_setval(walk_got, [Asked, Cov, N, Rest]) )),
    nb_getval(walk_got, Got).

test(walk_stops_past_max, [true(Cov-N-Rest == [1, 3]-2-[4])]) :-
    with_results([R]>>( aleph_native:group_results_add(R, A),
                        walk_all(R, [A], -1, [1, 2, 3, 4], 0, 1, any, _, Cov0, N0, Rest0),
                        nb_setval(walk_got, Cov0-N0-Rest0) )),
    nb_getval(walk_got, Cov-N-Rest).

% The parent covers the first two: only the new group (index 1) is
% asked there; with no new group they are covered unasked.
test(walk_parent_examples, [true(Got == [[1-1, 1-2, 0-3, 1-3]-[1, 2, 3], []-[1, 2]])]) :-
    with_results([R]>>( aleph_native:group_results_add(R, A),
                        aleph_native:group_results_add(R, B),
                        walk_all(R, [A, B], 1, [1, 2, 3], 2, 100, any, As1, C1, _, _),
                        aleph_native:group_results_add(R, C),
                        walk_all(R, [C], -1, [1, 2], 2, 100, any, As2, C2, _, _),
                        nb_setval(walk_got, [As1-C1, As2-C2]) )),
    nb_getval(walk_got, Got).

% Examples the head does not match are not covered, and not asked.
test(walk_head_match, [true(Got == [0-1, 0-4]-[1, 4])]) :-
    with_results([R]>>( aleph_native:group_results_add(R, A),
                        walk_all(R, [A], -1, [1, 2, 3, 4], 0, 100, m(1, 0, 0, 1), As, Cov, _, _),
                        nb_setval(walk_got, As-Cov) )),
    nb_getval(walk_got, Got).

% A unary join is decided by the walk where its tables are set (the
% join's mirror of them, 32 bits a chunk): only the examples without
% them are asked.
test(walk_decides_unary_joins, [true(Got == [[0-3, 0-4], [1, 3, 4], 3, 2])]) :-
    aleph_native:group_walk_decided(D0),
    with_results([R]>>( aleph_native:group_results_add(R, A),
                        aleph_native:group_results_unary(R, A, [3, 5]),
                        Big is 1 << 70,
                        aleph_join:mirror_table(R, 3, 10, Big),
                        Big1 is Big \/ 1,
                        aleph_join:mirror_table(R, 5, 10, Big1),
                        aleph_join:mirror_table(R, 3, 11, 1),
                        aleph_join:mirror_table(R, 5, 11, 2),
                        aleph_join:mirror_table(R, 3, 12, 1),
                        walk_all(R, [A], -1, [1, 2, 3, 4], 0, 100, any, As, Cov, N, _),
                        nb_setval(walk_got, [As, Cov, N]) )),
    aleph_native:group_walk_decided(D1),
    D is D1 - D0,
    nb_getval(walk_got, Got0),
    append(Got0, [D], Got).

test(walk_bad_tables) :-
    with_results([R]>>( aleph_native:group_results_add(R, A),
                        catch(aleph_native:group_results_unary(R, A, []), E1, true),
                        assertion(subsumes_term(error(domain_error(aleph_unary_tests, _), _), E1)),
                        catch(aleph_native:group_results_unary(R, 9, [1]), E2, true),
                        assertion(subsumes_term(error(domain_error(aleph_group_record, _), _), E2)),
                        Big is 1 << 32,
                        catch(aleph_native:group_results_table(R, 1, 0, [Big]), E3, true),
                        assertion(subsumes_term(error(domain_error(aleph_bit_chunk, _), _), E3)),
                        catch(aleph_native:group_results_table(R, -1, 0, [1]), E4, true),
                        assertion(subsumes_term(error(domain_error(aleph_test_and_example_id, _), _), E4)),
                        catch(aleph_native:group_results_table(R, 1, 0, foo), E5, true),
                        assertion(subsumes_term(error(type_error(list, _), _), E5)) )).

test(walk_bad_input) :-
    with_results([R]>>( aleph_native:group_results_add(R, A),
                        catch(aleph_native:group_split(R, [A], -1, [9], 0, 5, 0, x(1), any, _), E1, true),
                        assertion(subsumes_term(error(domain_error(aleph_example_xids, _), _), E1)),
                        catch(aleph_native:group_split(R, [7], -1, [1], 0, 5, 0, x(1), any, _), E2, true),
                        assertion(subsumes_term(error(domain_error(_, _), _), E2)),
                        catch(aleph_native:group_split(R, [A], -1, foo, 0, 5, 0, x(1), any, _), E3, true),
                        assertion(subsumes_term(error(type_error(list, _), _), E3)),
                        catch(aleph_native:group_split(R, [A], 3, [1], 0, 5, 0, x(1), any, _), E4, true),
                        assertion(subsumes_term(error(domain_error(aleph_new_group_index, _), _), E4)) )),
    aleph_native:group_results_new(F),
    aleph_native:group_results_free(F),
    catch(aleph_native:group_results_add(F, _), E5, true),
    assertion(subsumes_term(error(existence_error(aleph_group_results, _), _), E5)).

:- end_tests(aleph_split).
