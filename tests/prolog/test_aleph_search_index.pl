/*  Tests of the engine's search index and cover cache (aleph_native,
    aleph/cpp/search_index.hpp) on a real bottom clause: the refinements,
    their proof order and the seen sets agree with the list-based
    refinements/4 and insert_literal/4, and the cover cache's keys tell
    clauses apart exactly as variant checks of Head-Goals do.
*/
:- module(test_aleph_search_index, []).
:- use_module(library(plunit)).
:- use_module(library(aleph)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(ordsets)).

:- prolog_load_context(directory, D),
   directory_file_path(D, 'aleph/trains/trains', S),
   retractall(trains_stem(_)),
   assertz(trains_stem(S)).
:- dynamic trains_stem/1.

%   The bottom clause of east1 at i 2 (has_car/2 for each of its four
%   cars, then each car's features: many clauses recur up to renaming),
%   prepared for a search with a fresh cover cache.
with_east1_bottom(Goal) :-
    trains_stem(S),
    with_output_to(string(_), read_all(S)),
    aleph_bottom:saturate(eastbound(east1), Bottom),
    aleph_state:problem_module(M),
    setup_call_cleanup(
        ( aleph_cover_cache:cover_cache_create(Cache),
          aleph_refine:search_bottom(Bottom, M, Cache, SB) ),
        call(Goal, Bottom, SB, Cache),
        ( aleph_refine:sb_free(SB), aleph_cover_cache:cover_cache_destroy(Cache) )).

%   Clauses of up to two literals, breadth first from the empty clause,
%   each as Lits-Mask, every literal set once (the index's seen set).
clauses_to_2(SB, Clauses) :-
    aleph_refine:sb_children(SB, none, [], 0, 4, Cs1),
    findall(L1-A1, member(c(_, A1, L1, none), Cs1), Level1),
    findall(L2-A2, ( member(L1-A1, Level1),
                     aleph_refine:sb_children(SB, none, L1, A1, 4, Cs2),
                     member(c(_, A2, L2, none), Cs2) ),
            Level2),
    append(Level1, Level2, Clauses).

children_agree(Bottom, SB, _) :-
    aleph_refine:sb_children(SB, none, [], 0, 4, Roots),
    Roots \== [],
    forall(member(c(_, A, Lits, _), [c(none, 0, [], none)|Roots]),
           ( aleph_refine:sb_forget_seen(SB),      % every refinement comes back
             aleph_refine:sb_children(SB, none, Lits, A, 4, Cs),
             aleph_refine:available_vars(Bottom, Lits, Avail),
             aleph_refine:refinements(Bottom, Lits, Avail, Refs0),
             exclude([Id-_]>>memberchk(Id, Lits), Refs0, Refs),
             findall(Id-L1, ( member(Id-_, Refs),
                              aleph_refine:insert_literal(Bottom, Lits, Id, L1) ),
                     Expected),
             findall(Id-L1, member(c(Id, _, L1, _), Cs), Got),
             assertion(Got == Expected) )).

seen_once(_, SB, _) :-
    clauses_to_2(SB, Clauses),
    findall(S, ( member(L-_, Clauses), msort(L, S) ), Sets),
    length(Sets, N),
    sort(Sets, Unique),
    assertion(length(Unique, N)),
    assertion(N > 20),
    % met again: nothing new
    aleph_refine:sb_children(SB, none, [], 0, 4, Again),
    assertion(Again == []),
    % a clause at the length bound has no refinements
    Clauses = [L1-A1|_],
    aleph_refine:sb_forget_seen(SB),
    aleph_refine:sb_children(SB, none, L1, A1, 2, Short),
    assertion(Short == []).

keys_are_variants(_, SB, Cache) :-
    clauses_to_2(SB, Clauses),
    foldl(check_key(SB, Cache), Clauses, []-0, Seen-_),
    length(Seen, Distinct),
    length(Clauses, All),
    assertion(Distinct < All).          % some clauses recur up to renaming

%   Each clause is a hit exactly when a clause before it is a variant of
%   it, and then gets that clause's entry (its counts in the hit); else
%   its slot takes a new one.
check_key(SB, Cache, Lits-_, Seen0-K0, Seen-K) :-
    aleph_refine:sb_candidate(SB, Lits, [], H, Gs),
    copy_term(H-Gs, Term),
    aleph_refine:sb_cover_lookup(SB, Cache, Lits, Found),
    (   member(T-E, Seen0), T =@= Term
    ->  E = e(_, NN, _, _, RN),
        assertion(Found = hit(_, NN, RN)),
        Found = hit(Slot, _, _),
        aleph_cover_cache:cover_entry(Cache, Slot, E1),
        assertion(E1 == E),
        Seen = Seen0, K = K0
    ;   assertion(Found = miss(_)),
        Found = miss(Slot),
        E = e([K0], K0, false, none, 1),
        aleph_cover_cache:cover_store(Cache, Slot, E),
        Seen = [Term-E|Seen0], K is K0 + 1
    ).

keep_sb(SB, _, SB, _).

bad_spec(_, SB, Cache) :-
    aleph_refine:sb_children(SB, Cache, [], 0, 4, fast(0, laplace, true, 3, 2, [], [], Cache), _).

bad_mask(_, SB, _) :-
    aleph_refine:sb_children(SB, none, [], 999999, 4, _).

%   The children of has_car(A, B) (A the train) with the cover cache:
%   has_car(A, B), has_car(A, C) for each other car literal are the same
%   clause up to renaming, so the first is a miss and the later ones wait
%   for its slot; once an entry is stored there, they are hits. Children
%   of one expansion that are not renamings of each other get slots of
%   their own.
batch_lookups(_, SB, Cache) :-
    aleph_refine:sb_children(SB, none, [], 0, 4, [c(_, A1, L1, none)|_]),
    aleph_refine:sb_forget_seen(SB),
    aleph_refine:sb_children(SB, Cache, L1, A1, 4, Cs),
    findall(F, member(c(_, _, _, F), Cs), Fs),
    include([F]>>(F = wait(_)), Fs, Waits),
    assertion(Waits \== []),
    forall(member(wait(S), Waits),
           ( once(( nth1(I, Fs, miss(S)), nth1(J, Fs, wait(S)), I < J )) )),
    findall(S, member(miss(S), Fs), Misses),
    sort(Misses, UniqueMisses),
    length(Misses, NM), length(UniqueMisses, NU),
    assertion(NM == NU),
    Waits = [wait(W)|_],
    aleph_cover_cache:cover_found(Cache, wait(W), Before),
    assertion(Before == miss(W)),
    catch(aleph_cover_cache:cover_store(Cache, W, stored), Error, true),
    assertion(subsumes_term(error(type_error(aleph_cover_entry, _), _), Error)),
    aleph_cover_cache:cover_found(Cache, wait(W), Still),
    assertion(Still == miss(W)),
    aleph_cover_cache:cover_store(Cache, W, e([2], 1, stopped(4), none, 0)),
    aleph_cover_cache:cover_found(Cache, wait(W), After),
    assertion(After == hit(W, 1, 0)),
    aleph_cover_cache:cover_entry(Cache, W, Stored),
    assertion(Stored == e([2], 1, stopped(4), none, 0)),
    % the same children met again in a new beam: hits for the stored slot
    aleph_refine:sb_forget_seen(SB),
    aleph_refine:sb_children(SB, Cache, L1, A1, 4, Cs2),
    findall(F, member(c(_, _, _, F), Cs2), Fs2),
    assertion(memberchk(hit(W, 1, 0), Fs2)),
    assertion(\+ memberchk(wait(W), Fs2)).

%   With a fast spec (aleph_search's hits_spec/8), the index makes each
%   child that is a cover cache hit of more than max(NMax, 0) negatives
%   into the node aleph_search:hit_node/5 makes for it; each run of such
%   consecutive children is one hits(K, Nodes, Tail) item, the other
%   children are as without the spec, in the same order.
fast_hits_as_hit_node(Bottom, SB, Cache) :-
    aleph_refine:sb_children(SB, none, [], 0, 4, [c(_, A1, L1, none)|_]),
    % entries for every child of has_car(A, B), negatives 0 to 3 in turn
    aleph_refine:sb_forget_seen(SB),
    aleph_refine:sb_children(SB, Cache, L1, A1, 4, Cs0),
    forall(( nth0(I, Cs0, c(_, _, _, F)), F = miss(S) ),
           ( NN is I mod 4, RN is I mod 3,
             aleph_cover_cache:cover_store(Cache, S, e([], NN, false, none, RN)) )),
    aleph_state:problem_module(M),
    forall(member(Fn-NMax, [coverage-1, compression-0, coverage-2]),
           ( aleph:set(evalfn, Fn),
             aleph_evaluate:evaluation(totals(5, 5, 0), Ev),
             Ctx = ctx(Bottom, Ev, false, M, inf, false,
                       fast(SB, split, NMax, all, 4, inf, false, true), Cache),
             PC = [1, 2, 3], P = p(PC, NB, ver(0, true), 3, 3, true),
             aleph_refine:sb_forget_seen(SB),
             aleph_refine:sb_children(SB, Cache, L1, A1, 4, Cs),
             aleph_refine:sb_forget_seen(SB),
             aleph_refine:sb_children(SB, Cache, L1, A1, 4,
                                      fast(NMax, Fn, true, 3, 3, PC, NB, Cache), Items),
             NB = [7, 8],
             findall(X, ( member(C, Cs),
                          (   C = c(_, _, _, hit(_, NN, _)), NN > max(NMax, 0)
                          ->  aleph_search:hit_node(C, P, Ctx, st(none, 0, false), X)
                          ;   X = C
                          ) ),
                     Expected),
             items_flat(Items, Got),
             assertion(Got =@= Expected),
             assertion(\+ append(_, [hits(_, _, _), hits(_, _, _)|_], Items)),
             assertion(memberchk(hits(_, _, _), Items)),
             assertion(memberchk(c(_, _, _, hit(_, _, _)), Items)) )),
    aleph:set(evalfn, coverage).

items_flat([], []).
items_flat([hits(K, Nodes, Tail)|Is], Flat) :- !,
    Tail = Rest,
    length(Run, K), append(Run, Rest, Nodes),
    append(Run, Flat1, Flat),
    items_flat(Is, Flat1).
items_flat([C|Is], [C|Flat]) :-
    items_flat(Is, Flat).

%   A search makes the same clauses, counts the same nodes and finds the
%   same best clause whether the fast hits are made by the index or, as
%   when it traces (verbose 3), one by one by evaluate_node/10: the node
%   budget ending at each node of the first few hundred, within a run of
%   hits or not.
induced(Stem, Os, T-N) :-
    with_output_to(string(_), read_all(Stem)),
    with_output_to(string(_), aleph_induce(Os, T)),
    aleph_state:clauses_constructed(N).

:- begin_tests(aleph_search_index).

test(children_as_refinements) :-
    with_east1_bottom(children_agree).

test(seen_sets_once) :-
    with_east1_bottom(seen_once).

test(cover_keys_are_variants) :-
    with_east1_bottom(keys_are_variants).

test(lookups_with_the_children) :-
    with_east1_bottom(batch_lookups).

test(freed_index_raises, [error(existence_error(aleph_search_index, _))]) :-
    with_east1_bottom(keep_sb(SB0)),
    aleph_refine:sb_children(SB0, none, [], 0, 4, _).

test(unknown_mask_raises, [error(domain_error(_, _))]) :-
    with_east1_bottom(bad_mask).

test(fast_hits_made_by_the_index) :-
    with_east1_bottom(fast_hits_as_hit_node).

test(fast_hits_same_search, [forall(member(Nodes, [3, 5, 8, 13, 21, 34, 55, 89, 144, 233, 377]))]) :-
    trains_stem(S),
    induced(S, [verbose=0, nodes=Nodes, noise=1], Fast),
    induced(S, [verbose=3, nodes=Nodes, noise=1], Traced),
    assertion(Fast =@= Traced).

test(bad_fast_spec, [error(domain_error(coverage_or_compression, laplace))]) :-
    with_east1_bottom(bad_spec).

:- end_tests(aleph_search_index).
