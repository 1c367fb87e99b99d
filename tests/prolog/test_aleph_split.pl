/*  Split proofs and the group cache (aleph_coverage:covers_split/6,
    aleph_group_cache): a clause proved as independent goal groups, a
    refinement proving only its new group, results kept across clauses,
    induces and problems, must learn what the whole-body proofs learn:
    the same theories and the same number of clauses, on every fixture
    problem and on the bench's planes problem (clauselength 6).

    swipl -p library=aleph -p library=prolog -g "load_test_files([])" \
          -g run_tests -t halt tests/prolog/test_aleph_split.pl
*/
:- module(test_aleph_split, []).
:- use_module(library(plunit)).
:- use_module(library(aleph)).
:- use_module(library(lists)).
:- use_module(library(filesex), [directory_file_path/3, delete_directory_and_contents/1]).

:- prolog_load_context(directory, D),
   directory_file_path(D, aleph, F),
   asserta(fixture_root(F)),
   directory_file_path(D, '../../bench/ilp/generate_planes', G),
   use_module(G).

stem(Problem, Stem) :-
    fixture_root(R),
    directory_file_path(R, Problem, Dir),
    directory_file_path(Dir, Problem, Stem).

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
    stem(P, Stem),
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
    stem(animals, A), stem(trains, Tr),
    learn_stem(A, [], T0, N0),
    learn_stem(Tr, [], _, _),
    learn_stem(A, [], T1, N1),
    learn_stem(A, [proof_inferences=100000], T2, N2),
    assertion(same(T0-N0, T1-N1)),
    assertion(same(T0-N0, T2-N2)).

% The proofs of the jobs above stopped at no bound.
test(no_limit_hits) :-
    aleph_coverage:limit_hits(H),
    assertion(H =:= 0).

:- end_tests(aleph_split).
