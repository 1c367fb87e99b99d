/*  Tests of library(plocrl/proof_timer): within a batch, each proof is
    stopped after its limit as call_with_time_limit/2 stops it, however
    long the batch or the time between proofs; outside a batch
    timed_proof/2 is call_with_time_limit/2.
*/
:- module(test_proof_timer, []).
:- use_module(library(plunit)).
:- use_module(library(plocrl/proof_timer)).
:- use_module(library(time), [current_alarm/4]).
:- use_module(library(aggregate), [aggregate_all/3]).

%   Busy for Seconds of wall time (no sleep: the alarm must interrupt
%   running Prolog code).
busy(Seconds) :-
    get_time(T0),
    repeat,
    get_time(T),
    T - T0 >= Seconds,
    !.

%   ok, fail or timeout.
outcome(Limit, Goal, O) :-
    catch(( timed_proof(Limit, Goal) -> O = ok ; O = fail ),
          time_limit_exceeded, O = timeout).

:- begin_tests(plocrl_proof_timer).

test(each_proof_its_limit) :-
    with_proof_timer(0.3,
                     findall(O, ( member(D, [0.05, 0.1, 0.45, 0.05, 0.5, 0.1]),
                                  outcome(0.3, busy(D), O) ),
                             Os)),
    assertion(Os == [ok, ok, timeout, ok, timeout, ok]).

test(fails_and_succeeds_as_the_goal) :-
    with_proof_timer(1,
                     ( outcome(1, fail, O1), outcome(1, true, O2),
                       outcome(1, member(_, [a, b]), O3) )),
    assertion([O1, O2, O3] == [fail, ok, ok]).

test(time_between_proofs_does_not_count) :-
    with_proof_timer(0.2,
                     ( busy(0.5),               % the alarm fires with no proof running
                       outcome(0.2, busy(0.1), O1),
                       busy(0.3),
                       outcome(0.2, busy(0.1), O2),
                       outcome(0.2, busy(0.4), O3) )),
    assertion([O1, O2, O3] == [ok, ok, timeout]).

test(many_proofs_one_alarm) :-
    aggregate_all(count, current_alarm(_, _:_, _, _), Before),
    with_proof_timer(10,
                     ( forall(between(1, 20000, _), timed_proof(10, true)),
                       timed_proof(10, aggregate_all(count, current_alarm(_, _:_, _, _), During)) )),
    aggregate_all(count, current_alarm(_, _:_, _, _), After),
    assertion(During =:= Before + 1),       % the batch's alarm, none of the proof's own
    assertion(After =:= Before).

test(outside_a_batch) :-
    outcome(0.2, busy(0.4), O1),
    outcome(0.2, busy(0.05), O2),
    assertion([O1, O2] == [timeout, ok]).

test(another_limit_in_a_batch) :-
    with_proof_timer(10, outcome(0.2, busy(0.4), O)),
    assertion(O == timeout).

test(nested_batch, [error(permission_error(nest, proof_timer, 1))]) :-
    with_proof_timer(1, with_proof_timer(1, true)).

test(bad_limit, [error(domain_error(positive_time_limit, 0))]) :-
    with_proof_timer(0, true).

test(batch_ends_clean) :-
    catch(with_proof_timer(1, throw(stop)), stop, true),
    with_proof_timer(1, outcome(1, true, O)),
    assertion(O == ok).

test(in_proof_timer_makes_a_batch_or_joins_one) :-
    aggregate_all(count, current_alarm(_, _:_, _, _), Before),
    in_proof_timer(10, timed_proof(10, aggregate_all(count, current_alarm(_, _:_, _, _), Alone))),
    with_proof_timer(10,
                     in_proof_timer(10, ( timed_proof(10, aggregate_all(count, current_alarm(_, _:_, _, _), Within)),
                                          outcome(0.2, busy(0.4), O) ))),
    aggregate_all(count, current_alarm(_, _:_, _, _), After),
    assertion(Alone =:= Before + 1),        % a batch of its own: one alarm
    assertion(Within =:= Before + 1),       % the caller's batch, no nesting error
    assertion(O == timeout),                % another limit within it: its own alarm
    assertion(After =:= Before).

test(in_proof_timer_bad_limit, [error(domain_error(positive_time_limit, -1))]) :-
    in_proof_timer(-1, true).

:- end_tests(plocrl_proof_timer).
