/*  aleph_run_state: one record per engine run. Two runs back to back in
    one thread give what a run in a fresh thread gives (theory, clauses
    constructed, cover cache hits, limit hits, rule covers); counts made
    between runs go to the last run and not to the next; a thread's runs
    do not touch another's; the record is released when its run fails,
    raises or ends, and an enclosing run's is put back.

    swipl -p foreign=build/lib -p library=aleph -g "load_test_files([])" \
          -g run_tests -t halt tests/prolog/test_aleph_run_state.pl
*/
:- module(test_aleph_run_state, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply), [exclude/3]).
:- use_module(library(aleph)).
:- use_module(library(aleph_run_state)).
:- use_module(aleph_fixtures).

%   aleph_induce/2 on trains after a fresh read_all: the theory and the
%   run's summary, but its settings and CPU times.
trains_run(Theory-Stats) :-
    read_fixture(trains),
    quietly(aleph_induce([verbose=0], Theory)),
    run_stats(Stats).

run_stats(Stats) :-
    aleph_run_summary(S),
    exclude(varying, S, Stats).

varying(settings(_)).
varying(cpu_time(_)).
varying(saturation_cputime(_)).
varying(search_cputime(_)).

%   A reduce on trains whose proof bound stops some proofs: the bottom
%   clause saturated with the default bound, the search with 5.
bounded_reduce :-
    read_fixture(trains),
    quietly(( sat(1), set(proof_inferences, 5), reduce(_) )).

in_fresh_thread(Goal, Result) :-
    thread_self(Me),
    thread_create(( call(Goal, R), thread_send_message(Me, fresh(R)) ), Id),
    thread_join(Id, Status),
    assertion(Status == true),
    thread_get_message(fresh(Result)).

summary_value(Key, V) :-
    aleph_run_summary(S),
    T =.. [Key, V],
    memberchk(T, S).

:- begin_tests(aleph_run_state).

test(second_run_is_as_a_fresh_one) :-
    bounded_reduce,
    summary_value(kind, K), assertion(K == reduce),
    summary_value(limit_hits, H), assertion(H > 0),
    trains_run(Second),
    in_fresh_thread(trains_run, Fresh),
    assertion(Second =@= Fresh),
    Second = [Rule]-Stats,
    assertion(Rule =@= (eastbound(A) :- has_car(A, B), short(B), closed(B))),
    assertion(memberchk(limit_hits(0), Stats)),
    memberchk(clauses_constructed(N), Stats), assertion(N > 0),
    assertion(memberchk(searches(1), Stats)).       % one seed: its clause covers all 5

test(two_runs_in_a_row_agree) :-
    trains_run(First),
    trains_run(Second),
    assertion(First =@= Second).

% rule_cover/3 after a run proves outside any run: its stopped proofs
% go to the last run's count, and the next run starts from zero.
test(counts_between_runs_go_to_the_last_run) :-
    trains_run([C]-_),
    summary_value(limit_hits, H0), assertion(H0 == 0),
    set(proof_inferences, 1),
    rule_cover(C, P, _),
    assertion(P == 0),
    summary_value(limit_hits, H1), assertion(H1 > 0),
    summary_value(kind, K), assertion(K == cover),
    trains_run(_-Stats),
    assertion(memberchk(limit_hits(0), Stats)).

test(another_threads_run_leaves_this_ones_summary) :-
    trains_run(_-Before),
    in_fresh_thread([H]>>( bounded_reduce, summary_value(limit_hits, H) ), HT),
    assertion(HT > 0),
    run_stats(After),
    assertion(After =@= Before).

test(summary_keeps_the_runs_settings) :-
    read_fixture(trains),
    quietly(aleph_induce([verbose=0, clauselength=3], _)),
    summary_value(settings, S),
    assertion(memberchk(clauselength-3, S)),
    setting(clauselength, Now),
    assertion(Now \== 3).

test(a_new_problem_forgets_the_last_run) :-
    trains_run(_),
    read_fixture(trains),
    aleph_run_summary(S),
    assertion(memberchk(kind(none), S)),
    assertion(memberchk(clauses_constructed(0), S)),
    aleph_rule_covers(Cs),
    assertion(Cs == []).

test(record_released_when_the_run_raises) :-
    read_fixture(trains, [caching=true, inducetime=100]),
    catch(with_aleph_run(cover,
                         ( run_cover_cache(C0), run_deadline(D0),
                           run_count(limit_hits, 3),
                           throw(stop(C0, D0)) )),
          stop(C, D), true),
    assertion(C \== none),
    assertion(number(D)),
    assertion(\+ in_aleph_run),
    run_cover_cache(C1), assertion(C1 == none),
    run_deadline(D1), assertion(D1 == inf),
    summary_value(kind, K), assertion(K == cover),
    summary_value(limit_hits, H), assertion(H == 3).

test(record_released_when_the_run_fails) :-
    read_fixture(trains),
    assertion(\+ with_aleph_run(max, ( run_count(clauses_constructed, 4), fail ))),
    assertion(\+ in_aleph_run),
    summary_value(clauses_constructed, N), assertion(N == 4).

test(an_inner_run_puts_the_outer_back) :-
    read_fixture(trains),
    with_aleph_run(max,
                   ( run_count(clauses_constructed, 2),
                     with_aleph_run(reduce, run_count(clauses_constructed, 5)),
                     summary_value(kind, Inner),
                     run_statistic(clauses_constructed, N) )),
    assertion(Inner == reduce),
    assertion(N == 2),
    summary_value(kind, K), assertion(K == max),
    summary_value(clauses_constructed, NO), assertion(NO == 2).

test(no_flush_inside_a_run, [error(permission_error(flush, aleph_caches, running))]) :-
    read_fixture(trains),
    with_aleph_run(tree, aleph_flush_caches).

test(unknown_kind, [error(domain_error(aleph_run_kind, walk))]) :-
    with_aleph_run(walk, true).

:- end_tests(aleph_run_state).
