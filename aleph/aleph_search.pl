:- module(aleph_search,
          [ search/3,               % +Bottom, +Space, -Result
            cover_cache_hits/1      % -Hits
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(library(lists), [append/3, member/2, reverse/2]).
:- use_module(library(apply), [foldl/4, partition/4, maplist/3]).
:- use_module(library(pairs), [pairs_values/2]).
:- use_module(library(heaps)).
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_refine).
:- use_module(aleph_coverage).
:- use_module(aleph_group_cache, [with_group_cache/2]).
:- use_module(aleph_group_proofs, [split_proving/0, with_goal_groups/3, set_search_head/1]).
:- use_module(aleph_evaluate).
:- use_module(aleph_lazy).
:- use_module(aleph_search_strategies, [strategy/1, run_strategy/4, language_search/5]).
:- use_module(aleph_clause_evalfns, [clause_evalfn/1, clause_score/6]).
:- use_module(aleph_cover_cache, [cover_cache_create/1, cover_cache_destroy/1, cover_found/3, cover_store/3,
                                   cover_entry/3]).
:- use_module(aleph_run_state, [run_deadline/1, run_cover_cache/1, run_count/2, run_statistic/2]).
:- use_module(aleph_output, [report_good/2, report_best_so_far/2, report_node/2, reports_clauses/0]).

/** <module> Search of the lattice between the empty clause and the bottom

Space is space(Pos, Neg, Rand): the bitsets of the examples the search
scores against (the positives still uncovered, all negatives, the random
examples of posonly). Each clause is evaluated once, when generated: first
the negatives its parent covered, stopping as soon as the noise bound is
passed, then the positives its parent covered. A node is
node(Lits, LazyConsts, Avail, Label, Score, PosCover, NegBound, Ver); NegBound
contains the negatives it covers (and, after an early stop, the untested
ones), a superset of what any refinement can cover (for a clause served
from the cover cache, entry(Cache, Slot, Set) until the node is
expanded: negative_bound/2). Ver = ver(NK, PV):
the first NK of NegBound are proved covered, and PosCover is proved
(PV true) or only a bound (PV false, its positives were not tested), so
a refinement proves only its new literal's group of goals there
(clause_cover/5 by groups(Groups, Known)).

Strategies (`search` setting): bf (by clause length, best score first
within a length), df, heuristic (best first), ibs (iterative beam search,
width 1, 2, 4, ...); ar, ic, id, ils, rls, scs and false are
aleph_search_strategies'. The `nodes` setting bounds the clauses evaluated (per
beam for ibs) and `searchtime` the seconds spent; `openlist` bounds the
open list. Result is best(Clause, Label, Score, PosCover) or none, with
the number of clauses evaluated: result(Best, Nodes).
*/

%!  search(+Bottom, +Space, -Result) is det.
search(Bottom, Space, Result) :-
    with_group_cache(fresh, search_(Bottom, Space, Result)).   % the induce's, or a fresh one

search_(Bottom, Space0, result(Best, Nodes)) :-
    setting(search, Strategy),
    problem_module(M),
    (   current_predicate(M:prune/1) -> Prune = true ; Prune = false ),
    Space0 = space(PB, NB, RB),
    bits_list(PB, P), bits_list(NB, N0), bits_list(RB, R),
    negative_order(N0, N),
    Space = space(P, N, R),
    length(P, PT), length(N, NT), length(R, RT),
    evaluation(totals(PT, NT, RT), Ev),
    (   Strategy == heuristic -> Exact = true
    ;   setting(evalfn, EF), clause_evalfn(EF) -> Exact = true    % scored by their positives
    ;   Exact = false
    ),
    get_time(T0),
    setting(searchtime, ST),
    (   ST == inf -> Deadline0 = inf ; Deadline0 is T0 + ST ),
    run_deadline(ID),
    min_limit(Deadline0, ID, Deadline),
    (   target(Tg), determination_(Tg, Tg) -> Rec = true
    ;   split_proving
    ->  Rec = split
    ;   Rec = false
    ),
    (   Rec == split -> Bottom = bottom(_, Head, _, _, _), set_search_head(Head) ; true ),
    setting(noise, Noise), NMax is floor(Noise),
    setting(clauselength, CL),
    setting(nodes, MaxNodes),
    setting(verbose, V), ( V >= 3 -> Trace = true ; Trace = false ),
    keep_leaves(Strategy, Keep),
    (   \+ constraint_(_), \+ reports_clauses -> Quiet = true ; Quiet = false ),
    Ctx = ctx(Bottom, Ev, Prune, M, Deadline, Exact,
              fast(SB, Rec, NMax, Keep, CL, MaxNodes, Trace, Quiet), Cache),
    setup_call_cleanup(
        ( cover_cache(Cache, Own), search_bottom(Bottom, M, Cache, SB) ),
        (   Strategy == ibs
        ->  language_unapplied(ibs),
            ibs(Ctx, Space, 1, none, 0, Best, Nodes)
        ;   State = st(none, 0, false),
            run(Strategy, Ctx, Space, State),
            arg(1, State, Best0), arg(2, State, Nodes),
            best_result(Ctx, Best0, Best)
        ),
        ( sb_free(SB), ( Own == true -> cover_cache_destroy(Cache) ; true ) )).


%!  cover_cache_hits(-Hits) is det.
%
%   The clauses evaluated from the cover cache by the current run, else
%   the last one (they count as constructed all the same).
cover_cache_hits(N) :-
    run_statistic(cover_cache_hits, N).

%   The cover cache of this search: the induce's when `caching` is on
%   (the run keeps one: aleph_run_state), else a fresh one of its own
%   (Own true), destroyed when the search ends. Left to atom garbage
%   collection instead (it counts as one atom), it would stay in memory
%   until thousands of them are: gigabytes over a learning run.
cover_cache(Cache, Own) :-
    (   run_cover_cache(C), C \== none
    ->  Cache = C, Own = false
    ;   cover_cache_create(Cache), Own = true
    ).

%   Which children go into the open list: all of them when a beam or the
%   open list is truncated (a child that cannot be refined still takes its
%   place there), else only those that can be refined and are worth it.
%   Leaving out the others changes nothing but the memory and time spent
%   carrying them: refining them would evaluate no clause.
keep_leaves(Strategy, Keep) :-
    setting(openlist, OL),
    (   OL == inf, memberchk(Strategy, [bf, df, heuristic])
    ->  Keep = expandable
    ;   Keep = all
    ).

best_result(_, none, none) :- !.
best_result(ctx(B, _, _, _, _, _, _, _), node(Lits, LC, _, Label, Score, PC, _, _),
            best(C, Label, Score, PCBits)) :-
    node_clause(B, Lits, LC, C),
    list_bits(PC, PCBits).

run(Strategy, Ctx, Space, State) :-
    strategy(Strategy), !,
    run_strategy(Strategy, Ctx, Space, State).
run(Strategy, Ctx, Space, State) :-
    setting(language, Lang), Lang \== inf, !,
    (   memberchk(Strategy, [bf, df])
    ->  language_search(Strategy, Lang, Ctx, Space, State)
    ;   language_unapplied(Strategy),
        run_default(Strategy, Ctx, Space, State)
    ).
run(Strategy, Ctx, Space, State) :-
    run_default(Strategy, Ctx, Space, State).

%   heuristic and ibs do not apply `language`: said once per thread.
language_unapplied(Strategy) :-
    (   setting(language, Lang), Lang \== inf,
        \+ nb_current('$aleph_language_said', true)
    ->  nb_setval('$aleph_language_said', true),
        print_message(warning, format("language ~w: applied by bf, df and ils only, not by ~w",
                                      [Lang, Strategy]))
    ;   true
    ).

run_default(Strategy, Ctx, space(P, N, R), State) :-
    (   root_node(Ctx, State, P, N, R, Root)
    ->  (   Strategy == bf -> bf([Root], [], Ctx, State, inf)
        ;   Strategy == df -> df([Root], Ctx, State)
        ;   heuristic(Root, Ctx, State)
        )
    ;   true
    ).

%   Iterative beam search: widen the beam (1, 2, 4, ...) until a search
%   truncates no level (it was complete) or two widenings in a row bring
%   no better clause.
ibs(Ctx, Space, W, Prev, N0, Best, Nodes) :-
    ibs(Ctx, Space, W, Prev, 0, N0, Best, Nodes).

ibs(Ctx, Space, W, Prev, Stall0, N0, Best, Nodes) :-
    State = st(none, 0, false),
    Space = space(P, N, R),
    arg(7, Ctx, fast(SB, _, _, _, _, _, _, _)),
    sb_forget_seen(SB),             % each beam meets every literal set anew
    (   root_node(Ctx, State, P, N, R, Root)
    ->  bf([Root], [], Ctx, State, W)
    ;   true
    ),
    arg(1, State, B0), arg(2, State, N1), arg(3, State, Truncated),
    N2 is N0 + N1,
    node_score(B0, S0), node_score(Prev, SP),
    (   S0 > SP -> Better = B0, Stall = 0 ; Better = Prev, Stall is Stall0 + 1 ),
    setting(openlist, OL),
    W1 is W * 2,
    (   ( Truncated == false ; Stall >= 2 ; OL \== inf, W1 > OL ; W1 > 1024 )
    ->  best_result(Ctx, Better, Best), Nodes = N2
    ;   ibs(Ctx, Space, W1, Better, Stall, N2, Best, Nodes)
    ).

node_score(none, -inf) :- !.
node_score(node(_, _, _, _, S, _, _, _), S).

%   Breadth first: Level is explored best first; Next collects the
%   children; Beam truncates each level (inf for bf).
bf([], [], _, _, _) :- !.
bf([], Next, Ctx, State, Beam) :- !,
    order_nodes(Next, Sorted),
    setting(openlist, OL),
    min_limit(OL, Beam, Lim),
    truncate(Sorted, Lim, Level),
    (   Level == Sorted -> true ; nb_setarg(3, State, true) ),
    bf(Level, [], Ctx, State, Beam).
bf([Node|Level], Next, Ctx, State, Beam) :-
    (   budget_left(Ctx, State)
    ->  expand(Node, Ctx, State, Next1, Next),     % the children before Next
        bf(Level, Next1, Ctx, State, Beam)
    ;   true
    ).

df([], _, _) :- !.
df([Node|Stack], Ctx, State) :-
    (   budget_left(Ctx, State)
    ->  expand(Node, Ctx, State, Children, []),
        order_nodes(Children, Sorted),
        append(Sorted, Stack, Stack1),
        df(Stack1, Ctx, State)
    ;   true
    ).

heuristic(Root, Ctx, State) :-
    setting(openlist, OL),
    (   OL == inf
    ->  singleton_heap(H0, Key, Root), node_key(Root, 0, Key),
        heap_loop(H0, 1, Ctx, State)
    ;   list_loop([Root], OL, Ctx, State)
    ).

heap_loop(H0, Seq, Ctx, State) :-
    (   get_from_heap(H0, _, Node, H1), budget_left(Ctx, State)
    ->  expand(Node, Ctx, State, Children, []),
        foldl(push_node, Children, H1-Seq, H2-Seq1),
        heap_loop(H2, Seq1, Ctx, State)
    ;   true
    ).

push_node(Node, H0-S0, H-S) :-
    node_key(Node, S0, Key),
    add_to_heap(H0, Key, Node, H),
    S is S0 + 1.

node_key(node(Lits, _, _, _, Score, _, _, _), Seq, k(NS, Len, Seq)) :-
    NS is -Score, length(Lits, Len).

list_loop([], _, _, _) :- !.
list_loop([Node|Open], OL, Ctx, State) :-
    (   budget_left(Ctx, State)
    ->  expand(Node, Ctx, State, Children, []),
        append(Open, Children, Open1),
        order_nodes(Open1, Sorted),
        truncate(Sorted, OL, Open2),
        list_loop(Open2, OL, Ctx, State)
    ;   true
    ).

%   Best score first; equal scores keep their order (shorter, older first).
order_nodes(Nodes, Sorted) :-
    maplist(score_key, Nodes, Keyed),
    keysort(Keyed, SortedK),
    pairs_values(SortedK, Sorted).

score_key(N, K-N) :-
    arg(5, N, S), K is -S.

min_limit(inf, B, B) :- !.
min_limit(A, inf, A) :- !.
min_limit(A, B, L) :- L is min(A, B).

truncate(L, inf, L) :- !.
truncate(L, N, T) :-
    length(L, Len),
    (   Len =< N -> T = L ; length(T, N), append(T, _, L) ).

budget_left(ctx(_, _, _, _, Deadline, _, F, _), State) :-
    arg(2, State, Count),
    arg(6, F, Max),
    ( Max == inf -> true ; Count < Max ),
    (   Deadline == inf -> true ; get_time(T), T < Deadline ).

%!  expand(+Node, +Ctx, +State, -Children, ?Tail) is det.
%
%   The evaluated refinements of Node, when refining can improve on the
%   best clause so far; a refinement whose literal set the search has
%   met already is left out (sb_children/7). Children ends in Tail.
expand(Node, Ctx, State, Children, Tail) :-
    Node = node(Lits, LC, Avail, Label, _, PC, NB0, Ver),
    Ctx = ctx(_, Ev, _, _, _, _, fast(SB, Rec, _, _, CL, _, _, _), Cache),
    (   worth_refining(Label, Ev, State)
    ->  (   Rec == true -> C = none ; C = Cache ),     % recursion: no cover cache
        Label = l(PN, _, L, _), L1 is L + 1,
        (   hits_fast(Ctx) -> Fast = true ; Fast = false ),
        hits_spec(Fast, LC, Ctx, PN, L1, PC, NB, Spec),
        sb_children(SB, C, Lits, Avail, CL, Spec, Cands),
        (   Cands == []
        ->  Children = Tail
        ;   negative_bound(NB0, NB),        % also in the nodes of Spec's hits
            children(Cands, Lits, LC, p(PC, NB, Ver, PN, L1, Fast), Ctx, State, Children, Tail)
        )
    ;   Children = Tail
    ).

%   The fast hits (fast_hit/4) the search index makes into nodes itself
%   (sb_children/7), where hit_node/5 would make them: the parent has no
%   lazy constant, the score is one the index computes (coverage,
%   compression), and no deadline is checked child by child. NB, the
%   parent's negative bound, is bound once the children are there.
hits_spec(true, [], ctx(_, Ev, _, _, inf, _, fast(_, Rec, NMax, _, _, _, _, _), Cache),
          PN, L1, PC, NB, fast(NMax, F, Split, PN, L1, PC, NB, Cache)) :-
    evaluation_function(Ev, F),
    ( F == coverage ; F == compression ), !,
    (   Rec == split -> Split = true ; Split = false ).
hits_spec(_, _, _, _, _, _, _, none).

%   With integrity constraints a clause that proves no negative is refined
%   too: it may violate a constraint its refinements keep (ALEPH refines
%   past a violated constraint); the bound below still stops the
%   refinements of one that was accepted.
worth_refining(Label, Ev, State) :-
    (   improvable(Label, Ev) -> true
    ;   constraint_(_), Label = l(P, _, _, _), Ev = ev(_, _, MinPos, _, _, _), P >= MinPos
    ),
    arg(1, State, Best),
    (   Best == none
    ->  true
    ;   node_score(Best, BS),
        optimistic(Label, Ev, Bound),
        Bound > BS
    ).

%   P = p(PC, NB, Ver, PN, L1, Fast): the parent's covered positives,
%   negative bound, Ver and positive count, the children's clause length,
%   and whether hits_fast/1 holds.
children([], _, _, _, _, _, T, T).
children([hits(K, Nodes, RunTail)|Cands], Lits, LC, P, Ctx, State, Children, T) :- !,
    %   K fast hits made by the search index: counted as hit_node/5
    %   counts each, up to the node budget; kept or dropped together
    %   (they differ only in their negatives, more than noise each).
    (   budget_left(Ctx, State)
    ->  arg(7, Ctx, fast(_, _, _, Keep, _, Max, _, _)),
        arg(2, State, Count),
        (   Max == inf -> B = K ; B is min(K, Max - Count) ),
        count_nodes(State, B),
        count_cache_hits(B),
        Nodes = [First|_],
        (   B < K                           % the budget ends within the run
        ->  (   keep_child(Keep, First, Ctx, State)
            ->  length(Kept, B), append(Kept, _, Nodes), append(Kept, T, Children)
            ;   Children = T
            )
        ;   keep_child(Keep, First, Ctx, State)
        ->  Children = Nodes, RunTail = Rest,
            children(Cands, Lits, LC, P, Ctx, State, Rest, T)
        ;   children(Cands, Lits, LC, P, Ctx, State, Children, T)
        )
    ;   Children = T
    ).
children([C|Cands], Lits, LC, P, Ctx, State, Children, T) :-
    (   budget_left(Ctx, State)
    ->  arg(7, Ctx, fast(_, _, _, Keep, _, _, _, _)),
        (   (   fast_hit(C, LC, P, Ctx)
            ->  hit_node(C, P, Ctx, State, Child0)
            ;   child_node(C, Lits, LC, P, Ctx, State, Child0)
            ),
            keep_child(Keep, Child0, Ctx, State)
        ->  Children = [Child0|Rest]
        ;   Children = Rest
        ),
        children(Cands, Lits, LC, P, Ctx, State, Rest, T)
    ;   Children = T
    ).

%   A refinement evaluated by evaluate_node/10 (fails when it is pruned,
%   or a lazy literal finds no constant).
child_node(c(Id, Avail1, Lits1, Found), Lits, LC, p(PC, NB, Ver, PN, L1, _), Ctx, State, Child) :-
    Ctx = ctx(Bottom, _, _, M, _, _, _, _),
    lazy_consts(Bottom, M, Lits, Id, LC, PC, NB, LC1),
    evaluate_node(Ctx, State, Lits1, LC1, Avail1, PC, NB, 0, par(Id, Ver, Found, PN, L1), Child).

%   Most of a search's nodes are cover-cache hits that cover too many
%   negatives to be acceptable: such a node is made here with what
%   evaluate_node/10 does for it and nothing else (no prune/1, no trace,
%   no clause to report, not recursive, not exact; no lazy constant).
hits_fast(ctx(_, _, Prune, _, _, false, fast(_, Rec, _, _, _, _, false, true), _)) :-
    Prune \== true,
    Rec \== true.

fast_hit(c(Id, _, _, hit(_, NN, _)), [], p(_, _, _, _, _, true),
         ctx(bottom(_, _, _, _, Arr), _, _, _, _, _, fast(_, _, NMax, _, _, _, _, _), _)) :-
    NN > NMax,
    arg(Id, Arr, lit(_, _, _, _, _, [])).

%   As evaluate_node/10 on a hit of Slot with NN > NMax negatives, not
%   Exact: the positives are the parent's, the negatives the entry's
%   (negative_bound/2). Not acceptable (NN > floor(noise) is more than
%   noise), so it cannot be the best: consider_best/3 would do nothing.
hit_node(c(_, Avail1, Lits1, hit(Slot, NN, RN)), p(PC, NB, _, PN, L1, _), Ctx, State, Node) :-
    Ctx = ctx(_, Ev, _, _, _, _, fast(_, Rec, _, _, _, _, _, _), Cache),
    count_node(State),
    count_cache_hit,
    (   Rec == split -> Ver = ver(NN, false) ; Ver = ver(0, false) ),
    Label = l(PN, NN, L1, RN),
    score(Label, Ev, Score),
    Node = node(Lits1, [], Avail1, Label, Score, PC, entry(Cache, Slot, NB), Ver).

%   A node's negative bound (node/8): its covered negatives, then the
%   untested ones. Served from the cover cache, it is entry(Cache, Slot,
%   Set) until the node is expanded (most nodes never are): the covered
%   negatives are the entry's and, after an early stop, the untested ones
%   the set it was scored on minus them.
negative_bound(entry(Cache, Slot, Set), NB) :- !,
    cover_entry(Cache, Slot, e(NC, _, Stopped, _, _)),
    (   Stopped == false
    ->  NB = NC
    ;   Stopped = stopped(Bits),
        length(NC, K),
        exclude_bits(K, Set, Bits, Rest),
        append(NC, Rest, NB)
    ).
negative_bound(NB, NB).

%   A child refinement cannot expand (too long, or not worth refining now,
%   hence never: the best score only grows) is dropped when Keep allows.
keep_child(all, _, _, _) :- !.
keep_child(expandable, node(_, _, _, Label, _, _, _, _),
           ctx(_, Ev, _, _, _, _, fast(_, _, _, _, CL, _, _, _), _), State) :-
    Label = l(_, _, L, _),          % L: the clause's length, head included
    L + 1 =< CL,
    worth_refining(Label, Ev, State).

root_node(Ctx, State, P, N, R, Root) :-
    evaluate_node(Ctx, State, [], [], 0, P, N, R, none, Root).   % mask 0: the head's inputs

%!  evaluate_node(+Ctx, +State, +Lits, +LC, +Avail, +PosSet, +NegSet, +RandSet, +Parent, -Node) is semidet.
%
%   Scores one clause on the examples its parent covered; fails when the
%   clause is pruned by a prune/1 declaration. The clause itself is built
%   only when needed (prune/1, tracing, an acceptable clause, recursion):
%   clause_cover/5 proves its goals list. Parent is none for the root, else
%   par(NewId, Ver, Found, PN, L): the literal added, the parent's Ver,
%   the cover cache's answer, the length of PosSet (the parent's
%   positive count) and the clause's length, head included.
evaluate_node(Ctx, State, Lits, LC, Avail, PSet, NSet, RSet0, Parent, Node) :-
    Ctx = ctx(Bottom, Ev, Prune, M, _, Exact, fast(SB, Rec, NMax, _, _, _, Trace, _), _),
    \+ ( Prune == true,
          node_clause(Bottom, Lits, LC, C0),
          bounded_once(M:prune(C0)) ),
    count_node(State),
    (   Parent = par(_, _, _, PSetN, L)     % PSet's length: the parent's count
    ->  true
    ;   length(PSet, PSetN), length(Lits, L0), L is L0 + 1
    ),
    rand_set(RSet0, Ev, RSet),
    (   Rec == true
    ->  node_clause(Bottom, Lits, LC, C1),
        with_candidate(C1, eval_cover(NSet, NMax, Exact, PSet-PSetN, RSet, NC, NN, NRest, PC, PN, RN)),
        negatives_then(NC, NRest, NB),
        Ver = ver(0, false)
    ;   arg(8, Ctx, Cache),
        (   LC \== []
        ->  Found = uncached        % lazily evaluated constants: not in the key
        ;   Parent = par(_, _, Found0, _, _)
        ->  cover_found(Cache, Found0, Found)    % looked up with the refinements
        ;   sb_cover_lookup(SB, Cache, Lits, Found)
        ),
        (   Found = hit(Slot, NN, RN)
        ->  count_cache_hit,
            cached_cover(Cache, Slot, NN, NSet, NMax, Exact, PSet-PSetN, NB, PC, PN)
        ;   sb_candidate(SB, Lits, LC, H, Gs),
            set_candidate(H, Gs),
            (   Rec == split
            ->  (   Parent = par(NewId, ver(NK, PV), _, _, _) -> true
                ;   NewId = none, NK = 0, PV = false
                ),
                sb_components(SB, Lits, Gs, NewId, Comps),
                split_cover(Comps, NSet, NK, PV, NMax, Exact, PSet-PSetN, RSet, NC, NN, NRest, PC, PN, RN)
            ;   eval_cover(NSet, NMax, Exact, PSet-PSetN, RSet, NC, NN, NRest, PC, PN, RN)
            ),
            (   Found = miss(Slot)
            ->  cache_entry(NC, NN, NRest, NMax, Exact, PC, RN, Entry),
                cover_store(Cache, Slot, Entry)
            ;   true
            ),
            negatives_then(NC, NRest, NB)
        ),
        (   Rec == split, ( NN =< NMax ; Exact == true )
        ->  Ver = ver(NN, true)
        ;   Rec == split
        ->  Ver = ver(NN, false)
        ;   Ver = ver(0, false)
        )
    ),
    Label = l(PN, NN, L, RN),
    (   Ev = ev(EF, _, _, _, _, _),
        ( EF == user ; EF == sd ; EF == mse )   % clause_evalfn/1, inline: no call per node
    ->  node_clause(Bottom, Lits, LC, CS),
        clause_score(EF, M, CS, PC, Label, Score)
    ;   score(Label, Ev, Score)
    ),
    Node = node(Lits, LC, Avail, Label, Score, PC, NB, Ver),
    (   Trace == true
    ->  node_clause(Bottom, Lits, LC, C2),
        report_node(C2, Label)
    ;   true
    ),
    consider_best(Ctx, State, Node).

%   One more clause (or N) evaluated by this search (st/3's count), one
%   more (or N) from the cover cache in the run's statistics.
count_node(State) :-
    count_nodes(State, 1).

count_nodes(State, N) :-
    arg(2, State, Count0), Count is Count0 + N, nb_setarg(2, State, Count).

count_cache_hit :-
    count_cache_hits(1).

count_cache_hits(N) :-
    run_count(cover_cache_hits, N).

%   The negative bound of a node proved here: the negatives it covers,
%   then those left untested.
negatives_then(NC, NRest, NB) :-
    (   NRest == [] -> NB = NC ; append(NC, NRest, NB) ).

%   As eval_cover/11 with the clause's goals split into independent
%   groups; NK and PV say which of the parent's examples are proved
%   covered by the parent (node/8's Ver).
%   The groups' records are found once for the three sets.
split_cover(Comps, NSet, NK, PV, NMax, Exact, PSet-PSetN, RSet, NC, NN, NRest, PC, PN, RN) :-
    with_goal_groups(Comps, Gr,
                     split_cover_(Gr, NSet, NK, PV, NMax, Exact, PSet-PSetN, RSet,
                                  NC, NN, NRest, PC, PN, RN)).

split_cover_(Gr, NSet, NK, PV, NMax, Exact, PSet-PSetN, RSet, NC, NN, NRest, PC, PN, RN) :-
    clause_cover(groups(Gr, NK), neg, NSet, NMax, cover(NC, NN, NRest)),
    (   ( NN =< NMax ; Exact == true )
    ->  ( PV == true -> K = all ; K = 0 ),
        clause_cover(groups(Gr, K), pos, PSet, inf, cover(PC, PN, _))
    ;   PC = PSet, PN = PSetN
    ),
    (   RSet == [] -> RN = 0 ; clause_cover(groups(Gr, 0), rand, RSet, inf, cover(_, RN, _)) ).

eval_cover(NSet, NMax, Exact, PSet-PSetN, RSet, NC, NN, NRest, PC, PN, RN) :-
    clause_cover(plain, neg, NSet, NMax, cover(NC, NN, NRest)),
    (   ( NN =< NMax ; Exact == true )
    ->  clause_cover(plain, pos, PSet, inf, cover(PC, PN, _))
    ;   % not acceptable: its positives are only needed as a bound
        PC = PSet, PN = PSetN
    ),
    (   RSet == [] -> RN = 0 ; clause_cover(plain, rand, RSet, inf, cover(_, RN, _)) ).

%   The cover cache: a clause met again, within a search (the same clause
%   up to variable renaming, from other bottom literals) or, with
%   `caching`, in a later search of the same induce, is not proved again.
%   Its entry e(NC, NN, Stopped, PosBits, RN) keeps what its evaluation
%   found: NC the negatives it covers (all of them, or the first NMax+1
%   when Stopped is stopped(NCBits), NC as a bitset; else false), the
%   positives it covers (a bitset, or none when they were not tested) and
%   its random examples. Any set a clause is scored
%   on contains all the examples of that set it covers (the parent
%   covers them), so the entry gives the same label on any set: the
%   positives are PosBits within the set, and after an early stop the
%   untested negatives are the set minus NC. Not used for recursive
%   clauses, whose proofs depend on the theory, nor for clauses with
%   lazily evaluated constants, which the key (aleph_cover_cache) leaves
%   out. The key is the clause up to renaming.
cache_entry(NC, NN, NRest, NMax, Exact, PC, RN, e(NC, NN, Stopped, PB, RN)) :-
    (   NRest == [] -> Stopped = false ; ids_bits(NC, 0, NB), Stopped = stopped(NB) ),
    (   ( NN =< NMax ; Exact == true )
    ->  ids_bits(PC, 0, PB)
    ;   PB = none
    ).

%   A hit of Slot with NN negatives: its negatives are found when the
%   node is expanded (negative_bound/2), its positives, when they are
%   needed (an acceptable clause), from the entry now.
cached_cover(Cache, Slot, NN, NSet, NMax, Exact, PSet-PSetN, entry(Cache, Slot, NSet), PC, PN) :-
    (   ( NN =< NMax ; Exact == true )
    ->  cover_entry(Cache, Slot, e(_, _, _, PB, _)),
        in_bits(PSet, PB, PC),
        length(PC, PN)
    ;   PC = PSet, PN = PSetN
    ).

ids_bits([], B, B).
ids_bits([I|Is], B0, B) :- B1 is B0 \/ (1 << I), ids_bits(Is, B1, B).

in_bits([], _, []).
in_bits([I|Is], B, Out) :-
    (   getbit(B, I) =:= 1 -> Out = [I|Out1] ; Out = Out1 ),
    in_bits(Is, B, Out1).

%   Set minus the K ids of the bitset Ex, all in Set: copied only up to
%   the last of them (the covered negatives come first in a clause's
%   negative set), the rest shared.
exclude_bits(0, Is, _, Is) :- !.
exclude_bits(_, [], _, []).
exclude_bits(K, [I|Is], Ex, Out) :-
    (   getbit(Ex, I) =:= 1
    ->  K1 is K - 1, Out = Out1
    ;   K1 = K, Out = [I|Out1]
    ),
    exclude_bits(K1, Is, Ex, Out1).

rand_set(0, Ev, R) :- !,
    (   evaluation_function(Ev, posonly) -> all_bits(rand, B), bits_list(B, R) ; R = [] ).
rand_set(R, _, R).

%   An acceptable clause is the best so far when it beats the best. Its
%   clause term is made only to test the integrity constraints or to
%   report it (good file, verbose 2 and up): Quiet when none of these is
%   there (a copy of the clause for a quarter of the nodes otherwise).
consider_best(Ctx, State, Node) :-
    Node = node(Lits, LC, _, Label, Score, _, _, _),
    Ctx = ctx(Bottom, Ev, _, _, _, _, fast(_, _, _, _, _, _, _, Quiet), _),
    (   Quiet == true
    ->  (   acceptable(Label, Ev, Score),
            arg(1, State, Best),
            node_score(Best, BS),
            Score > BS
        ->  nb_setarg(1, State, Node)
        ;   true
        )
    ;   acceptable(Label, Ev, Score),
        node_clause(Bottom, Lits, LC, C),
        \+ violates_constraints(Ctx, C)
    ->  report_good(C, Label),
        arg(1, State, Best),
        node_score(Best, BS),
        (   Score > BS
        ->  nb_setarg(1, State, Node),
            report_best_so_far(C, Label)
        ;   true
        )
    ;   true
    ).

violates_constraints(ctx(_, _, _, M, _, _, _, _), C) :-
    constraint_(Body),
    with_hypothesis(C, bounded_once(M:Body)), !.
