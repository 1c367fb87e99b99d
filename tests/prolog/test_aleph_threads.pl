/*  The ILP engine in several threads at once: each thread reads and learns
    its own problem, and gets exactly the theory (and test/4 counts) it gets
    alone. The threads meet at a barrier between read_all, induce and test,
    so each step of one runs after the other's read_all: with shared state
    the second read_all would replace the first thread's problem.

    swipl -p library=aleph -g "load_test_files([])" -g run_tests -t halt \
          tests/prolog/test_aleph_threads.pl
*/
:- module(test_aleph_threads, []).
:- use_module(library(plunit)).
:- use_module(library(aleph)).
:- use_module(aleph_fixtures, [fixture_stem/2]).
:- use_module(library(lists)).
:- use_module(library(apply)).

file(Problem, Ext, File) :-
    fixture_stem(Problem, Stem),
    file_name_extension(Stem, Ext, File).

%   One round of a problem: its theory, each clause's cover, and test/4 on
%   the positive and negative files. Barrier goals run between the steps.
round(Problem, Sync, result(Theory, Covers, TP-NP, FP-NN)) :-
    fixture_stem(Problem, Stem),
    file(Problem, f, FF), file(Problem, n, NF),
    with_output_to(string(_),
                   ( read_all(Stem),
                     call(Sync),
                     aleph_induce([verbose=0], Theory),
                     call(Sync),
                     maplist([C, P-N]>>rule_cover(C, P, N), Theory, Covers),
                     test(FF, noshow, TP, NP),
                     test(NF, noshow, FP, NN) )).

same_result(result(T1, C1, A1, B1), result(T2, C2, A2, B2)) :-
    length(T1, N), length(T2, N),
    maplist([X, Y]>>(X =@= Y), T1, T2),
    C1 == C2, A1 == A2, B1 == B2.

%   A barrier of two threads through the main thread: each worker says it
%   is there and waits to be let go.
barrier(Main) :-
    thread_self(Me),
    thread_send_message(Main, at_barrier(Me)),
    thread_get_message(Me, go, [timeout(300)]).

release(Workers) :-
    thread_self(Main),
    % a worker that failed never comes: time out rather than hang
    forall(member(_, Workers), thread_get_message(Main, at_barrier(_), [timeout(300)])),
    forall(member(W, Workers), thread_send_message(W, go)).

worker(Main, Problem, Rounds, Results) :-
    length(Results, Rounds),
    maplist([R]>>round(Problem, barrier(Main), R), Results).

:- begin_tests(aleph_threads).

test(engine_state_thread_local) :-
    % the runner's test for dropping its engine mutex
    assertion(predicate_property(aleph_state:example_(_, _, _), thread_local)),
    assertion(predicate_property(aleph_settings:setting_(_, _), thread_local)).

test(new_thread_has_default_settings,
     [cleanup(noset(clauselength))]) :-
    set(clauselength, 7),
    % the thread starts from the defaults, and its set/2 stays its own
    thread_create(( setting(clauselength, 4), setting(nodes, 5000),
                    set(clauselength, 2), setting(clauselength, 2) ), Id, []),
    thread_join(Id, St),
    assertion(St == true),
    assertion(setting(clauselength, 7)).

test(two_problems_concurrently) :-
    round(trains, true, Trains),
    round(grandparent, true, Grand),
    Trains = result(TT, _, _, _), Grand = result(GT, _, _, _),
    assertion(TT = [(eastbound(_) :- _)]),
    assertion(GT = [(grandparent(_, _) :- _)]),
    thread_self(Main),
    Rounds = 3,
    thread_create(( worker(Main, trains, Rounds, Rs1),
                    maplist(same_result(Trains), Rs1) ), A, []),
    thread_create(( worker(Main, grandparent, Rounds, Rs2),
                    maplist(same_result(Grand), Rs2) ), B, []),
    Steps is 2*Rounds,
    forall(between(1, Steps, _), release([A, B])),
    thread_join(A, SA), thread_join(B, SB),
    assertion(SA == true),
    assertion(SB == true).

test(main_problem_survives_a_thread) :-
    % the main thread's problem is untouched by a thread's read_all
    round(trains, true, Alone),
    fixture_stem(trains, TS), fixture_stem(grandparent, GS),
    with_output_to(string(_), read_all(TS)),
    aleph_state:problem_module(M0),
    thread_create(( with_output_to(string(_),
                                   ( read_all(GS), aleph_induce([verbose=0], _) )),
                    aleph_state:problem_module(M1), M1 \== M0 ), Id, []),
    thread_join(Id, St),
    assertion(St == true),
    aleph_state:problem_module(M0b),
    assertion(M0b == M0),
    with_output_to(string(_), aleph_induce([verbose=0], T)),
    Alone = result(TA, _, _, _),
    assertion(maplist([X, Y]>>(X =@= Y), T, TA)).

test(thread_problem_module_dropped_at_exit) :-
    fixture_stem(grandparent, GS),
    thread_create(( with_output_to(string(_), read_all(GS)),
                    aleph_state:problem_module(M),
                    thread_self(Me),
                    thread_send_message(main, module(Me, M)) ), Id, []),
    thread_get_message(main, module(Id, M), [timeout(60)]),
    thread_join(Id, St),
    assertion(St == true),
    assertion(\+ current_module(M)).

:- end_tests(aleph_threads).
