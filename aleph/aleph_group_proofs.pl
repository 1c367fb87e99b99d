:- module(aleph_group_proofs,
          [ goal_components/3,      % +Head, +Goals, -Components
            split_proving/0,
            with_goal_groups/3,     % +Components, -Groups, :Goal
            groups_cover/8,         % +Groups, +Known, +Type, +Ids, +Max, -Covered, -Count, -Rest
            set_search_head/1       % +Head
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
% Every library predicate is imported, none autoloaded (see aleph_coverage).
:- use_module(library(lists), [append/3, member/2, nth0/3]).
:- use_module(library(apply), [maplist/3, foldl/4]).
:- use_module(library(pairs), [pairs_values/2]).
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_group_cache).
:- use_module(aleph_join, []).
:- use_module(aleph_native, [group_split/10, group_results_set/4, group_results_unary/3]).
:- use_module(aleph_proof_error, [proof_error/1]).
:- use_module(aleph_run_state, [run_count/2]).

/** <module> Group proofs: a clause proved as independent goal groups

Once the head is bound to a ground example, a body whose goals fall into
groups sharing no variable but the head's succeeds exactly when each
group succeeds on its own. So the `groups` strategy of
aleph_coverage:clause_cover/5 proves each group once, within the proof
bound, and a refinement proves only its new literal's group on the
examples its parent covers. Callers prove clauses through clause_cover/5;
this module makes the groups it proves (with_goal_groups/3) and walks the
examples over them (groups_cover/8).

A group's result on an example does not depend on the clause around it,
so it is kept, by the group up to renaming, in the group cache
(aleph_group_cache): a group met again, in another clause, search,
induce or problem of the same background, is not proved again on an
example it was proved on. A group proof that finished within the bound
has the result the whole body's proof would have had; the two can differ
only where the whole body's proof ran out of inferences
(aleph_coverage:limit_hits/1 counts those of the groups).
*/

:- meta_predicate with_goal_groups(+, -, 0).

%!  goal_components(+Head, +Goals, -Components) is det.
%
%   Components = comps(Comps, []) as aleph_refine:sb_components/5 gives
%   them for a clause the search made, for any clause (a theory's rule):
%   Goals split into the groups that share no variable but Head's, each
%   group in clause order, the groups in the order of their first goal;
%   a goal with no variable of its own is a group alone.
goal_components(H, Gs, comps(Comps, [])) :-
    term_variables(H, HVs),
    foldl(add_goal(HVs), Gs, 0-[], _-Groups0),
    msort(Groups0, Groups),         % g(First, _, _): by first goal
    maplist(group_goals, Groups, Comps).

%   Groups g(First, Vars, IGoals), latest first: the groups Goal shares a
%   variable with are merged with it.
add_goal(HVs, G, I0-Gr0, I-Gr) :-
    I is I0 + 1,
    term_variables(G, Vs0),
    exclude_vars(Vs0, HVs, Vs),
    (   Vs == []
    ->  Gr = [g(I, [], [I-G])|Gr0]
    ;   merge_groups(Gr0, Vs, g(I, Vs, [I-G]), Merged, Rest),
        Gr = [Merged|Rest]
    ).

merge_groups([], _, M, M, []).
merge_groups([g(F, GVs, IGs)|Gr], Vs, M0, M, Rest) :-
    (   member(V, Vs), var_in(V, GVs)
    ->  M0 = g(F0, Vs0, IGs0),
        F1 is min(F, F0),
        append(GVs, Vs0, Vs1),
        append(IGs, IGs0, IGs1),
        merge_groups(Gr, Vs, g(F1, Vs1, IGs1), M, Rest)
    ;   Rest = [g(F, GVs, IGs)|Rest1],
        merge_groups(Gr, Vs, M0, M, Rest1)
    ).

exclude_vars([], _, []).
exclude_vars([V|Vs], HVs, Out) :-
    (   var_in(V, HVs) -> Out = Out1 ; Out = [V|Out1] ),
    exclude_vars(Vs, HVs, Out1).

var_in(V, [W|Ws]) :- ( V == W -> true ; var_in(V, Ws) ).

group_goals(g(_, _, IGs), Gs) :-
    keysort(IGs, Sorted),
    pairs_values(Sorted, Gs).

%!  split_proving is semidet.
%
%   The current problem's clauses may be proved by their goal groups:
%   split_proofs, a target that is not recursive, and the head bound to
%   ground terms by every example.
split_proving :-
    setting(split_proofs, true),
    \+ ( target(T), determination_(T, T) ),
    forall(member(Ty, [pos, neg, rand]),
           ( examples_array(Ty, A), ground(A) )).

%!  with_goal_groups(+Components, -Groups, :Goal) is semidet.
%
%   Goal with Groups the groups of the candidate's goals split into
%   Components = comps(Comps, New) (aleph_refine:sb_components/5 or
%   goal_components/3; New the new literal's group, [] if none), their
%   records found once in the group cache for every clause_cover/5 call
%   of Goal with the strategy groups(Groups, Known). The clauses compiled
%   for the groups are retracted when Goal ends.
%   @error existence_error(group_cache, active) when no group cache is
%   active.
with_goal_groups(Comps, Groups, Goal) :-
    setup_call_cleanup(goal_groups(Comps, Groups),
                       once(Goal),
                       release_groups(Groups)).

goal_groups(comps(Comps, New), groups(Recs, Hs, NewIx)) :-
    b_getval('$aleph_candidate', cand(H, _)),
    problem_module(M),
    (   group_cache(XC) -> true ; throw(error(existence_error(group_cache, active), _)) ),
    search_head_terms(H, HTs),
    comp_records(Comps, M, HTs, XC, Recs, Hs),
    new_index(Recs, New, 0, NewIx).

release_groups(groups(Recs, _, _)) :-
    forall(( member(rec(_, _, b(_, Ref)), Recs), Ref = g(M, Id) ),
           retractall(M:'$aleph_group'(Id, _))).

%!  groups_cover(+Groups, +Known, +Type, +Ids, +Max, -Covered, -Count, -Rest) is det.
%
%   The `groups(Groups, Known)` strategy of aleph_coverage:clause_cover/5
%   (call that): Covered, Count and Rest as there, Max an integer, Known
%   an integer or all.
groups_cover(groups(Recs, Hs, NewIx), Known, Type, Ids, Max, Cov, Count, Rest) :-
    examples_array(Type, Arr),
    setting(proof_inferences, L),
    (   Known == all -> K = 0x7fffffffffff ; K = Known ),
    b_getval('$aleph_candidate', cand(H, _)),
    group_cache(XC),
    example_xids(XC, Type, XIds),
    search_head_match(H, Type, Match),
    group_results(XC, R),
    W = walk(R, Hs, NewIx, Max, XIds, Match, Recs, Arr, L, H),
    walk(W, Ids, K, 0, Cov, Count, Rest).

%   The examples walked in C++ (aleph_native's group_split/10) over what
%   each group is known to prove: the first K are covered by the parent,
%   so only the new group must prove them; the others must match the head
%   and be proved by every group. Where a group's result on an example is
%   not known, the walk stops, the group is proved on it here (and its
%   result kept), and the walk goes on from that example. Testing stops
%   once the count exceeds Max.
walk(W, Ids, K, N0, Cov, N, Rest) :-
    W = walk(R, Hs, New, Max, XIds, Match, Recs, Arr, L, H),
    group_split(R, Hs, New, Ids, K, Max, N0, XIds, Match, Result),
    (   Result = done(Cov, N, Rest)
    ->  true
    ;   Result = unknown(G, I, XI, Cov, Tail, N1, K1, Is),
        nth0(G, Recs, rec(Gs, Handle, B)),
        arg(I, Arr, E),
        (   record_proves(B, Handle, Gs, XI, E, L, H) -> P = true ; P = false ),
        group_results_set(R, Handle, XI, P),
        walk(W, Is, K1, N1, Tail, N, Rest)
    ).

%!  set_search_head(+Head) is det.
%
%   What the group proofs need of the head of a search's clauses, found
%   once when the search starts: every candidate has the bottom's head
%   term itself (sb_candidate/5), so it is kept with that term (b_setval/2:
%   no copy, so == tells the same head). That is the head's terms at its
%   variable places (head_terms/2, the first part of a group's key) and,
%   for each example set, which examples the head unifies with: `any`
%   when it unifies with every one (most problems: class(ball, A) and
%   examples class(ball, Set)), else m(F1, ..., Fn), Fi 1 when it
%   unifies with example i, else 0.
set_search_head(H) :-
    head_terms(H, HTs),
    findall(T-Match, ( member(T, [pos, neg, rand]), head_match(H, T, Match) ), Tests),
    b_setval('$aleph_search_head', H-head(HTs, Tests)).

head_match(H, Type, Match) :-
    examples_array(Type, Arr),
    (   \+ ( compound(Arr), arg(_, Arr, E), H \= E )     % no examples: e
    ->  Match = any
    ;   Arr =.. [_|Es],
        maplist(unifies_flag(H), Es, Fs),
        Match =.. [m|Fs]
    ).

unifies_flag(H, E, F) :- ( H \= E -> F = 0 ; F = 1 ).

%   The head terms of H, and which examples of Type it unifies with
%   (head_match/3): kept by set_search_head/1 for the search's head.
search_head_terms(H, HTs) :-
    (   nb_current('$aleph_search_head', H0-head(HTs0, _)), H0 == H
    ->  HTs = HTs0
    ;   head_terms(H, HTs)
    ).

search_head_match(H, Type, Match) :-
    (   nb_current('$aleph_search_head', H0-head(_, Tests)), H0 == H
    ->  memberchk(Type-Match, Tests)
    ;   head_match(H, Type, Match)
    ).

%   Group B (goals Gs) proves example E (id XI in the group cache): by
%   the element join (aleph_join) when it fits, else (or when the join
%   leaves the example to Prolog) by a clause compiled for it (on its
%   first proof, retracted when with_goal_groups/3 ends), not by calling
%   its goals in turn.
record_proves(B, Handle, Gs, XI, E, L, H) :-
    group_prover(B, Handle, H, Gs, G),
    prove_group(G, L, E, XI, B, H, Gs).

%   A group's prover: its element join (aleph_join) when it fits and the
%   `element_join` setting is true, else its compiled clause. The join of
%   one variable with unary tests only is noted in the group's record
%   (Handle), whose walk then decides the group from its tables.
group_prover(B, Handle, H, Gs, P) :-
    arg(1, B, P0),
    (   P0 \== none
    ->  P = P0
    ;   setting(element_join, true),
        aleph_state:problem_module(M),
        group_cache(XC), arg(7, XC, Store),
        aleph_join:plan(M, H, Gs, Store, Plan)
    ->  nb_setarg(1, B, j(Plan)),
        arg(1, B, P),               % the stored copy, read without copying
        (   Plan = unary(_, _, Us)
        ->  findall(Id, member(u(Id, _, _, _), Us), Ids),
            group_results(XC, R),
            group_results_unary(R, Handle, Ids)
        ;   true
        )
    ;   group_goal(B, H, Gs, P)
    ).

%   The join decides, or leaves the example to the compiled clause (the
%   list is not a ground proper list, a test raised an error, a table
%   line or the join ran out of inferences).
prove_group(j(Plan), L, E, XI, B, H, Gs) :- !,
    aleph_join:join_proves(Plan, L, E, XI, R),
    (   R == true -> true
    ;   R == false -> fail
    ;   compiled_goal(B, H, Gs, G),
        proves_group(L, G, E)
    ).
prove_group(G, L, E, _, _, _, _) :-
    proves_group(L, G, E).

compiled_goal(B, H, Gs, G) :-
    arg(2, B, G0),
    (   G0 == none
    ->  compile_group(H, Gs, G),
        nb_setarg(2, B, G)
    ;   G = G0
    ).

%   '$aleph_group'(Id, Example) :- Goals, in the problem module (each
%   thread has its own; a temporary module cannot be referenced by a
%   clause reference, so the clause is retracted by its Id).
group_goal(B, H, Gs, G) :-
    arg(1, B, G0),
    (   G0 == none
    ->  compile_group(H, Gs, G),
        nb_setarg(1, B, G),
        nb_setarg(2, B, G)
    ;   G = G0
    ).

compile_group(H, Gs, g(M, Id)) :-
    aleph_state:problem_module(M),
    flag(aleph_group_id, Id, Id + 1),
    list_conj_(M, Gs, Body),
    assertz(M:('$aleph_group'(Id, H) :- Body)).

%   The body in M: M's own goals unqualified (a clause may not name a
%   temporary module).
list_conj_(_, [], true).
list_conj_(M, [G], U) :- !, unqualify(M, G, U).
list_conj_(M, [G|Gs], (U, B)) :- unqualify(M, G, U), list_conj_(M, Gs, B).

unqualify(M, Q, G) :-
    (   Q = M1:G0, M1 == M -> G = G0 ; G = Q ).

%   A group proof stopped by the bound counts in the limit hits
%   (aleph_coverage:limit_hits/1).
proves_group(inf, g(M, Id), E) :- !,
    catch(M:'$aleph_group'(Id, E), Err, proof_error(Err)), !.
proves_group(L, g(M, Id), E) :-
    catch(call_with_inference_limit(M:'$aleph_group'(Id, E), L, R), Err, proof_error(Err)),
    (   R == inference_limit_exceeded
    ->  run_count(limit_hits, 1), fail
    ;   !
    ).

%   rec(Goals, Handle, b(Prover, Compiled)) per group, and the list of
%   the Handles: Handle the group's record in the group cache's results
%   (what it is known to prove, by example id); Prover its join plan
%   j(Plan) or its compiled clause g(M, Id), Compiled the compiled clause
%   (none until made), retracted when with_goal_groups/3 ends.
comp_records([], _, _, _, [], []).
comp_records([Gs|Cs], M, HTs, XC, [rec(Gs, H, b(none, none))|Rs], [H|Hs]) :-
    group_key(M, HTs, Gs, Key),
    group_handle(XC, Key, H),
    comp_records(Cs, M, HTs, XC, Rs, Hs).

%   The index (0 up) of the new literal's group New in Recs, -1 if none.
new_index([], _, _, -1).
new_index([rec(Gs, _, _)|Rs], New, I, Ix) :-
    (   Gs == New -> Ix = I ; I1 is I + 1, new_index(Rs, New, I1, Ix) ).
