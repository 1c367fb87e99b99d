:- module(aleph_coverage,
          [ install_problem/1,      % +Module
            install_theory/0,
            install_added/1,        % +K
            rec_call/3,             % +Module, +Goal, +Depth
            rewrite_body/4,         % +Target, +Body, +Depth, -Body1
            with_candidate/2,       % +Clause, :Goal
            set_candidate/2,        % +Head, +Goals
            reset_negative_hits/0,
            negative_order/2,       % +Ids, -Ordered
            covers/4,               % +Type, +Ids, +Max, -Cover
            covers_split/6,         % +Type, +Ids, +K, +Max, +Components, -Cover
            goal_components/3,      % +Head, +Goals, -Components
            candidate_covers/4,     % +PosIds, +NegIds, -PosCovered, -NegCovered
            split_proving/0,        % clauses are proved by goal groups
            split_groups/2,         % +Components, -Groups
            covers_groups/6,        % +Type, +Ids, +K, +Max, +Groups, -Cover
            release_groups/1,       % +Groups
            set_search_head/1,      % +Head
            limit_hits/1,           % -N
            with_comp_cache/1,      % :Goal
            prove_example/2,        % +Type, +Id
            theory_covers/1,        % +Example
            theory_bits/2,          % +Type, -Bits
            all_bits/2,             % +Type, -Bits
            bits_count/2,           % +Bits, -Count
            bits_list/2,            % +Bits, -Ids
            list_bits/2,            % +Ids, -Bits
            bounded_once/1,         % :Goal
            with_hypothesis/2,      % +Clause, :Goal
            theory_only/1           % :Goal
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
% Every library predicate is imported, none autoloaded: an engine's first
% autoload reads SWI-Prolog's library index, a few milliseconds of a
% small problem's cold run.
:- use_module(library(solution_sequences), [limit/2]).
:- use_module(library(lists), [append/3, nth0/3]).
:- use_module(library(apply), [maplist/3, foldl/4]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(library(pairs), [pairs_values/2]).
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_group_cache).
:- use_module(aleph_join, []).
:- use_module(aleph_native, [group_split/10, group_results_set/4, group_results_unary/3]).
:- use_module(aleph_proof_error, [proof_error/1]).
:- use_module(aleph_run_state, [run_count/2, run_statistic/2]).

/** <module> Coverage: which examples a clause proves

The cover loop keeps example sets as bitsets (bit I for example I); the
search as sorted lists of ids. A clause under test is held as its head and
a list of goals and proved on each example of the candidate set, every
proof bounded by the `proof_inferences` setting. Literals of the target
predicate are proved by rec_call/3: a positive example, or a clause of the theory so far or of the
candidate itself, to the recursion depth of the `depth` setting.

covers/4 stops as soon as the count passes a maximum (the noise bound for
negatives) and returns the untested examples with the covered ones, so a
refinement, whose cover is a subset, tests only those.
*/

:- meta_predicate with_candidate(+, 0), bounded_once(0), with_hypothesis(+, 0), with_comp_cache(0),
                  theory_only(0).
:- thread_local current_hypothesis/3, proving_theory_only/0.   % per learning thread

%!  install_problem(+Module) is det.
%
%   Prepares the engine's predicates in the problem module: positive
%   examples as `'$aleph_pos'/1` facts (for recursive literals) and
%   hypothesis/3 for integrity constraints.
install_problem(M) :-
    forall(member(P, ['$aleph_rec'/2, '$aleph_th'/1, '$aleph_pos'/1]),
           M:dynamic(P)),
    forall(example(pos, _, E), assertz(M:'$aleph_pos'(E))),
    (   current_predicate(M:hypothesis/3) -> true
    ;   M:assertz((hypothesis(H, B, L) :- aleph_coverage:current_hypothesis(H, B, L)))
    ).

%!  rec_call(+Module, +Goal, +Depth) is nondet.
%
%   Proves a literal of the target predicate from the positive examples or
%   the recursive clauses, Depth levels deep at most.
rec_call(M, G, D) :-
    D > 0,
    (   \+ proving_theory_only, M:'$aleph_pos'(G)
    ;   D1 is D - 1,
        M:'$aleph_rec'(G, D1)
    ).

%!  theory_only(:Goal) is semidet.
%
%   Goal with recursive literals proved by the theory alone, not by the
%   training positives (test/4 classifies new data so).
theory_only(Goal) :-
    setup_call_cleanup(assertz(proving_theory_only),
                       once(Goal),
                       retractall(proving_theory_only)).

%!  rewrite_body(+Target, +Body, +Depth, -Body1) is det.
%
%   Replaces literals of Target (Name/Arity) in Body by rec_call/3 goals.
rewrite_body(T, B, D, B1) :-
    (   determination_(T, T)
    ->  rewrite_(T, B, D, B1)
    ;   B1 = B      % not recursive: nothing to rewrite
    ).

rewrite_(_, true, _, true) :- !.
rewrite_(T, (A, B), D, (A1, B1)) :- !,
    rewrite_(T, A, D, A1),
    rewrite_(T, B, D, B1).
rewrite_(N/A, G, D, aleph_coverage:rec_call(M, G, D)) :-
    functor(G, N, A), !,
    aleph_state:problem_module(M).
rewrite_(_, G, _, G).

assert_rec(M, T, (H :- B)) :- !,
    rewrite_body(T, B, D, B1),
    assertz(M:('$aleph_rec'(H, D) :- B1)).
assert_rec(M, _, H) :-
    assertz(M:'$aleph_rec'(H, _)).

assert_top(M, Pred, T, (H :- B)) :- !,
    setting(depth, D),
    rewrite_body(T, B, D, B1),
    Head =.. [Pred, H],
    assertz(M:(Head :- B1)).
assert_top(M, Pred, _, H) :-
    Head =.. [Pred, H],
    assertz(M:Head).

%!  install_theory is det.
%
%   Compiles the current theory into the problem module, as
%   `'$aleph_th'/1` (top level proof) and `'$aleph_rec'/2` (recursive).
install_theory :-
    problem_module(M),
    retractall(M:'$aleph_th'(_)),
    retractall(M:'$aleph_rec'(_, _)),
    (   target(T) -> true ; T = none/0 ),
    forall(theory_clause(_, C, _),
           ( assert_top(M, '$aleph_th', T, C), assert_rec(M, T, C) )).

%!  install_added(+K) is det.
%
%   Compiles the theory's clauses after the first K into the problem
%   module, when clauses 1..K are installed already: what install_theory/0
%   does after clauses were only added, without compiling the others
%   again (a cover loop that adds a clause per seed would otherwise
%   compile its theory once per seed).
install_added(K) :-
    problem_module(M),
    (   target(T) -> true ; T = none/0 ),
    predicate_property(aleph_state:theory_(_, _, _), number_of_clauses(N)),
    K1 is K + 1,
    forall(( between(K1, N, I), theory_clause(I, C, _) ),
           ( assert_top(M, '$aleph_th', T, C), assert_rec(M, T, C) )).

%!  with_candidate(+Clause, :Goal) is semidet.
%
%   Runs Goal with Clause as the candidate that covers/4 proves. The
%   candidate is held as its head and a list of module-qualified goals (in
%   a backtrackable global variable, not copied), and proved by calling the
%   goals in turn: no clause is asserted and erased for every clause the
%   search evaluates. A recursive clause is also added to the recursive
%   clauses while Goal runs.
with_candidate(C, Goal) :-
    problem_module(M),
    (   target(T) -> true ; T = none/0 ),
    clause_head_body(C, H, B),
    setting(depth, D),
    rewrite_body(T, B, D, B1),
    body_goals(B1, M, Gs),
    b_setval('$aleph_candidate', cand(H, Gs)),
    (   determination_(T, T)
    ->  setup_call_cleanup(
            assert_rec_ref(M, T, C, Ref),
            once(Goal),
            erase(Ref))
    ;   once(Goal)
    ).

%!  set_candidate(+Head, +Goals) is det.
%
%   Makes Head and Goals (module-qualified, not recursive) the candidate
%   that covers/4 proves, until backtracking: the search's fast path for a
%   clause it built itself.
set_candidate(H, Gs) :-
    b_setval('$aleph_candidate', cand(H, Gs)).

clause_head_body((H :- B), H, B) :- !.
clause_head_body(H, H, true).

body_goals(true, _, []) :- !.
body_goals((A, B), M, Gs) :- !,
    body_goals(A, M, Gs0),
    body_goals(B, M, Gs1),
    append(Gs0, Gs1, Gs).
body_goals(G, M, [Q]) :-
    (   G = _:_ -> Q = G ; Q = M:G ).

prove_goals([]).
prove_goals([G|Gs]) :-
    call(G),
    prove_goals(Gs).

assert_rec_ref(M, T, (H :- B), Ref) :- !,
    rewrite_body(T, B, D, B1),
    assertz(M:('$aleph_rec'(H, D) :- B1), Ref).
assert_rec_ref(M, _, H, Ref) :-
    assertz(M:'$aleph_rec'(H, _), Ref).

%!  bounded_once(:Goal) is semidet.
%
%   Goal's first solution within the `proof_inferences` bound; errors count
%   as failure (a background predicate that raises proves nothing), except
%   those the background declares with aleph:propagate_error/1.
%   @error an error declared by aleph:propagate_error/1.
bounded_once(G) :-
    setting(proof_inferences, L),
    (   L == inf
    ->  catch(G, Err, proof_error(Err)), !
    ;   catch(call_with_inference_limit(G, L, R), Err, proof_error(Err)),
        R \== inference_limit_exceeded, !
    ).

%!  covers(+Type, +Ids, +Max, -Cover) is det.
%
%   Cover = cover(Covered, Count, Rest): Covered are the examples of Ids (a
%   sorted list) the candidate proves; testing stops once Count exceeds Max
%   (an integer or inf), leaving the untested examples in Rest ([] when
%   all were tested). Covered and Rest are sorted, and every Covered id is
%   smaller than every Rest id.

covers(Type, Ids, Max, cover(Cov, Count, Rest)) :-
    examples_array(Type, Arr),
    setting(proof_inferences, L),
    (   Max == inf -> Max1 = 0x7fffffffffff ; Max1 = Max ),
    b_getval('$aleph_candidate', cand(H, Gs)),
    Prover = plain(H, Gs),
    (   Type == neg, nb_current('$aleph_neg_hits', Hits), Hits \== none
    ->  covers_(Ids, Prover, Arr, L, Max1, 0, Cov, Count, Rest),
        count_hits(Cov, Hits)
    ;   covers_(Ids, Prover, Arr, L, Max1, 0, Cov, Count, Rest)
    ).

%!  covers_split(+Type, +Ids, +K, +Max, +Components, -Cover) is det.
%
%   As covers/4 for the candidate whose goals are split into
%   Components = comps(Comps, New) (aleph_refine:sb_components/5): each
%   group is proved on its own, once, within the proof bound. The first K
%   of Ids (K an integer or all) are known to be covered by the clause
%   without the new literal, so only its group New is proved on them.
%
%   A group's result on an example does not depend on the clause around
%   it, so it is kept, by the group up to renaming, in the group cache
%   (aleph_group_cache): a group met again, in another clause, search,
%   induce or problem of the same background, is not proved again on an
%   example it was proved on. A proof that finished within the
%   bound has the result the whole body's proof would have had; the two
%   can differ only where the whole body's proof ran out of inferences
%   (limit_hits/1 counts those of the groups).
covers_split(Type, Ids, K, Max, Components, Cover) :-
    split_groups(Components, Groups),
    covers_groups(Type, Ids, K, Max, Groups, Cover),
    release_groups(Groups).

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

%!  candidate_covers(+PosIds, +NegIds, -PosCovered, -NegCovered) is det.
%
%   The examples of PosIds and of NegIds (sorted) the candidate covers,
%   each one tested: by its goal groups (covers_groups/6, on the group
%   cache's results, the records found once for both sets) when
%   split_proving/0 and a group cache is active, else by the whole body
%   (covers/4).
candidate_covers(PL, NL, PC, NC) :-
    (   split_proving,
        group_cache(_)
    ->  b_getval('$aleph_candidate', cand(H, Gs)),
        goal_components(H, Gs, Comps),
        split_groups(Comps, Gr),
        covers_groups(pos, PL, 0, inf, Gr, cover(PC, _, _)),
        covers_groups(neg, NL, 0, inf, Gr, cover(NC, _, _)),
        release_groups(Gr)
    ;   covers(pos, PL, inf, cover(PC, _, _)),
        covers(neg, NL, inf, cover(NC, _, _))
    ).

%!  split_proving is semidet.
%
%   The current problem's clauses are proved by their goal groups (the
%   search's way, covers_split/6): split_proofs, a
%   target that is not recursive, and the head bound to ground terms by
%   every example.
split_proving :-
    setting(split_proofs, true),
    \+ ( target(T), determination_(T, T) ),
    forall(member(Ty, [pos, neg, rand]),
           ( examples_array(Ty, A), ground(A) )).

%!  split_groups(+Components, -Groups) is det.
%
%   The groups of the candidate's goals split into Components (as for
%   covers_split/6) with their records in the group cache, for
%   covers_groups/6 on each example set; release_groups/1 afterwards.
split_groups(comps(Comps, New), groups(Recs, Hs, NewIx)) :-
    b_getval('$aleph_candidate', cand(H, _)),
    problem_module(M),
    (   group_cache(XC) -> true ; throw(error(existence_error(group_cache, active), _)) ),
    search_head_terms(H, HTs),
    comp_records(Comps, M, HTs, XC, Recs, Hs),
    new_index(Recs, New, 0, NewIx).

%!  covers_groups(+Type, +Ids, +K, +Max, +Groups, -Cover) is det.
%
%   covers_split/6 with the groups of split_groups/2.
covers_groups(Type, Ids, K, Max, groups(Recs, Hs, NewIx), cover(Cov, Count, Rest)) :-
    examples_array(Type, Arr),
    setting(proof_inferences, L),
    (   Max == inf -> Max1 = 0x7fffffffffff ; Max1 = Max ),
    (   K == all -> K1 = 0x7fffffffffff ; K1 = K ),
    b_getval('$aleph_candidate', cand(H, _)),
    group_cache(XC),
    example_xids(XC, Type, XIds),
    search_head_match(H, Type, Match),
    group_results(XC, R),
    W = walk(R, Hs, NewIx, Max1, XIds, Match, Recs, Arr, L, H),
    (   Type == neg, nb_current('$aleph_neg_hits', Hits), Hits \== none
    ->  walk(W, Ids, K1, 0, Cov, Count, Rest),
        count_hits(Cov, Hits)
    ;   walk(W, Ids, K1, 0, Cov, Count, Rest)
    ).

%!  release_groups(+Groups) is det.
%
%   The clauses compiled for the groups of split_groups/2 retracted.
release_groups(groups(Recs, _, _)) :-
    forall(( member(rec(_, _, b(_, Ref)), Recs), Ref = g(M, Id) ),
           retractall(M:'$aleph_group'(Id, _))).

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
%   What covers_split/6 needs of the head of a search's clauses, found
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
%   first proof, retracted by release_groups/1), not by calling its
%   goals in turn.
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

proves_group(inf, g(M, Id), E) :- !,
    catch(M:'$aleph_group'(Id, E), Err, proof_error(Err)), !.
proves_group(L, g(M, Id), E) :-
    catch(call_with_inference_limit(M:'$aleph_group'(Id, E), L, R), Err, proof_error(Err)),
    (   R == inference_limit_exceeded
    ->  run_count(limit_hits, 1), fail
    ;   !
    ).

%!  limit_hits(-N) is det.
%
%   Proofs stopped by the proof bound (`proof_inferences`) in the
%   current run of this thread, else in its last run (aleph_run_state).
limit_hits(N) :- run_statistic(limit_hits, N).

%!  with_comp_cache(:Goal) is semidet.
%
%   Goal (a search) with a group cache: the induce's, or a fresh one.
with_comp_cache(G) :-
    with_group_cache(fresh, G).

%   rec(Goals, Handle, b(Prover, Compiled)) per group, and the list of
%   the Handles: Handle the group's record in the group cache's results
%   (what it is known to prove, by example id); Prover its join plan
%   j(Plan) or its compiled clause g(M, Id), Compiled the compiled clause
%   (none until made), retracted by release_groups/1.
comp_records([], _, _, _, [], []).
comp_records([Gs|Cs], M, HTs, XC, [rec(Gs, H, b(none, none))|Rs], [H|Hs]) :-
    group_key(M, HTs, Gs, Key),
    group_handle(XC, Key, H),
    comp_records(Cs, M, HTs, XC, Rs, Hs).

%   The index (0 up) of the new literal's group New in Recs, -1 if none.
new_index([], _, _, -1).
new_index([rec(Gs, _, _)|Rs], New, I, Ix) :-
    (   Gs == New -> Ix = I ; I1 is I + 1, new_index(Rs, New, I1, Ix) ).

count_hits([], _).
count_hits([I|Is], Hits) :-
    arg(I, Hits, V0), V is V0 + 1, nb_setarg(I, Hits, V),
    count_hits(Is, Hits).

%!  reset_negative_hits is det.
%
%   Starts counting, per negative example, the clauses found to cover it
%   (covers/4 on negatives adds to the counts): the search tries the
%   negatives most often covered first, so a clause that covers one is
%   stopped sooner (negative_order/2).
reset_negative_hits :-
    example_count(neg, N),
    functor(Hits, hits, N),
    forall(between(1, N, I), nb_setarg(I, Hits, 0)),
    nb_setval('$aleph_neg_hits', Hits).

%!  negative_order(+Ids, -Ordered) is det.
%
%   Ids (negative example ids), the most often covered first, ties in
%   id order. Ids unchanged when no counts are kept.
negative_order(Ids, Ordered) :-
    (   nb_current('$aleph_neg_hits', Hits), Hits \== none
    ->  map_hits(Ids, Hits, Keyed),
        keysort(Keyed, Sorted),
        pairs_ids(Sorted, Ordered)
    ;   Ordered = Ids
    ).

map_hits([], _, []).
map_hits([I|Is], Hits, [K-I|Ks]) :-
    arg(I, Hits, C), K is -C,
    map_hits(Is, Hits, Ks).

pairs_ids([], []).
pairs_ids([_-I|Ps], [I|Is]) :- pairs_ids(Ps, Is).

covers_([], _, _, _, _, N, [], N, []) :- !.
covers_(Ids, _, _, _, Max, N, [], N, Ids) :-
    N > Max, !.
covers_([I|Is], Prover, Arr, L, Max, N0, Cov, N, Rest) :-
    arg(I, Arr, E),
    (   proves(Prover, L, I, E)
    ->  Cov = [I|Cov1], N1 is N0 + 1
    ;   Cov = Cov1, N1 = N0
    ),
    covers_(Is, Prover, Arr, L, Max, N1, Cov1, N, Rest).

proves(plain(H, Gs), L, _, E) :-
    \+ \+ proves_(L, H, Gs, E).
proves_(inf, H, Gs, E) :- !,
    H = E,
    catch(prove_goals(Gs), Err, proof_error(Err)), !.
proves_(L, H, Gs, E) :-
    H = E,
    catch(call_with_inference_limit(prove_goals(Gs), L, R), Err, proof_error(Err)),
    (   R == inference_limit_exceeded
    ->  run_count(limit_hits, 1), fail
    ;   !
    ).

member(X, [X|_]).
member(X, [_|T]) :- member(X, T).

%!  prove_example(+Type, +Id) is semidet.
%
%   The candidate proves example Id of Type.
prove_example(Type, Id) :-
    example(Type, Id, E),
    setting(proof_inferences, L),
    b_getval('$aleph_candidate', cand(H, Gs)),
    proves(plain(H, Gs), L, Id, E).

%!  theory_covers(+Example) is semidet.
%
%   The installed theory proves Example.
theory_covers(E) :-
    problem_module(M),
    bounded_once(M:'$aleph_th'(E)).

%!  theory_bits(+Type, -Bits) is det.
%
%   The examples of Type the installed theory proves.
theory_bits(Type, Bits) :-
    aggregate_all(sum(1 << I), ( example(Type, I, E), theory_covers(E) ), Bits0),
    Bits is Bits0.

%!  all_bits(+Type, -Bits) is det.
all_bits(Type, Bits) :-
    example_count(Type, N),
    Bits is ((1 << (N + 1)) - 1) xor 1.

%!  bits_count(+Bits, -Count) is det.
bits_count(Bits, N) :- N is popcount(Bits).

%!  bits_list(+Bits, -Ids) is det.
bits_list(0, []) :- !.
bits_list(B, [I|Is]) :-
    I is lsb(B),
    B1 is B xor (1 << I),
    bits_list(B1, Is).

%!  list_bits(+Ids, -Bits) is det.
list_bits(Is, B) :-
    foldl(set_bit, Is, 0, B).

%!  with_hypothesis(+Clause, :Goal) is semidet.
%
%   Goal with Clause visible to integrity constraints through hypothesis/3.
with_hypothesis((H :- B), Goal) :- !,
    setup_call_cleanup(assertz(current_hypothesis(H, B, 0)),
                       once(Goal),
                       retractall(current_hypothesis(_, _, _))).
with_hypothesis(H, Goal) :-
    with_hypothesis((H :- true), Goal).

% Named, not lambdas: a lambda is copied at each call (library(yall)
% loaded at run time), and one with outer variables breaks when yall is
% loaded before this file compiles.

set_bit(I, B0, B) :- B is B0 \/ (1 << I).
