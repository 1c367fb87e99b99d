:- module(plocrl_proof_timer,
          [ with_proof_timer/2,     % +Limit, :Goal
            in_proof_timer/2,       % +Limit, :Goal
            timed_proof/2           % +Limit, :Goal
          ]).
:- autoload(library(time), [alarm/4, install_alarm/2, uninstall_alarm/1, remove_alarm/1,
                            call_with_time_limit/2]).
:- autoload(library(error), [must_be/2, domain_error/2, permission_error/3]).

/** <module> Many proofs, each limited in time, with one alarm

call_with_time_limit/2 makes, installs and removes an alarm for every
call: some 10 microseconds, more than most clause proofs of a multi-class
decision take (a third of the decision's time in a uw_config5 run, 119 023
proofs). Within with_proof_timer(Limit, Goal), timed_proof(Limit, G) is
call_with_time_limit(Limit, G) with the batch's one alarm instead: each
proof only notes when it started.

Why it is exact (to the alarm's latency): the alarm is always due at or
before Limit seconds after the start of the running proof and of every
later one. It is first due Limit after the batch starts. When it fires
and a proof has run Limit seconds, that proof is stopped (as
call_with_time_limit/2 stops it: time_limit_exceeded), and the alarm is
due Limit after that; when the running proof has run less, it is due at
that proof's Limit; when no proof is running, Limit from now. So it fires
about once per Limit seconds, not once per proof.

The state is the calling thread's (global variables), so each thread of a
concurrent decision has a batch of its own. Within a batch of another
limit, or outside a batch, timed_proof/2 is call_with_time_limit/2.
*/

:- meta_predicate
    with_proof_timer(+, 0),
    in_proof_timer(+, 0),
    timed_proof(+, 0).

%!  with_proof_timer(+Limit, :Goal) is semidet.
%
%   Runs Goal (as once/1) with one alarm for the timed_proof/2 calls of
%   limit Limit it makes.
%
%   @error domain_error(positive_time_limit, Limit)
%   @error permission_error(nest, proof_timer, Limit) in a batch already
with_proof_timer(Limit, Goal) :-
    must_be(number, Limit),
    (   Limit > 0 -> true ; domain_error(positive_time_limit, Limit) ),
    (   nb_current(plocrl_proof_timer, timer(_, _))
    ->  permission_error(nest, proof_timer, Limit)
    ;   true
    ),
    setup_call_cleanup(
        ( alarm(Limit, proof_timer_fired, Id, [remove(false)]),
          nb_setval(plocrl_proof_start, none),
          nb_setval(plocrl_proof_timer, timer(Id, Limit)) ),
        once(Goal),
        ( nb_setval(plocrl_proof_timer, none),
          remove_alarm(Id) )).

%!  in_proof_timer(+Limit, :Goal) is semidet.
%
%   with_proof_timer(Limit, Goal), or once(Goal) within a batch already:
%   its proofs keep that batch's alarm (or make their own, for another
%   limit). For a library's few proofs that a caller may or may not run
%   in a batch of its own (library(plocrl/classify)'s decision on one
%   region set: a clause's proof with an alarm of its own cost a fifth of
%   the decision).
in_proof_timer(Limit, Goal) :-
    (   nb_current(plocrl_proof_timer, timer(_, _))
    ->  once(Goal)
    ;   with_proof_timer(Limit, Goal)
    ).

%!  timed_proof(+Limit, :Goal) is semidet.
%
%   Goal, as once/1, stopped by time_limit_exceeded after Limit seconds
%   (call_with_time_limit/2), with the batch's alarm in a batch of
%   limit Limit.
timed_proof(Limit, Goal) :-
    (   nb_current(plocrl_proof_timer, timer(_, L)), L =:= Limit
    ->  get_time(Start),
        nb_setval(plocrl_proof_start, Start),
        %   the proof ends (start none) within the catch: the alarm
        %   throws only while a proof runs
        catch(( once(Goal)
              ->  nb_setval(plocrl_proof_start, none)
              ;   nb_setval(plocrl_proof_start, none), fail
              ),
              time_limit_exceeded,
              ( nb_setval(plocrl_proof_start, none),
                throw(time_limit_exceeded) ))
    ;   call_with_time_limit(Limit, Goal)
    ).

%   The alarm of a batch: stops a proof that ran its limit (due again a
%   limit from now, for the next one), else is due again at the running
%   proof's limit, or a limit from now.
proof_timer_fired :-
    (   nb_current(plocrl_proof_timer, timer(Id, Limit))
    ->  get_time(Now),
        nb_getval(plocrl_proof_start, Start),
        (   Start == none
        ->  rearm(Id, Limit)
        ;   Left is Start + Limit - Now,
            (   Left =< 0
            ->  rearm(Id, Limit),
                throw(time_limit_exceeded)
            ;   rearm(Id, Left)
            )
        )
    ;   true
    ).

%   A fired alarm counts as installed until it is uninstalled.
rearm(Id, Time) :-
    uninstall_alarm(Id),
    install_alarm(Id, Time).
