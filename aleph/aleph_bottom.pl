:- module(aleph_bottom,
          [ saturate/2,             % +Example, -Bottom
            bottom_clause/2,        % +Bottom, -Clause
            bottom_size/2           % +Bottom, -Literals
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(library(solution_sequences), [limit/2]).
:- use_module(library(lists), [member/2, max_list/2, append/2, append/3, reverse/2]).
:- use_module(library(assoc)).
:- use_module(library(ordsets), [ord_memberchk/2]).
:- use_module(library(apply), [maplist/3, maplist/4, exclude/3, foldl/4, foldl/5, foldl/6]).
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_modes).
:- use_module(aleph_coverage, [rec_call/3, bounded_once/1]).
:- use_module(aleph_bottom_cache).
:- use_module(aleph_goals, [list_conj/2]).

/** <module> Saturation: the bottom clause of an example

The most specific clause of an example within the mode language (Progol's
bottom clause): the head from the example's head mode, then, layer by
layer up to the `i` setting, every body mode called on every combination of
known terms of its input types, at most Recall answers each. Each distinct
term becomes one variable; `#` places keep the constants the call returned
(checked by the type predicate when the problem defines one). A literal is
dropped when it is already there, or when its predicate is commutative and
the literal with its two inputs swapped is there. Lazily evaluated literals
are not called: their constants are computed during the search.

A bottom clause is bottom(Example, Head, HeadIn, Lits, LitArray) where each lit
is lit(Id, Goal, InVars, OutVars, Name/Arity, LazyConsts); InVars and OutVars
are variable numbers, LazyConsts the free constant places of a lazy literal;
LitArray holds the same lits as arguments, for access by id.
*/

%!  saturate(+Example, -Bottom) is det.
%
%   The bottom clause of Example (kept across problems of the same
%   background: aleph_bottom_cache).
%   @error existence_error(modeh, Example) when no head mode matches.
saturate(E, Bottom) :-
    cached_bottom(E, make_bottom, Bottom).

make_bottom(E, Bottom) :-
    problem_module(M),
    (   head_mode(E, _, HT) -> true
    ;   throw(error(existence_error(modeh, E), _))
    ),
    functor(E, N, A),
    mode_instance(HT, HG, HPlaces),
    HG = E,
    empty_assoc(T0),
    foldl(head_term(M), HPlaces, T0, T1),
    body_modes(N/A, Modes),
    setting(i, I),
    setting(maxbottom, MaxB),
    setup_call_cleanup(
        trie_new(Seen),
        layers(1, I, M, E, N/A, Modes, MaxB, T1, T, Seen, []-0, RawRev-_),
        trie_destroy(Seen)),
    reverse(RawRev, Raw),
    variabilise(HT, HPlaces, Raw, T, E, Bottom).

head_term(M, place(V, Role, Type), T0, T) :-
    (   Role == const
    ->  T = T0
    ;   Role == in
    ->  add_term(M, V, Type, 0, T0, T)
    ;   add_term(M, V, Type, inf, T0, T)
    ).

add_term(M, V, Type, Layer, T0, T) :-
    (   get_assoc(V, T0, t(Types, L0))
    ->  (   memberchk(Type, Types) -> T = T0
        ;   type_ok(M, Type, V)
        ->  put_assoc(V, T0, t([Type|Types], L0), T)
        ;   T = T0
        )
    ;   type_ok(M, Type, V)
    ->  put_assoc(V, T0, t([Type], Layer), T)
    ;   T = T0
    ).

layers(L, I, _, _, _, _, _, T, T, _, R, R) :- L > I, !.
layers(L, I, M, E, Tg, Modes, MaxB, T0, T, Seen0, R0-N0, R) :-
    assoc_to_list(T0, Terms),
    foldl(mode_layer(L, M, E, Tg, Terms, MaxB), Modes,
          s(T0, Seen0, R0, N0), s(T1, Seen1, R1, N1)),
    L1 is L + 1,
    layers(L1, I, M, E, Tg, Modes, MaxB, T1, T, Seen1, R1-N1, R).

mode_layer(L, M, E, Tg, Terms, MaxB, mode(Recall, Tmpl, NA), S0, S) :-
    mode_instance(Tmpl, G0, Places0),
    Inst = inst(G0, Places0),       % copied per call (cheaper than rebuilt)
    findall(Type, member(place(_, in, Type), Places0), InTypes),
    Prev is L - 1,
    findall(Vals, input_combination(InTypes, Terms, Prev, Vals), Combos0),
    commutative_combos(NA, Combos0, Combos),
    (   lazy_(NA) -> Lazy = true ; Lazy = false ),
    call_modes(Combos, M, E, Tg, Inst, NA, Recall, Lazy, L, MaxB, S0, S).

%   call_mode/12 on each combination (a loop, not foldl/4: no goal of
%   twelve arguments built per combination).
call_modes([], _, _, _, _, _, _, _, _, _, S, S).
call_modes([InVals|Combos], M, E, Tg, Inst, NA, Recall, Lazy, L, MaxB, S0, S) :-
    call_mode(M, E, Tg, Inst, NA, Recall, Lazy, L, MaxB, InVals, S0, S1),
    call_modes(Combos, M, E, Tg, Inst, NA, Recall, Lazy, L, MaxB, S1, S).

%   A commutative predicate is called once per unordered pair of inputs:
%   the features it stands for (angle/3) may be expensive to compute.
%   (Ground combinations: a trie of them finds a mirror in constant time;
%   ord_memberchk/2 on a sorted list is linear, quadratic over all.)
commutative_combos(NA, Combos0, Combos) :-
    (   commutative_(NA)
    ->  (   ground(Combos0)
        ->  setup_call_cleanup(
                trie_new(Set),
                ( forall(member(C, Combos0), ignore(trie_insert(Set, C))),
                  exclude(mirrored_combo(Set), Combos0, Combos) ),
                trie_destroy(Set))
        ;   exclude(mirrored_combo_(Combos0), Combos0, Combos)
        )
    ;   Combos = Combos0
    ).

mirrored_combo(Set, [X, Y|R]) :-
    X @> Y,
    trie_lookup(Set, [Y, X|R], _).

mirrored_combo_(Combos, [X, Y|R]) :-
    X @> Y,
    memberchk([Y, X|R], Combos).

%   Each input takes a term of its type from an earlier layer, and one at
%   least from the layer just before (older combinations were tried then).
input_combination([], _, Prev, []) :- !, Prev =:= 0.
input_combination(Types, Terms, Prev, Vals) :-
    combo(Types, Terms, Prev, Vals, Layers),
    max_list(Layers, Prev).

combo([], _, _, [], []).
combo([Ty|Tys], Terms, Prev, [V|Vs], [L|Ls]) :-
    member(V-t(Types, L), Terms),
    L \== inf, L =< Prev,
    memberchk(Ty, Types),
    combo(Tys, Terms, Prev, Vs, Ls).

call_mode(_, _, _, _, _, _, _, _, MaxB, _, S, S) :-
    arg(4, S, N), N >= MaxB, !.     % the literals so far, counted as added
call_mode(M, E, Tg, Inst, NA, Recall, Lazy, L, _, InVals, S0, S) :-
    copy_term(Inst, inst(G, Places)),
    bind_inputs(Places, InVals),
    (   Lazy == true
    ->  Answers = [G]
    ;   Recall == 1, NA \== Tg
    ->  %   one answer at most: G proved in place, no findall/3 and no
        %   copy of it (most of a bottom's literals are recall 1)
        (   bounded_once(M:G) -> Answers = [G] ; Answers = [] )
    ;   answers(M, E, Tg, NA, Recall, G, Answers)
    ),
    add_literals(Answers, M, Inst, Places, G, NA, Lazy, L, S0, S).

add_literals([], _, _, _, _, _, _, _, S, S).
add_literals([A|As], M, Inst, Places, G, NA, Lazy, L, S0, S) :-
    add_literal(M, Inst, Places, G, NA, Lazy, L, A, S0, S1),
    add_literals(As, M, Inst, Places, G, NA, Lazy, L, S1, S).

bind_inputs([], []).
bind_inputs([place(V, in, _)|Ps], [V|Vs]) :- !, bind_inputs(Ps, Vs).
bind_inputs([_|Ps], Vs) :- bind_inputs(Ps, Vs).

answers(M, E, Tg, NA, Recall, G, Answers) :-
    (   NA == Tg
    ->  setting(depth, D), Call = aleph_coverage:rec_call(M, G, D)
    ;   Call = M:G
    ),
    (   Recall == (*) -> Limited = Call ; Limited = limit(Recall, Call) ),
    (   bounded_once(findall(G, Limited, As0)) -> true ; As0 = [] ),
    exclude_head(NA, Tg, E, As0, Answers).

exclude_head(Tg, Tg, E, As0, As) :- !,
    exclude(==(E), As0, As).
exclude_head(_, _, _, As, As).

add_literal(M, Inst, Places, G, NA, Lazy, L, Answer, s(T0, Seen0, R0, N0), S) :-
    (   Lazy == false, Answer == G      % proved in place: Places are its own
    ->  Ps = Places
    ;   copy_term(G-Places, Answer-Ps)
    ),
    (   literal_values(Ps, Lazy, M, Values),
        \+ seen(Seen0, Answer),
        \+ mirrored_seen(NA, Ps, Answer, Seen0)
    ->  output_terms(Ps, M, L, T0, T1),
        see(Seen0, Answer), Seen1 = Seen0,
        N1 is N0 + 1,
        S = s(T1, Seen1, [raw(Inst, Values, NA, Lazy)|R0], N1)
    ;   Lazy == false, literal_values(Ps, Lazy, M, _)
    ->  % a duplicate still gives its output terms their types
        output_terms(Ps, M, L, T0, T1),
        S = s(T1, Seen0, R0, N0)
    ;   S = s(T0, Seen0, R0, N0)
    ).

literal_values([], _, _, []).
literal_values([place(V, Role, Type)|Ps], Lazy, M, [V|Vs]) :-
    (   Role == const, Lazy == true
    ->  true
    ;   ground(V),
        ( Role == in -> true ; type_ok(M, Type, V) )
    ),
    literal_values(Ps, Lazy, M, Vs).

output_terms([], _, _, T, T).
output_terms([P|Ps], M, L, T0, T) :-
    output_term(P, M, L, T0, T1),
    output_terms(Ps, M, L, T1, T).

output_term(place(V, out, Type), M, L, T0, T) :- !,
    add_term(M, V, Type, L, T0, T).
output_term(_, _, _, T, T).

mirrored_seen(NA, Ps, Answer, Seen) :-
    commutative_(NA),
    two_inputs(Ps, A, B),
    A \== B,
    Answer =.. [F|Args],
    swap_first(Args, A, B, Args1),
    Mirror =.. [F|Args1],
    seen(Seen, Mirror).

%   The literals added so far, in a trie (was an assoc: its garbage and
%   term comparisons were a sixth of saturation). Only ground literals
%   are looked up, as the assoc found a literal with variables (a lazy
%   one) only as the very same term, never as a later copy.
seen(Seen, Lit) :-
    ground(Lit),
    trie_lookup(Seen, Lit, _).

see(Seen, Lit) :-
    (   ground(Lit) -> ignore(trie_insert(Seen, Lit)) ; true ).

%   The values of the first two input places.
two_inputs([place(V, Role, _)|Ps], A, B) :-
    (   Role == in -> A = V, one_input(Ps, B) ; two_inputs(Ps, A, B) ).

one_input([place(V, Role, _)|Ps], B) :-
    (   Role == in -> B = V ; one_input(Ps, B) ).

swap_first(Args, A, B, Args1) :-
    append(Pre, [A|Rest], Args),
    append(Mid, [B|Post], Rest), !,
    append(Pre, [B|Mid], P1),
    append(P1, [A|Post], Args1).

%   Every term becomes a variable, numbered in order of appearance.
variabilise(HT, HPlaces, Raw, T, E, bottom(E, Head, HeadIn, Lits, LitArray)) :-
    assoc_to_keys(T, Keys),
    length(Keys, NVars),
    length(VarList, NVars),
    numbered(Keys, 1, Pairs),
    list_to_assoc(Pairs, Index),
    Vars =.. [v|VarList],
    mode_instance(HT, Head, HP1),
    maplist(head_place(Index, Vars), HP1, HPlaces, HeadInL),
    append(HeadInL, HeadIn0), sort(HeadIn0, HeadIn),
    foldl(variable_literal(Index, Vars), Raw, Lits, 1, _),
    LitArray =.. [lits|Lits].

numbered([], _, []).
numbered([K|Ks], I, [K-I|Ps]) :- I1 is I + 1, numbered(Ks, I1, Ps).

head_place(Index, Vars, place(X, Role, _), place(V, _, _), In) :-
    (   Role == const
    ->  X = V, In = []
    ;   get_assoc(V, Index, I), arg(I, Vars, X),
        ( Role == in -> In = [I] ; In = [] )
    ).

variable_literal(Index, Vars, raw(Inst, Values, NA, Lazy),
                 lit(Id, G, Ins, Outs, NA, LazyConsts), Id, Id1) :-
    Id1 is Id + 1,
    copy_term(Inst, inst(G, Places)),
    foldl(variable_place(Index, Vars, Lazy), Places, Values,
          r([], [], []), r(InsR, OutsR, LCR)),
    sort(InsR, Ins), sort(OutsR, Outs),
    reverse(LCR, LazyConsts).

variable_place(Index, Vars, Lazy, place(X, Role, _), V, r(I0, O0, C0), R) :-
    (   Role == const
    ->  (   Lazy == true -> R = r(I0, O0, [X|C0])
        ;   X = V, R = r(I0, O0, C0)
        )
    ;   get_assoc(V, Index, N), arg(N, Vars, X),
        (   Role == in -> R = r([N|I0], O0, C0) ; R = r(I0, [N|O0], C0) )
    ).

%!  bottom_clause(+Bottom, -Clause) is det.
%
%   The bottom clause as a Prolog clause (lazy constants left unbound).
bottom_clause(bottom(_, H, _, Lits, _), C) :-
    maplist(lit_goal, Lits, Gs),
    copy_term(H-Gs, H1-Gs1),
    list_conj(Gs1, B),
    (   B == true -> C = H1 ; C = (H1 :- B) ).


lit_goal(lit(_, G, _, _, _, _), G).

%!  bottom_size(+Bottom, -Literals) is det.
bottom_size(bottom(_, _, _, Lits, _), N) :- length(Lits, N).
