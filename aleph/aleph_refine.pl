:- module(aleph_refine,
          [ root_node_clause/2,     % +Bottom, -Clause
            refinements/4,          % +Bottom, +Lits, +Avail, -Children
            node_clause/4,          % +Bottom, +Lits, +LazyConsts, -Clause
            child_parts/7,          % +Bottom, +Lits, +Id, +LazyConsts, -H, -Goals, -Last
            insert_literal/4,       % +Bottom, +Lits, +Id, -Lits1
            available_vars/3,       % +Bottom, +Lits, -Avail
            search_bottom/4,        % +Bottom, +Module, +Cache, -SB
            sb_children/6,          % +SB, +Cache, +Lits, +Avail, +CL, -Children
            sb_children/7,          % +SB, +Cache, +Lits, +Avail, +CL, +Fast, -Children
            sb_forget_seen/1,       % +SB
            sb_cover_lookup/4,      % +SB, +Cache, +Lits, -Found
            sb_candidate/5,         % +SB, +Lits, +LazyConsts, -Head, -Goals
            sb_components/5,        % +SB, +Lits, +Goals, +NewId, -Components
            sb_free/1               % +SB
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(library(lists), [member/2]).
:- use_module(library(ordsets)).
:- use_module(library(apply), [maplist/3, maplist/4, foldl/4]).
:- use_module(aleph_settings).
:- use_module(aleph_native, [search_index_new/3, search_index_free/1, search_index_children/6, search_index_forget_seen/1]).
:- use_module(aleph_cover_cache, [literal_keys/4, cover_lookup/4, cover_native/2]).
:- use_module(aleph_goals, [list_conj/2]).

/** <module> Refinement: clauses that subsume the bottom clause

A clause of the search is a list of bottom literal ids, in proof order
(insert_literal/4). A refinement adds one bottom literal whose input variables the
head or an earlier literal provides, while the clause stays within the
`clauselength` setting (head included). The search removes refinements
that are the same set of literals as one already seen.
*/

%!  refinements(+Bottom, +Lits, +Avail, -Children) is det.
%
%   Children is a list of Id-Avail1: bottom literals that may be added to
%   the clause Lits (whose variables Avail are bound), with the variables
%   bound after adding each.
refinements(bottom(_, _, _, BLits, _), Lits, Avail, Children) :-
    setting(clauselength, CL),
    length(Lits, N),
    (   N + 2 > CL
    ->  Children = []
    ;   findall(Id-Avail1,
                ( member(lit(Id, _, Ins, Outs, _, _), BLits),
                  \+ memberchk(Id, Lits),
                  ord_subset(Ins, Avail),
                  ord_union(Avail, Outs, Avail1) ),
                Children)
    ).

%!  search_bottom(+Bottom, +Module, +Cache, -SB) is det.
%
%   The bottom clause prepared for one search, so each refinement costs
%   little: SB is sb(Bottom, HeadInMask, Masks, Index, Goals). Masks holds
%   m(In, Out, InOut) by literal id, variable sets as bitmasks (bit N for
%   variable N), for sb_components/5; Goals the goals by id, qualified by
%   Module; Index the search index (aleph_native: the refinements by
%   variable mask, the literal sets seen, and the clause keys of the
%   cover cache Cache), which sb_free/1 frees.
search_bottom(Bottom, M, Cache, sb(Bottom, HeadMask, Masks, Index, Goals)) :-
    Bottom = bottom(_, _, HeadIn, BLits, _),
    var_mask(HeadIn, HeadMask),
    maplist(lit_masks, BLits, MList),
    Masks =.. [masks|MList],
    maplist(lit_qgoal(M), BLits, QGs),
    Goals =.. [goals|QGs],
    literal_keys(Cache, Bottom, k(HS, HVs), LitKeys),
    maplist(index_literal, BLits, LitKeys, ILits),
    search_index_new(l(HeadIn, [], HS, HVs), ILits, Index).

index_literal(lit(_, _, Ins, Outs, _, LC), k(S, Vs), l(Ins, Outs, S, Vs, Lazy)) :-
    (   LC == [] -> Lazy = false ; Lazy = true ).

%!  sb_free(+SB) is det.
%
%   Frees what search_bottom/4 made beside the terms (its index): a
%   search calls it when it ends.
sb_free(sb(_, _, _, Index, _)) :-
    search_index_free(Index).

lit_masks(lit(_, _, Ins, Outs, _, _), m(I, O, IO)) :-
    var_mask(Ins, I), var_mask(Outs, O), IO is I \/ O.

lit_qgoal(M, lit(_, G, _, _, _, _), Q) :-
    (   G = _:_ -> Q = G ; Q = M:G ).

var_mask(Vs, Mask) :- var_mask(Vs, 0, Mask).
var_mask([], M, M).
var_mask([V|Vs], M0, M) :- M1 is M0 \/ (1 << V), var_mask(Vs, M1, M).

%!  sb_children(+SB, +Cache, +Lits, +Avail, +CL, -Children) is det.
%
%   The refinements of the clause Lits within the clause length CL that
%   the search has not met yet (they are met now), as in refinements/4:
%   Children is a list of c(Id, Avail1, Lits1, Found), Lits1 the clause
%   with literal Id inserted in proof order (insert_literal/4), in bottom
%   order; Found what the cover cache Cache has for Lits1
%   (aleph_cover_cache:cover_found/3), or none when Cache is none. Avail
%   and Avail1 are the search index's mask ids of the variables bound
%   (the root's, the head's inputs, is 0).
sb_children(SB, Cache, Lits, Avail, CL, Children) :-
    sb_children(SB, Cache, Lits, Avail, CL, none, Children).

%!  sb_children(+SB, +Cache, +Lits, +Avail, +CL, +Fast, -Children) is det.
%
%   As sb_children/6; with Fast = fast(NMax, EvalFn, Split, PN, L1, PC,
%   NB, Cache), each run of children that are cover cache hits of more
%   than max(NMax, 0) negatives, by a literal without lazy constants, is
%   one item hits(K, Nodes, Tail): their K nodes made as
%   aleph_search:hit_node/5 makes them, a list ending in Tail
%   (aleph_native's search_index_children/6).
sb_children(sb(_, _, _, Index, _), Cache, Lits, Avail, CL, Fast, Children) :-
    length(Lits, N),
    (   N + 2 > CL
    ->  Children = []
    ;   (   Cache == none -> Native = none ; cover_native(Cache, Native) ),
        search_index_children(Index, Native, Lits, Avail, Fast, Children)
    ).

%!  sb_forget_seen(+SB) is det.
%
%   The search meets every literal set anew (a new beam).
sb_forget_seen(sb(_, _, _, Index, _)) :-
    search_index_forget_seen(Index).

%!  sb_cover_lookup(+SB, +Cache, +Lits, -Found) is det.
%
%   The cover cache's entry of the clause Lits (aleph_cover_cache).
sb_cover_lookup(sb(_, _, _, Index, _), Cache, Lits, Found) :-
    cover_lookup(Cache, Index, Lits, Found).

%!  sb_candidate(+SB, +Lits, +LazyConsts, -Head, -Goals) is det.
%
%   The clause Lits as a head and list of module-qualified goals, ready
%   for clause_cover/5 (not rewritten for recursion). They share the
%   bottom's variables (no copy): clause_cover/5 undoes every binding of
%   a proof.
sb_candidate(sb(bottom(_, H, _, _, Arr), _, _, _, Goals), Lits, LCs, H, Gs) :-
    q_goals(Lits, Goals, Arr, LCs, Gs).

q_goals([], _, _, _, []).
q_goals([Id|Ids], Goals, Arr, LCs, [G|Gs]) :-
    arg(Id, Goals, G0),
    (   LCs == []
    ->  G = G0
    ;   arg(Id, Arr, lit(_, _, _, _, _, Cs)),
        Cs \== [],
        memberchk(Id-Vals, LCs)
    ->  bind_consts(G0, Cs, Vals, G)
    ;   G = G0
    ),
    q_goals(Ids, Goals, Arr, LCs, Gs).

%!  sb_components(+SB, +Lits, +Goals, +NewId, -Components) is det.
%
%   Components = comps(Comps, New): Goals (those of the clause Lits, in
%   order) split into the groups that share no variable but the head's
%   (connected by the variables the literals share), each group in clause
%   order, the groups in the order of their first literal; New is the
%   group of literal NewId ([] when NewId is none). Once the head is
%   bound to a ground example, the body succeeds exactly when each group
%   does on its own, so a proof needs one solution of each group and
%   never backtracks from one into another (the cross product of the
%   solutions of independent member/2 literals); and a refinement of a
%   clause that covers an example covers it exactly when its new
%   literal's group succeeds there (the other groups are the parent's).
sb_components(sb(_, HeadMask, Masks, _, _), Lits, Gs, NewId, comps(Comps, New)) :-
    free_masks(Lits, Masks, HeadMask, FMs),
    merge_masks(FMs, [], CMs),
    comp_keys(Lits, FMs, CMs, NewId, Keys, NewKey),
    group_keys(Keys, Gs, Groups),
    pairs_keys_values_(Groups, GKs, Comps),
    (   NewKey == none -> New = []
    ;   key_group(GKs, Comps, NewKey, New)
    ).

free_masks([], _, _, []).
free_masks([L|Ls], Masks, HM, [F|Fs]) :-
    arg(L, Masks, m(_, _, IO)),
    F is IO /\ \ HM,
    free_masks(Ls, Masks, HM, Fs).

%   The variable masks of the groups: each literal's free mask merged with
%   every group mask it meets.
merge_masks([], CMs, CMs).
merge_masks([F|Fs], CMs0, CMs) :-
    (   F =:= 0
    ->  CMs1 = CMs0
    ;   merge_one(CMs0, F, M, Rest),
        CMs1 = [M|Rest]
    ),
    merge_masks(Fs, CMs1, CMs).

merge_one([], M, M, []).
merge_one([C|Cs], M0, M, Rest) :-
    (   C /\ M0 =\= 0
    ->  M1 is C \/ M0, merge_one(Cs, M1, M, Rest)
    ;   Rest = [C|Rest1], merge_one(Cs, M0, M, Rest1)
    ).

%   A literal's group key: its group's mask, or l(Id) for a literal with
%   no variable of its own (a group alone).
comp_keys([], [], _, _, [], none).
comp_keys([L|Ls], [F|Fs], CMs, NewId, [K|Ks], NewKey) :-
    (   F =:= 0
    ->  K = l(L)
    ;   member(K, CMs), K /\ F =\= 0
    ->  true
    ),
    (   L == NewId -> NewKey = K ; NewKey = NewKey1 ),
    comp_keys(Ls, Fs, CMs, NewId, Ks, NewKey1).

group_keys([], [], []).
group_keys([K|Ks], [G|Gs], [K-[G|Gs1]|Groups]) :-
    take_key(Ks, Gs, K, Gs1, Ks2, Gs2),
    group_keys(Ks2, Gs2, Groups).

take_key([], [], _, [], [], []).
take_key([K|Ks], [G|Gs], Key, In, Ks2, Gs2) :-
    (   K == Key
    ->  In = [G|In1], take_key(Ks, Gs, Key, In1, Ks2, Gs2)
    ;   Ks2 = [K|Ks3], Gs2 = [G|Gs3], take_key(Ks, Gs, Key, In, Ks3, Gs3)
    ).

pairs_keys_values_([], [], []).
pairs_keys_values_([K-V|Ps], [K|Ks], [V|Vs]) :- pairs_keys_values_(Ps, Ks, Vs).

key_group([K|Ks], [C|Cs], Key, New) :-
    (   K == Key -> New = C ; key_group(Ks, Cs, Key, New) ).

%!  available_vars(+Bottom, +Lits, -Avail) is det.
available_vars(bottom(_, _, HeadIn, _, Arr), Lits, Avail) :-
    foldl(add_outs(Arr), Lits, HeadIn, Avail).

add_outs(Arr, Id, A0, A) :-
    arg(Id, Arr, lit(_, _, _, Outs, _, _)),
    ord_union(A0, Outs, A).

%!  node_clause(+Bottom, +Lits, +LazyConsts, -Clause) is det.
%
%   The clause of a node, a fresh copy; LazyConsts is a list Id-Consts
%   giving the constants of its lazily evaluated literals.
node_clause(bottom(_, H, _, _, Arr), Lits, LazyConsts, C) :-
    lit_goals(Lits, Arr, LazyConsts, Goals),
    copy_term(H-Goals, H1-Goals1),
    list_conj(Goals1, B),
    (   B == true -> C = H1 ; C = (H1 :- B) ).

%!  child_parts(+Bottom, +Lits, +Id, +LazyConsts, -Head, -Goals, -Last) is det.
%
%   The clause Lits refined by literal Id, as the head, the goals of Lits
%   and the goal of Id, sharing their variables (a fresh copy).
child_parts(bottom(_, H, _, _, Arr), Lits, Id, LazyConsts, H1, Goals1, Last) :-
    lit_goals(Lits, Arr, LazyConsts, Goals),
    lit_goals([Id], Arr, LazyConsts, [G]),
    copy_term(H-Goals-G, H1-Goals1-Last).

%!  insert_literal(+Bottom, +Lits, +Id, -Lits1) is det.
%
%   Adds literal Id to the clause Lits, keeping it in proof order: a test
%   (all its variables bound) goes right after the literals that bind them,
%   any other literal last. So adding angle(B,C,X) to member(B,A),
%   member(C,A), member(D,A) gives member(B,A), member(C,A), angle(B,C,X),
%   member(D,A): the same clause, proved with fewer member/2 solutions.
insert_literal(bottom(_, _, HeadIn, _, Arr), Lits, Id, Lits1) :-
    arg(Id, Arr, lit(_, _, Ins, Outs, _, _)),
    ord_union(Ins, Outs, Vars),
    insert_test(Lits, Arr, HeadIn, Id, Vars, Lits1).

insert_test(Lits, Arr, Avail, Id, Vars, Lits1) :-
    ord_subset(Vars, Avail), !,
    after_tests(Lits, Arr, Avail, Id, Lits1).
insert_test([], _, _, Id, _, [Id]).
insert_test([L|Ls], Arr, Avail, Id, Vars, [L|Ls1]) :-
    arg(L, Arr, lit(_, _, _, Outs, _, _)),
    ord_union(Avail, Outs, Avail1),
    insert_test(Ls, Arr, Avail1, Id, Vars, Ls1).

%   The tests already there at this point came first: the new one goes
%   after them.
after_tests([L|Ls], Arr, Avail, Id, [L|Ls1]) :-
    arg(L, Arr, lit(_, _, _, Outs, _, _)),
    ord_subset(Outs, Avail), !,
    after_tests(Ls, Arr, Avail, Id, Ls1).
after_tests(Ls, _, _, Id, [Id|Ls]).

lit_goals([], _, _, []).
lit_goals([Id|Ids], Arr, LCs, [G|Gs]) :-
    arg(Id, Arr, lit(_, G0, _, _, _, Cs)),
    (   Cs == []
    ->  G = G0
    ;   memberchk(Id-Vals, LCs)
    ->  bind_consts(G0, Cs, Vals, G)    % the bottom itself stays unbound
    ;   G = G0
    ),
    lit_goals(Ids, Arr, LCs, Gs).

bind_consts(T, Cs, Vs, R) :-
    var(T), !,
    (   var_value(Cs, Vs, T, V) -> R = V ; R = T ).
bind_consts(T, _, _, T) :-
    atomic(T), !.
bind_consts(T, Cs, Vs, R) :-
    compound_name_arguments(T, F, As),
    bind_consts_list(As, Cs, Vs, Bs),
    compound_name_arguments(R, F, Bs).

bind_consts_list([], _, _, []).
bind_consts_list([A|As], Cs, Vs, [B|Bs]) :-
    bind_consts(A, Cs, Vs, B),
    bind_consts_list(As, Cs, Vs, Bs).

var_value([C|Cs], [V|Vs], T, R) :-
    (   C == T -> R = V ; var_value(Cs, Vs, T, R) ).

%!  root_node_clause(+Bottom, -Clause) is det.
root_node_clause(B, C) :- node_clause(B, [], [], C).

