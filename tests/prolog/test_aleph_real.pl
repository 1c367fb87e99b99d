/*  The ILP engine's speed machinery on real region sets: uw-objects crops
    (balls against cereal boxes and coffee mugs, every 60th frame), the
    configuration 5 spec with the lazy plocrl features. The cover cache
    (within searches, and across them with caching) and the ordering of
    the negatives must not change the theory or the clauses counted, and
    inducetime must bound a class.

    swipl -p library=prolog -p library=aleph -p foreign=BUILD/lib \
          -g "load_test_files([])" -g run_tests -t halt tests/prolog/test_aleph_real.pl
*/
:- module(test_aleph_real, [test_aleph_real/0]).
:- use_module(library(plunit)).
:- use_module(library(plocrl)).
:- use_module(library(aleph)).
:- use_module(plocrl/support).

test_aleph_real :- run_tests([aleph_real]).

:- initialization(use_temp_cache(_)).

%   One problem folder for the whole file: ball.b (config5), .f, .n of
%   every 60th crop.
problem_stem(Stem) :- ball_problem(60, aleph_real, Stem).

learn_(Settings, Theory, Clauses, Hits, Wall) :-
    learn_(Settings, Theory, Clauses, Hits, Wall, _).

learn_(Settings, Theory, Clauses, Hits, Wall, Out) :-
    problem_stem(Stem),
    get_time(T0),
    with_output_to(string(Out), ( read_all(Stem), aleph_induce([verbose=0|Settings], Theory) )),
    get_time(T1), Wall is T1 - T0,
    aleph_state:clauses_constructed(Clauses),
    aleph_search:cover_cache_hits(Hits).

:- begin_tests(aleph_real).

test(cache_keeps_theory) :-
    learn_([caching=false], T0, N0, H0, _),
    learn_([caching=true], T1, N1, H1, _),
    assertion(T0 \== []),
    assertion(N0 == N1),
    assertion(maplist([A, B]>>(A =@= B), T0, T1)),
    % region variables of the seed make many clauses equal up to renaming
    assertion(H0 > N0 // 4),
    assertion(H1 >= H0).

% Without a node bound the first search of this class runs much longer
% than the half second allowed.
test(inducetime_bounds_a_class) :-
    learn_([verbose=1, inducetime=0.5, nodes=inf], _, _, _, Wall, Out),
    assertion(sub_string(Out, _, _, _, "[induce time bound reached]")),
    assertion(Wall < 5.0).

:- end_tests(aleph_real).
