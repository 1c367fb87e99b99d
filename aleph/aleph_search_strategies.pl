:- module(aleph_search_strategies,
          [ strategy/1,             % ?Strategy
            run_strategy/4,         % +Strategy, +Ctx, +Space, +State
            language_search/5,      % +Strategy, +Lang, +Ctx, +Space, +State
            association_rules/1,    % -Rules
            constraint_search/1,    % -Constraints
            scs_sample_size/1       % -N
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(library(lists), [member/2, append/3, nth1/3, max_member/2, reverse/2, numlist/3]).
:- use_module(library(apply), [foldl/4, include/3, exclude/3, maplist/3]).
:- use_module(library(ordsets), [ord_subset/2, ord_union/3]).
:- use_module(library(random), [random/1, random_member/2, random_between/3]).
:- use_module(library(assoc), [empty_assoc/1, get_assoc/3, put_assoc/4]).
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_refine, [insert_literal/4, available_vars/3, node_clause/4]).
:- use_module(aleph_evaluate, [acceptable/3]).
:- use_module(aleph_modes, [mode_instance/3, body_modes/2]).
:- use_module(aleph_lazy, [lazy_consts/8]).
:- use_module(aleph_coverage, [bounded_once/1]).
:- use_module(aleph_output, [report_good/2, with_recording/1]).
:- use_module(aleph_run_state, [run_deadline/1]).
:- use_module(aleph_goals, [list_conj/2, conj_list/2]).

/** <module> The searches beside bf, df, heuristic and ibs

The `search` settings ar, id, ils, rls, scs and false, run by
aleph_search's search/3 within its context (the bottom clause, the
evaluation, the node budget `nodes`, `searchtime` and `inducetime`), and
ic, a search of the mode language for integrity constraints. Each clause
is scored by aleph_search's evaluate_node/10, so the best clause, the good
file and the cover cache work as in the other searches. A clause here is
a set of bottom literals kept in proof order (insert_literal/4), legal
when the head or an earlier literal binds every input. A lazily evaluated
literal takes its constant from the examples the clause it is added to
covers (aleph_lazy), as in bf; a random clause (rls, scs) starts without
one, and a move may add it.

  - id: depth-first searches with the clause length bound 2, 3, ... up to
    `clauselength`, each with its own `nodes` budget.
  - ils: breadth-first searches in which a predicate symbol occurs at
    most 1, 2, ... times in a clause, each with its own `nodes` budget,
    until the bound no longer leaves any clause out. The `language`
    setting bounds bf and df the same way (language_search/5).
  - ar: all clauses that cover at least `pos_fraction` of the positives
    (breadth first; a clause is refined only while it covers that many);
    association_rules/1 gives them, the best of them by `evalfn` that
    `noise` and the other bounds accept is the result.
  - rls: `tries` restarts from a random clause, each followed by up to
    `moves` local moves (add or delete one literal), by `rls_type`: gsat
    takes the best neighbour; wsat a random one that may still beat the
    best with probability `walk`, else the best; anneal a random one,
    kept when better or with probability exp(delta / `temperature`);
    rrr moves as gsat and stops the search at the first acceptable
    clause. A random clause has a length drawn uniformly from 0 to
    `clauselength` - 1 body literals (or by `clauselength_distribution`),
    each a random legal one.
  - scs: rls with gsat, `scs_sample` tries (or log(1 - scs_prob) /
    log(1 - scs_percentile / 100), rounded up) and no moves.
  - false: no search, the bottom clause itself is scored.
  - ic: integrity constraints `false :- Body` from the body modes (bodies
    of up to `clauselength` - 1 literals, inputs bound to earlier
    variables of their type, outputs new, a `#` place filled with each
    constant its type's predicate generates, a mode whose `#` type is no
    predicate left out): breadth first,
    a body that has no solution in the background (for a target with
    inputs: for no positive example) is a constraint and is not refined
    further; one that a constraint found before subsumes is left out, and
    one whose proof reaches `proof_inferences` is neither. They go to the good file.

The random searches draw from library(random), seeded with `rls_seed`
(ours, default 0) when each search starts, so a run repeats exactly.
ALEPH's scs and id can loop on some problems; here every search ends at
its node budget, its time bound or when its space is exhausted, with the
best clause found.
*/

%!  strategy(?Strategy) is nondet.
%
%   The `search` values this module runs.
strategy(ar).
strategy(ic).
strategy(id).
strategy(ils).
strategy(rls).
strategy(scs).
strategy(false).

%!  run_strategy(+Strategy, +Ctx, +Space, +State) is det.
%
%   Runs Strategy within aleph_search's Ctx on Space (space(P, N, R) id
%   lists); the best clause is State's (st(Best, Nodes, Truncated)).
run_strategy(ic, _, _, State) :- !,
    constraint_search(Cs),
    length(Cs, K),
    nb_setarg(2, State, K).
run_strategy(Strategy, Ctx0, space(P, N, R), State) :-
    (   memberchk(Strategy, [ar, rls, scs, false]) -> exact_ctx(Ctx0, Ctx) ; Ctx = Ctx0 ),
    nb_setval('$aleph_strategy_space', s(P, N)),
    aleph_search:root_node(Ctx, State, P, N, R, Root), !,
    run_from(Strategy, Root, Ctx, R, State).
run_strategy(_, _, _, _).

%   Clauses scored exactly: all their negatives counted, and their
%   positives even when they cover more negatives than `noise` (the other
%   searches stop there, as no refinement can be acceptable). A local
%   move or an association rule needs the true counts of any clause; the
%   acceptable ones are the same (the evaluation keeps `noise`).
exact_ctx(ctx(B, Ev, Pr, M, D, _, fast(SB, Rec, _, Keep, CL, Max, Tr, Q), C),
          ctx(B, Ev, Pr, M, D, true, fast(SB, Rec, NMax, Keep, CL, Max, Tr, Q), C)) :-
    NMax is 1 << 60.

%   ar's result is the best of its rules: an acceptable clause covers
%   MinCover positives at least (minpos raised to it).
rules_only(ctx(B, ev(F, T, MinPos0, No, MA, MS), Pr, M, D, Ex, Fa, C), MinCover,
           ctx(B, ev(F, T, MinPos, No, MA, MS), Pr, M, D, Ex, Fa, C)) :-
    MinPos is max(MinPos0, MinCover).

%!  language_search(+Strategy, +Lang, +Ctx, +Space, +State) is det.
%
%   bf or df with each predicate symbol at most Lang times in a clause
%   (the `language` setting), by this module's lattice walk.
language_search(Strategy, Lang, Ctx, space(P, N, R), State) :-
    (   aleph_search:root_node(Ctx, State, P, N, R, Root)
    ->  clause_length(Ctx, CL),
        Cfg = cfg(CL, Lang, best),
        (   Strategy == df
        ->  walk_df([Root], Ctx, R, State, Cfg, t, _)
        ;   walk_bf([Root], [], Ctx, R, State, Cfg, t, _)
        )
    ;   true
    ).

run_from(id, Root, Ctx, R, State) :-
    clause_length(Ctx, CL),
    numlist_from(2, CL, Ks),
    iterations(Ks, Ctx, State, 0, id_iteration(Root, R)).
run_from(ils, Root, Ctx, R, State) :-
    clause_length(Ctx, CL),
    MaxLang is max(1, CL - 1),
    ils(1, MaxLang, Root, Ctx, R, State, 0).
run_from(ar, Root, Ctx0, R, State) :-
    Root = node(_, _, _, l(PT, _, _, _), _, _, _, _),
    setting(pos_fraction, F),
    MinCover is max(1, ceiling(F * PT)),
    rules_only(Ctx0, MinCover, Ctx),
    clause_length(Ctx, CL),
    nb_setval('$aleph_ar_rules', []),
    walk_bf([Root], [], Ctx, R, State, cfg(CL, inf, ar(MinCover)), t, _),
    nb_getval('$aleph_ar_rules', Rev),
    reverse(Rev, Rules),
    nb_setval('$aleph_ar_rules', Rules).
run_from(rls, _, Ctx, R, State) :-
    seed_random,
    setting(rls_type, Type),
    setting(tries, Tries),
    setting(moves, Moves),
    local_tries(Tries, Type, Moves, Ctx, R, State).
run_from(scs, _, Ctx, R, State) :-
    seed_random,
    scs_sample_size(Tries),
    local_tries(Tries, gsat, 0, Ctx, R, State).
run_from(false, _, Ctx, R, State) :-
    Ctx = ctx(Bottom, _, _, _, _, _, _, _),
    Bottom = bottom(_, _, _, BLits, _),
    findall(Id, ( member(lit(Id, _, _, _, _, LC), BLits), LC == [] ), Ids),
    foldl(add_literal(Bottom), Ids, [], Lits),
    ignore(evaluate(Ctx, State, Lits, [], R, _)).

add_literal(Bottom, Id, Lits0, Lits) :-
    insert_literal(Bottom, Lits0, Id, Lits).

clause_length(ctx(_, _, _, _, _, _, fast(_, _, _, _, CL, _, _, _), _), CL).

numlist_from(L, H, Ns) :- ( L > H -> Ns = [] ; numlist(L, H, Ns) ).

%   Each iteration with its own node budget (State's count from 0); the
%   count at the end is the sum, T0 the iterations' before.
iterations([], _, State, T0, _) :-
    add_count(State, T0).
iterations([K|Ks], Ctx, State, T0, Goal) :-
    arg(2, State, C0), T1 is T0 + C0,
    nb_setarg(2, State, 0),
    (   deadline_passed(Ctx)
    ->  add_count(State, T1)
    ;   call(Goal, K, Ctx, State),
        iterations(Ks, Ctx, State, T1, Goal)
    ).

add_count(State, T0) :-
    arg(2, State, C), T is T0 + C, nb_setarg(2, State, T).

deadline_passed(ctx(_, _, _, _, Deadline, _, _, _)) :-
    Deadline \== inf, get_time(Now), Now >= Deadline.

id_iteration(Root, R, K, Ctx, State) :-
    walk_df([Root], Ctx, R, State, cfg(K, inf, best), t, _).

%   ils: languages 1, 2, ... until one leaves no clause out.
ils(Lang, MaxLang0, Root, Ctx, R, State, T0) :-
    setting(language, L),
    (   L == inf -> MaxLang = MaxLang0 ; MaxLang is min(MaxLang0, L) ),
    arg(2, State, C0), T1 is T0 + C0,
    nb_setarg(2, State, 0),
    clause_length(Ctx, CL),
    nb_setval('$aleph_ils_cut', false),
    walk_bf([Root], [], Ctx, R, State, cfg(CL, Lang, best), t, _),
    nb_getval('$aleph_ils_cut', Cut),
    (   Cut == true, Lang < MaxLang, \+ deadline_passed(Ctx)
    ->  Lang1 is Lang + 1,
        ils(Lang1, MaxLang, Root, Ctx, R, State, T1)
    ;   add_count(State, T1)
    ).

                 /*******************************
                 *      LATTICE WALKS           *
                 *******************************/

%   cfg(CL, Lang, Mode): clauses up to CL literals (head included), each
%   predicate symbol at most Lang times; Mode best (refine while a
%   refinement may beat the best) or ar(MinCover) (refine while the
%   clause covers MinCover positives, and collect those clauses).

walk_bf([], [], _, _, _, _, Seen, Seen) :- !.
walk_bf([], Next0, Ctx, R, State, Cfg, Seen0, Seen) :- !,
    reverse(Next0, Next),
    aleph_search:order_nodes(Next, Level),
    walk_bf(Level, [], Ctx, R, State, Cfg, Seen0, Seen).
walk_bf([Node|Level], Next0, Ctx, R, State, Cfg, Seen0, Seen) :-
    (   aleph_search:budget_left(Ctx, State)
    ->  children(Node, Ctx, R, State, Cfg, Seen0, Seen1, Children),
        foldl(push, Children, Next0, Next1),
        walk_bf(Level, Next1, Ctx, R, State, Cfg, Seen1, Seen)
    ;   Seen = Seen0
    ).

walk_df([], _, _, _, _, Seen, Seen).
walk_df([Node|Stack], Ctx, R, State, Cfg, Seen0, Seen) :-
    (   aleph_search:budget_left(Ctx, State)
    ->  children(Node, Ctx, R, State, Cfg, Seen0, Seen1, Children),
        aleph_search:order_nodes(Children, Sorted),
        append(Sorted, Stack, Stack1),
        walk_df(Stack1, Ctx, R, State, Cfg, Seen1, Seen)
    ;   Seen = Seen0
    ).

%   The evaluated refinements of Node not met before (Seen: the sorted
%   literal sets met), when Node is worth refining.
children(Node, Ctx, R, State, Cfg, Seen0, Seen, Children) :-
    Node = node(Lits, LC, _, Label, _, PC, NB0, _),
    Cfg = cfg(CL, Lang, Mode),
    Label = l(PN, _, L, _),
    (   L + 1 =< CL,
        refine_node(Mode, Label, Ctx, State, PN)
    ->  Ctx = ctx(Bottom, _, _, _, _, _, _, _),
        aleph_search:negative_bound(NB0, NB),
        legal_additions(Bottom, Lits, Ids),
        foldl(child(Bottom, Lits, LC, Lang, PC, NB, Ctx, R, State, Mode), Ids, Seen0-[], Seen-Rev),
        reverse(Rev, Children)
    ;   Seen = Seen0, Children = []
    ).

refine_node(best, Label, Ctx, State, _) :-
    Ctx = ctx(_, Ev, _, _, _, _, _, _),
    aleph_search:worth_refining(Label, Ev, State).
refine_node(ar(MinCover), _, _, _, PN) :-
    PN >= MinCover.

child(Bottom, Lits, LC, Lang, PC, NB, Ctx, R, State, Mode, Id, Seen0-Acc0, Seen-Acc) :-
    insert_literal(Bottom, Lits, Id, Lits1),
    msort(Lits1, Key),
    (   Seen0 \== t, get_assoc(Key, Seen0, _)
    ->  Seen = Seen0, Acc = Acc0
    ;   ( Seen0 == t -> empty_assoc(E0) ; E0 = Seen0 ),
        put_assoc(Key, E0, t, Seen),
        (   \+ within_language(Bottom, Lits1, Lang)
        ->  nb_setval('$aleph_ils_cut', true), Acc = Acc0
        ;   aleph_search:budget_left(Ctx, State),
            Ctx = ctx(_, _, _, M, _, _, _, _),
            lazy_consts(Bottom, M, Lits, Id, LC, PC, NB, LC1),
            aleph_search:evaluate_node(Ctx, State, Lits1, LC1, 0, PC, NB, R, none, Child)
        ->  note_rule(Mode, Bottom, Child),
            Acc = [Child|Acc0]
        ;   Acc = Acc0
        )
    ).

%   ar: every clause met that covers MinCover positives is a rule.
note_rule(ar(MinCover), Bottom, node(Lits, LC, _, l(P, N, L, _), _, _, _, _)) :-
    P >= MinCover, !,
    node_clause(Bottom, Lits, LC, C),
    nb_getval('$aleph_ar_rules', Rs),
    nb_setval('$aleph_ar_rules', [rule(C, P, N, L)|Rs]).
note_rule(_, _, _).

%!  association_rules(-Rules) is det.
%
%   The clauses the last ar search found, rule(Clause, P, N, L) each (P
%   positives and N negatives covered, L literals with the head), in the
%   order met (shorter first).
association_rules(Rules) :-
    (   nb_current('$aleph_ar_rules', Rules0) -> Rules = Rules0 ; Rules = [] ).

%   Lang bounds the occurrences of each predicate symbol in the body.
within_language(_, _, inf) :- !.
within_language(bottom(_, _, _, _, Arr), Lits, Lang) :-
    maplist(lit_symbol(Arr), Lits, Syms),
    msort(Syms, Sorted),
    \+ ( append(_, [S|Rest], Sorted), length(Same, Lang), append(Same, _, Rest),
         maplist(==(S), Same) ).

lit_symbol(Arr, Id, N/A) :-
    arg(Id, Arr, lit(_, G, _, _, _, _)),
    (   G = _:G1 -> true ; G1 = G ),
    functor(G1, N, A).

%   The bottom literals that may be added to Lits: not in Lits, their
%   inputs bound; with Lazy false, none that is lazily evaluated (its
%   constant needs the examples the clause covers).
legal_additions(Bottom, Lits, Ids) :-
    legal_additions(Bottom, Lits, true, Ids).

legal_additions(Bottom, Lits, Lazy, Ids) :-
    Bottom = bottom(_, _, _, BLits, _),
    available_vars(Bottom, Lits, Avail),
    findall(Id, ( member(lit(Id, _, Ins, _, _, LC), BLits),
                  ( Lazy == true -> true ; LC == [] ),
                  \+ memberchk(Id, Lits),
                  ord_subset(Ins, Avail) ),
            Ids).

%   Lits less one literal, when what is left is legal, each L1-LC1 with
%   the lazily evaluated constants of the literals left.
legal_deletions(Bottom, Lits, LC, Smaller) :-
    findall(L1-LC1, ( append(Before, [Id|After], Lits),
                      append(Before, After, L1),
                      legal(Bottom, L1),
                      exclude(keyed(Id), LC, LC1) ),
            Smaller).

legal(bottom(_, _, HeadIn, _, Arr), Lits) :-
    legal_(Lits, Arr, HeadIn).

legal_([], _, _).
legal_([Id|Ids], Arr, Avail) :-
    arg(Id, Arr, lit(_, _, Ins, Outs, _, _)),
    ord_subset(Ins, Avail),
    ord_union(Avail, Outs, Avail1),
    legal_(Ids, Arr, Avail1).

%   A clause scored on all the examples (a local move may generalise).
evaluate(Ctx, State, Lits, LC, R, Node) :-
    aleph_search:budget_left(Ctx, State),
    search_space(Ctx, P, N),
    aleph_search:evaluate_node(Ctx, State, Lits, LC, 0, P, N, R, none, Node).

%   The search's example id lists (run_strategy/4 keeps them).
search_space(_, P, N) :-
    nb_getval('$aleph_strategy_space', s(P, N)).

                 /*******************************
                 *      RANDOMISED SEARCH       *
                 *******************************/

seed_random :-
    setting(rls_seed, S),
    set_random(seed(S)).

%!  scs_sample_size(-N) is det.
%
%   The clauses scs samples: `scs_sample`, else the number that finds one
%   of the top `scs_percentile` per cent with probability `scs_prob`.
scs_sample_size(N) :-
    (   setting(scs_sample, N0), integer(N0)
    ->  N = N0
    ;   setting(scs_prob, P), setting(scs_percentile, K),
        (   P =:= 0 -> N = 1
        ;   K >= 100 -> N = 1
        ;   N is max(1, ceiling(log(1 - P) / log(1 - K / 100)))
        )
    ).

local_tries(0, _, _, _, _, _) :- !.
local_tries(T, Type, Moves, Ctx, R, State) :-
    (   stop_search(Type, Ctx, State)
    ->  true
    ;   Ctx = ctx(Bottom, _, _, _, _, _, _, _),
        clause_length(Ctx, CL),
        random_clause(Bottom, CL, Lits),
        (   evaluate(Ctx, State, Lits, [], R, Start)
        ->  moves(Moves, Type, Start, Ctx, R, State)
        ;   true
        ),
        T1 is T - 1,
        local_tries(T1, Type, Moves, Ctx, R, State)
    ).

%   No budget left, or rrr has an acceptable clause.
stop_search(_, Ctx, State) :-
    \+ aleph_search:budget_left(Ctx, State), !.
stop_search(rrr, _, State) :-
    arg(1, State, Best), Best \== none.

moves(0, _, _, _, _, _) :- !.
moves(M, Type, Current, Ctx, R, State) :-
    (   stop_search(Type, Ctx, State)
    ->  true
    ;   neighbours(Current, Ctx, R, State, Ns),
        Ns \== [],
        move(Type, Current, Ns, Ctx, State, Next)
    ->  M1 is M - 1,
        moves(M1, Type, Next, Ctx, R, State)
    ;   true
    ).

%   The clauses one literal away (added or deleted), scored. An added
%   lazily evaluated literal takes its constant from the examples the
%   clause covers.
neighbours(node(Lits, LC, _, _, _, PC, NB0, _), Ctx, R, State, Ns) :-
    Ctx = ctx(Bottom, _, _, M, _, _, _, _),
    clause_length(Ctx, CL),
    length(Lits, K),
    (   K + 2 =< CL
    ->  legal_additions(Bottom, Lits, Ids),
        aleph_search:negative_bound(NB0, NB),
        findall(L1-LC1, ( member(Id, Ids),
                          lazy_consts(Bottom, M, Lits, Id, LC, PC, NB, LC1),
                          insert_literal(Bottom, Lits, Id, L1) ),
                Up)
    ;   Up = []
    ),
    legal_deletions(Bottom, Lits, LC, Down),
    append(Up, Down, Cands),
    foldl(score_neighbour(Ctx, R, State), Cands, [], Rev),
    reverse(Rev, Ns).

score_neighbour(Ctx, R, State, Lits-LC, Acc, [N|Acc]) :-
    evaluate(Ctx, State, Lits, LC, R, N), !.
score_neighbour(_, _, _, _, Acc, Acc).

move(gsat, _, Ns, _, _, Next) :- best_neighbour(Ns, Next).
move(rrr, _, Ns, _, _, Next) :- best_neighbour(Ns, Next).
move(wsat, _, Ns, Ctx, State, Next) :-
    setting(walk, W),
    random(X),
    (   X < W,
        include(may_beat_best(Ctx, State), Ns, Good),
        Good \== []
    ->  random_member(Next, Good)
    ;   best_neighbour(Ns, Next)
    ).
move(anneal, Current, Ns, _, _, Next) :-
    setting(temperature, T),
    random_member(Cand, Ns),
    node_score(Current, S0), node_score(Cand, S1),
    (   S1 >= S0
    ->  Next = Cand
    ;   random(X),
        T > 0,
        D is S1 - S0,
        D > -inf,
        X < exp(D / T)
    ->  Next = Cand
    ;   Next = Current
    ).

%   The best-scored neighbour; equal scores: a random one of them.
best_neighbour(Ns, Next) :-
    maplist(node_score, Ns, Ss),
    max_member(Max, Ss),
    include(scores(Max), Ns, Top),
    random_member(Next, Top).

may_beat_best(Ctx, State, node(_, _, _, Label, _, _, _, _)) :-
    Ctx = ctx(_, Ev, _, _, _, _, _, _),
    aleph_search:worth_refining(Label, Ev, State).

node_score(node(_, _, _, _, S, _, _, _), S).

%   A random legal clause: a body length from 0 to CL - 1 (or one of
%   `clauselength_distribution`: P-L pairs, L literals with the head, of
%   probability P), each literal a random legal one (fewer when none is
%   left).
random_clause(Bottom, CL, Lits) :-
    Max is max(0, CL - 1),
    (   setting(clauselength_distribution, D), D \== []
    ->  drawn_length(D, L), K is max(0, min(Max, L - 1))
    ;   random_between(0, Max, K)
    ),
    random_literals(K, Bottom, [], Lits).

drawn_length(D, L) :-
    foldl(add_key, D, 0, Total),
    random(X), T is X * Total,
    pick_length(D, T, L).

pick_length([P-L|Ps], T, Len) :-
    (   ( T < P ; Ps == [] ) -> Len = L ; T1 is T - P, pick_length(Ps, T1, Len) ).

random_literals(0, _, Lits, Lits) :- !.
random_literals(K, Bottom, Lits0, Lits) :-
    legal_additions(Bottom, Lits0, false, Ids),
    (   Ids == []
    ->  Lits = Lits0
    ;   random_member(Id, Ids),
        insert_literal(Bottom, Lits0, Id, Lits1),
        K1 is K - 1,
        random_literals(K1, Bottom, Lits1, Lits)
    ).

                 /*******************************
                 *     CONSTRAINTS (ic)         *
                 *******************************/

%!  constraint_search(-Constraints) is det.
%
%   The integrity constraints `false :- Body` the current problem's body
%   modes allow (those of the target's determinations) that hold in its
%   background: bodies of 1 to `clauselength` - 1 literals that have no
%   solution. For a target with arguments (not `false`), a body may use
%   the head's inputs and must have no solution for any positive example;
%   the constraint reads `false :- Head, Body`. A body that has one is refined by one literal more; one
%   that has none is a constraint and is not refined. Each goes to the
%   good file, in the order found (shorter first); at most `nodes`
%   bodies are tried, within `searchtime` (and an induce's `inducetime`).
constraint_search(Constraints) :-
    (   ( aleph_output:good_stream(_) ; aleph_output:record_stream(_) )
    ->  constraint_search_(Constraints)     % within an induce: its files are open
    ;   with_recording(constraint_search_(Constraints))
    ).

constraint_search_(Constraints) :-
    problem_module(M),
    target(Name/Arity),
    functor(Head, Name, Arity),
    head_vars(Name/Arity, Head, Vars),
    body_modes(Name/Arity, Modes0),
    exclude(const_mode_without_type(M), Modes0, Modes),
    setting(clauselength, CL),
    setting(nodes, MaxNodes),
    MaxBody is CL - 1,
    nb_setval('$aleph_ic_nodes', 0),
    ic_deadline(Deadline),
    nb_setval('$aleph_ic_deadline', Deadline),
    ic_levels([b([], Vars)], 1, MaxBody, Modes, M, MaxNodes, Head, [], Rev),
    reverse(Rev, Constraints).

%   A mode with a `#` place of a type the problem does not define as a
%   predicate (so its constants cannot be generated) is left out.
const_mode_without_type(M, mode(_, T, _)) :-
    mode_instance(T, _, Places),
    member(place(_, const, Ty), Places),
    \+ ( atom(Ty), current_predicate(M:Ty/1) ), !.

%   The head's input variables with their types (Head's own: no copies).
head_vars(NA, Head, Vars) :-
    (   mode_decl(head, _, T, NA)
    ->  T =.. [_|As], Head =.. [_|HVs],
        input_vars(As, HVs, Vars)
    ;   Vars = []
    ).

input_vars([], [], []).
input_vars([A|As], [V|Vs], Vars) :-
    (   compound(A), A = +(Ty) -> Vars = [V-Ty|Vars1] ; Vars = Vars1 ),
    input_vars(As, Vs, Vars1).

ic_levels([], _, _, _, _, _, _, Cs, Cs) :- !.
ic_levels(_, Len, Max, _, _, _, _, Cs, Cs) :- Len > Max, !.
ic_levels(Level, Len, Max, Modes, M, MaxNodes, Head, Cs0, Cs) :-
    foldl(ic_extend(Modes, M, MaxNodes, Head), Level, [] - Cs0, NextRev - Cs1),
    reverse(NextRev, Next),
    Len1 is Len + 1,
    ic_levels(Next, Len1, Max, Modes, M, MaxNodes, Head, Cs1, Cs).

ic_extend(_, _, MaxNodes, _, _, Acc, Acc) :-
    ic_budget_spent(MaxNodes), !.
ic_extend(Modes, M, MaxNodes, Head, b(Body, Vars), Next0 - Cs0, Next - Cs) :-
    findall(b(Body1, Vars1),
            ( member(mode(_, T, _), Modes),
              mode_instance(T, Lit, Places),
              bind_places(Places, Vars, New),
              fill_constants(Places, M),
              append(Body, [Lit], Body1),
              append(Vars, New, Vars1) ),
            Cands0),
    relink(Cands0, Body-Vars, Cands),
    foldl(ic_test(M, MaxNodes, Head), Cands, Next0 - Cs0, Next - Cs).

%   findall/3 copied the body's variables: bind each copy's old part to
%   the originals again, so that the constraints share the head's.
relink([], _, []).
relink([b(B1, V1)|Cs], Body-Vars, [b(B1, V1)|Rs]) :-
    length(Body, K), length(Pre, K), append(Pre, _, B1), Pre = Body,
    length(Vars, KV), length(PreV, KV), append(PreV, _, V1), PreV = Vars,
    relink(Cs, Body-Vars, Rs).

%   The bodies tried reach `nodes`, or the time is up (`searchtime`, the
%   induce's `inducetime`).
ic_budget_spent(MaxNodes) :-
    nb_getval('$aleph_ic_nodes', K),
    (   MaxNodes \== inf, K >= MaxNodes -> true
    ;   nb_getval('$aleph_ic_deadline', D), D \== inf,
        get_time(Now), Now >= D
    ).

ic_deadline(D) :-
    get_time(T0),
    setting(searchtime, ST),
    (   ST == inf -> D0 = inf ; D0 is T0 + ST ),
    run_deadline(ID),
    (   D0 == inf -> D = ID ; ID == inf -> D = D0 ; D is min(D0, ID) ).

ic_test(M, MaxNodes, Head, b(Body, Vars), Next0 - Cs0, Next - Cs) :-
    nb_getval('$aleph_ic_nodes', K),
    (   ic_budget_spent(MaxNodes)
    ->  Next = Next0, Cs = Cs0
    ;   K1 is K + 1, nb_setval('$aleph_ic_nodes', K1),
        list_conj(Body, G),
        body_status(M, Head, G, Status),
        (   Status == solution
        ->  Next = [b(Body, Vars)|Next0], Cs = Cs0
        ;   Status == unknown               % the proof bound: neither
        ->  Next = Next0, Cs = Cs0
        ;   member(C0, Cs0), constraint_body(C0, Head, B0), subsumes_body(B0, Body)
        ->  Next = Next0, Cs = Cs0          % a shorter constraint says it already
        ;   copy_term(Head-G, H1-G1),
            (   H1 == false -> C = (false :- G1) ; C = (false :- H1, G1) ),
            length(Body, L0), L is L0 + 1,
            report_good(C, l(0, 0, L, 0)),
            Next = Next0, Cs = [C|Cs0]
        )
    ).

%   solution when the body G has one, for the head bound to some positive
%   example when the head has variables (its inputs); none when it has
%   none; unknown when a proof reached `proof_inferences` (or raised)
%   and none had one.
body_status(M, Head, G, Status) :-
    setting(proof_inferences, L),
    (   ground(Head)
    ->  prove_status(M, L, G, Status)
    ;   findall(S, ( example(pos, _, E),
                     copy_term(Head-G, H1-G1), H1 = E,
                     prove_status(M, L, G1, S) ),
                Ss),
        (   memberchk(solution, Ss) -> Status = solution
        ;   memberchk(unknown, Ss) -> Status = unknown
        ;   Status = none
        )
    ).

prove_status(M, L, G0, Status) :-
    copy_term(G0, G),                       % its bindings are not kept
    Try = ( M:G -> Found = solution ; Found = none ),
    (   L == inf
    ->  catch(( Try, R = true ), _, R = error)
    ;   catch(call_with_inference_limit(Try, L, R), _, R = error)
    ),
    (   ( R == inference_limit_exceeded ; R == error ) -> Status = unknown ; Status = Found ).

%   Each `#` place takes in turn the constants its type's predicate
%   generates (ALEPH's refine auto asks the same), at most 100 of them.
fill_constants([], _).
fill_constants([place(C, const, Ty)|Ps], M) :- !,
    functor(G, Ty, 1), arg(1, G, X),
    findall(X, limit(100, catch(M:G, _, fail)), Xs0),
    sort(Xs0, Xs),
    member(C, Xs),
    fill_constants(Ps, M).
fill_constants([_|Ps], M) :-
    fill_constants(Ps, M).

%   Inputs bound to variables of their type already there, outputs new.
bind_places([], _, []).
bind_places([place(V, in, Ty)|Ps], Vars, New) :- !,
    member(W-Ty, Vars), V = W,
    bind_places(Ps, Vars, New).
bind_places([place(V, out, Ty)|Ps], Vars, [V-Ty|New]) :- !,
    bind_places(Ps, Vars, New).
bind_places([_|Ps], Vars, New) :-
    bind_places(Ps, Vars, New).

%   The body literals of a constraint found (after the head, for a head
%   with arguments).
constraint_body((false :- G0), Head, B0) :-
    conj_list(G0, L0),
    (   Head == false -> B0 = L0 ; L0 = [_|B0] ).

%   Every literal of B0, its variables bound one way, is one of Body's.
subsumes_body(B0, Body) :-
    \+ \+ ( numbervars(Body, 0, _),
            copy_term(B0, B1),
            maplist(member_of(Body), B1) ).



% Named, not lambdas: their outer variables are the caller's (a lambda's
% is lost when library(yall) expands it at compile time).
scores(Max, N) :- node_score(N, S), S =:= Max.
keyed(Id, Id1-_) :- Id1 == Id.
member_of(List, X) :- member(X, List).

% Named, not lambdas: a lambda is copied at each call (library(yall)
% loaded at run time), and one with outer variables breaks when yall is
% loaded before this file compiles.
push(C, A0, [C|A0]).
add_key(P-_, S0, S) :- S is S0 + P.
