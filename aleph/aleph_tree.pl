:- module(aleph_tree,
          [ induce_tree/1           % -Tree
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(library(lists), [member/2, append/3, sum_list/2, max_member/2, min_member/2,
                               nth1/3, reverse/2]).
:- use_module(library(apply), [maplist/3, maplist/4, foldl/4, foldl/5, partition/4, include/3]).
:- use_module(library(error), [domain_error/2, type_error/2]).
:- use_module(library(pairs), [pairs_keys/2, group_pairs_by_key/2]).
:- use_module(library(solution_sequences), [limit/2]).
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_modes, [mode_instance/3, type_ok/3, body_modes/2, dependent_place/3]).
:- use_module(aleph_coverage, [bounded_once/1]).
:- use_module(aleph_proof_error, [proof_error/1]).
:- use_module(aleph_margin, [threshold_between/3]).
:- use_module(aleph_tree_models, [model_leaf/6]).
:- use_module(aleph_tree_rules, [prove_once/2, input_values/3, in_var/2]).
:- use_module(aleph_goals, [list_conj/2]).

/** <module> First-order decision trees over all classes at once

induce_tree/1 learns one multi-class tree from the positive examples, as
ALEPH's induce_tree and TILDE (Blockeel & De Raedt 1998) do. The class of
an example is its `dependent` argument (the setting; by default the first
head-mode place that is `#` or `-`, so `class(#class_name, +region_set)`
serves both the cover loop and the tree).

A node holds a query, the conjunction of the tests on the path of yes
branches from the root, and tests one refinement of it: an example goes
yes when the query and the test hold together for some binding. A test is
a body literal whose inputs are the query's variables, or a literal that
introduces variables (such as `member(-region, +region_set)`) followed by
one that tests them (the `lookahead`). Constants of `#` places are the
values the examples give; a lazily evaluated literal with one `#` place
(`lteq(+size, #size)`) is a threshold, put at the midpoint between two
neighbouring example values (where C4.5 puts it), so that it sits between
the classes and not at one training object's extreme.

The split with the largest information gain is taken while it gains at
least `mingain` bits, each branch keeps `minpos` examples and the tree is
shallower than `tree_depth`. With `prune_tree` true the tree is pruned
bottom-up by C4.5's pessimistic error (upper `confidence` bound of a
leaf's error rate).

What a grown tree gives (its predictions, its rules, its printing) is
library aleph_tree_rules.
*/

%   tree(Head, Dep, Inputs, Root, Functional): Head the target, Dep its
%   class place, Functional the body predicates of recall 1 (one answer
%   for given inputs: rs_size1/2, not member/2), for simpler rules,
%   Inputs in(Place, Var) for the head's input variables, Root a node(Test, Yes, No, Dist) or
%   leaf(Class, Dist); Dist lists Class-Count of the training examples there.

%!  induce_tree(-Tree) is det.
%
%   Learns a tree from the current problem's positive examples.
%   @error domain_error(tree_examples, none) without examples.
induce_tree(tree(Head, Dep, Ins, Root, Functional)) :-
    problem_module(M),
    target(Name/Arity),
    dependent_place(Name/Arity, tree_dependent, Dep),
    functor(Head, Name, Arity),
    head_inputs(Name/Arity, Head, Ins, InVars),
    findall(Id-Class-Vals,
            ( example(pos, Id, E),
              arg(Dep, E, Class),
              input_values(Ins, E, Vals) ),
            Exs),
    (   Exs == [] -> domain_error(tree_examples, none) ; true ),
    tree_settings(Sets),
    body_modes(Name/Arity, Modes),
    findall(NA, member(mode(1, _, NA), Modes), Functional),
    pairs_keys(InVars, HeadVars),
    tree_kind(Type, Exs, Impurity),
    b_setval('$aleph_tree_kind', kind(Type, Impurity)),
    (   Type == regression -> must_be_numbers(Exs) ; true ),
    grow(ctx(M, Sets, Modes, HeadVars), InVars, [], Exs, 1, Root0),
    (   setting(prune_tree, true)
    ->  prune_kind(Type, Root0, Root)
    ;   Root = Root0
    ).

%   The tree type (`tree_type`) and its impurity: classification and
%   class_probability trees split by entropy, or by gini when `evalfn` is
%   gini; regression trees by the standard deviation of the dependent
%   values (ALEPH's sd), whatever `evalfn` says; model trees as
%   regression trees when every dependent value is a number, else as
%   classification trees, with a model fitted at each leaf
%   (aleph_tree_models).
tree_kind(Type, Exs, Impurity) :-
    setting(tree_type, Type),
    (   Type == regression
    ->  Impurity = sd
    ;   Type == model, forall(member(_-V-_, Exs), number(V))
    ->  Impurity = sd
    ;   setting(evalfn, gini)
    ->  Impurity = gini
    ;   Impurity = entropy
    ).

must_be_numbers(Exs) :-
    forall(member(_-V-_, Exs),
           (   number(V) -> true ; type_error(number, V) )).

%   C4.5's pessimistic pruning applies to classification trees; ALEPH
%   does not prune class_probability or model trees; regression trees are
%   left unpruned here, and said so.
prune_kind(classification, Root0, Root) :- !,
    setting(confidence, CF),
    prune(Root0, CF, Root, _).
prune_kind(class_probability, Root, Root) :- !.
prune_kind(model, Root, Root) :- !.
prune_kind(Type, Root, Root) :-
    print_message(warning, format("prune_tree: ~w trees are not pruned here", [Type])).

tree_impurity(I) :-
    (   nb_current('$aleph_tree_kind', kind(_, I0)) -> I = I0 ; I = entropy ).

tree_settings(s(MinPos, MinGain, MaxDepth, Look, MaxSols)) :-
    setting(minpos, MinPos0), MinPos is max(1, MinPos0),
    setting(mingain, MinGain),
    setting(tree_depth, MaxDepth),
    setting(lookahead, Look),
    setting(tree_solutions, MaxSols).

%   Ins: in(Place, Var) for each `+` place of the head mode; InVars the
%   typed variables the first tests may use.
head_inputs(NA, Head, Ins, InVars) :-
    mode_decl(head, _, T, NA), !,
    T =.. [_|As],
    findall(in(I, Type), ( nth1(I, As, A), compound(A), A = +(Type) ), Ins0),
    maplist(head_input(Head), Ins0, Ins, InVars).

head_input(Head, in(I, Type), in(I, V), V-Type) :-
    arg(I, Head, V).


                 /*******************************
                 *            GROWING           *
                 *******************************/

%   grow(+Ctx, +Vars, +Query, +Examples, +Depth, -Node)
%   Ctx is ctx(Module, Settings, Modes, HeadVars); Examples are
%   Id-Class-InputValues (the values of HeadVars); Query the yes path's
%   literals, its variables shared with Vars and HeadVars.
grow(Ctx, Vars, Query, Exs, Depth, Node) :-
    class_dist(Exs, Dist),
    Ctx = ctx(_, s(MinPos, MinGain, MaxDepth, _, _), _, _),
    length(Exs, N),
    (   ( Dist = [_] ; Depth > MaxDepth ; N < 2 * MinPos )
    ->  make_leaf(Ctx, Vars, Query, Exs, Dist, Node)
    ;   best_split(Ctx, Vars, Query, Exs, Dist, Best),
        Best = split(Gain, Test, NewVars, YesIds),
        Gain >= MinGain
    ->  partition(in_ids(YesIds), Exs, YesExs, NoExs),
        append(Query, Test, Query1),
        append(Vars, NewVars, Vars1),
        D1 is Depth + 1,
        grow(Ctx, Vars1, Query1, YesExs, D1, Yes),
        grow(Ctx, Vars, Query, NoExs, D1, No),
        Node = node(Test, Yes, No, Dist)
    ;   make_leaf(Ctx, Vars, Query, Exs, Dist, Node)
    ).

%   A model tree's leaf holds the best model of its examples, when one
%   of the declared models builds one.
make_leaf(ctx(M, _, _, HeadVars), Vars, Query, Exs, Dist, Node) :-
    nb_current('$aleph_tree_kind', kind(model, _)),
    model_leaf(M, HeadVars, Vars, Query, Exs, Node), !,
    Node = leaf(_, Dist).
make_leaf(_, _, _, _, Dist, Node) :-
    leaf(Dist, Node).

leaf(Dist, leaf(Class, Dist)) :-
    (   tree_impurity(sd) -> dist_mean(Dist, Class) ; majority(Dist, Class) ).

%   The mean of the values of Dist (Value-Count pairs): a regression
%   leaf's prediction.
dist_mean(Dist, Mean) :-
    foldl(add_weighted, Dist, 0-0, Sum-N),
    Mean is Sum / N.

%   The most frequent class; ties to the first in standard order.
majority(Dist, Class) :-
    foldl(most_counted,
          Dist, none-(-1), Class-_).

class_dist(Exs, Dist) :-
    findall(C, member(_-C-_, Exs), Cs),
    msort(Cs, Sorted),
    clumped(Sorted, Dist).

clumped([], []).
clumped([X|Xs], [X-N|Rest]) :-
    take_same(X, Xs, 1, N, Ys),
    clumped(Ys, Rest).

take_same(X, [Y|Ys], N0, N, Rest) :- X == Y, !, N1 is N0 + 1, take_same(X, Ys, N1, N, Rest).
take_same(_, Rest, N, N, Rest).

%   The best split over every candidate test: the largest gain, ties to the
%   shorter test, then to the first candidate (mode order). Fails when no
%   candidate splits the examples.
best_split(Ctx, Vars, Query, Exs, Dist, split(Gain, Test, New, Yes)) :-
    Ctx = ctx(_, Sets, Modes, HeadVars),
    term_variables(HeadVars-Vars, Keep),
    findall(Keep-Cand, candidate(Modes, Vars, Query, Sets, Cand), Found),
    maplist(relink(Keep), Found, Cands),     % findall/3 copied the node's variables
    pairs_keys(Dist, Classes),
    foldl(score_candidate(Ctx, Query, Exs, Classes), Cands, none, best(Gain, _, Choice)),
    Choice = choice(Cand, Value, Yes),
    instantiate(Cand, Value, Keep, Test, New).

relink(Keep, Keep-Cand, Cand).

score_candidate(Ctx, Query, Exs, Classes, Cand, Best0, Best) :-
    Cand = cand(Lits, _, Kind),
    example_outcomes(Ctx, Query, Lits, Kind, Exs, Outs),
    Ctx = ctx(M, s(MinPos, _, _, _, _), _, _),
    findall(Gain-(Value-Yes),
            split_of(Kind, M, Outs, Classes, MinPos, Gain, Value, Yes),
            Splits),
    length(Lits, Len),
    foldl(keep_best(Len, Cand), Splits, Best0, Best).

keep_best(Len, Cand, Gain-(Value-Yes), Best0, Best) :-
    (   Best0 = best(G0, L0, _),
        ( G0 > Gain + 1.0e-9 ; abs(G0 - Gain) =< 1.0e-9, L0 =< Len )
    ->  Best = Best0
    ;   Best = best(Gain, Len, choice(Cand, Value, Yes))
    ).

%   The chosen test with its constants, its new variables renamed apart
%   from the candidate (Keep: the node's variables, shared with the tree).
instantiate(cand(Lits, New, Kind), Value, Keep, Test, New1) :-
    copy_term(Keep-Lits-New-Kind, Keep1-Test-New1-Kind1),
    Keep1 = Keep,
    (   Kind1 = consts(Cs) -> Cs = Value
    ;   Kind1 = threshold(_, _, K) -> K = Value
    ;   true
    ).

                 /*******************************
                 *            SPLITS            *
                 *******************************/

%   split_of(+Kind, +M, +Outcomes, +Classes, +MinPos, -Gain, -Value, -YesIds)
%   One split per distinct constant tuple or threshold; both branches keep
%   MinPos examples.
split_of(test, _, Outs, Classes, MinPos, Gain, true, Yes) :-
    findall(Id-C, member(Id-C-true, Outs), YesPairs),
    node_counts(Outs, Classes, N, All),
    split_gain(YesPairs, N, All, Classes, MinPos, Gain),
    pairs_keys(YesPairs, Yes).
split_of(consts(_), _, Outs, Classes, MinPos, Gain, Tuple, Yes) :-
    findall(T-(Id-C), ( member(Id-C-Ts, Outs), member(T, Ts) ), TPs),
    msort(TPs, Sorted),
    group_pairs_by_key(Sorted, Groups),
    node_counts(Outs, Classes, N, All),       % once for all the tuples
    member(Tuple-YesPairs, Groups),
    split_gain(YesPairs, N, All, Classes, MinPos, Gain),
    pairs_keys(YesPairs, Yes).
split_of(threshold(Lazy, In, K), M, Outs, Classes, MinPos, Gain, Value, Yes) :-
    direction(M, Lazy, In, K, Dir),
    findall(V-(Id-C), ( member(Id-C-(Lo-Hi), Outs), ( Dir == le -> V = Lo ; V = Hi ) ), VPs0),
    msort(VPs0, VPs),
    length(Outs, N),
    zero_counts(Classes, Z),
    (   Dir == le
    ->  sweep(VPs, Classes, Z, [], Cuts)
    ;   reverse(VPs, Desc), sweep(Desc, Classes, Z, [], Cuts)
    ),
    class_counts(Outs, Classes, All),
    member(cut(A, B, YesCounts, YesPairs), Cuts),
    branches_gain(Classes, N, All, YesCounts, MinPos, Gain),
    threshold_between(A, B, Value),
    pairs_keys(YesPairs, Yes).

%   le: the lazy literal holds for inputs up to its constant (lteq/2);
%   ge: from its constant up (gteq/2). Others make no threshold.
direction(M, Lazy, In, K, Dir) :-
    (   holds(M, Lazy, In, K, 0, 1), \+ holds(M, Lazy, In, K, 1, 0) -> Dir = le
    ;   holds(M, Lazy, In, K, 1, 0), \+ holds(M, Lazy, In, K, 0, 1) -> Dir = ge
    ).

holds(M, Lazy, In, K, X, Y) :-
    \+ \+ ( In = X, K = Y, catch(M:Lazy, Err, proof_error(Err)) ).

%   Cuts between neighbouring distinct values, in sweep order: the yes
%   branch is every example before the cut (values up to it for le, from
%   it up for ge), its class counts and its Id-Class pairs.
sweep([], _, _, _, []).
sweep([V-P|Rest], Classes, Counts0, Seen0, Cuts) :-
    P = _-C,
    add_count(Classes, C, Counts0, Counts),
    Seen = [P|Seen0],
    (   Rest = [W-_|_], W =\= V
    ->  Cuts = [cut(V, W, Counts, Seen)|Cuts1]
    ;   Cuts = Cuts1
    ),
    sweep(Rest, Classes, Counts, Seen, Cuts1).

zero_counts(Classes, Z) :- maplist(zero, Classes, Z).

add_count([C0|Cs], C, [K0|Ks0], [K|Ks]) :-
    (   C0 == C -> K is K0 + 1, Ks = Ks0 ; K = K0, add_count(Cs, C, Ks0, Ks) ).

class_counts(Pairs, Classes, Counts) :-
    zero_counts(Classes, Z),
    foldl(count_example(Classes), Pairs, Z, Counts).

node_counts(Outs, Classes, N, All) :-
    length(Outs, N),
    class_counts(Outs, Classes, All).

split_gain(YesPairs, N, All, Classes, MinPos, Gain) :-
    zero_counts(Classes, Z),
    foldl(count_pair(Classes), YesPairs, Z, YesCounts),
    branches_gain(Classes, N, All, YesCounts, MinPos, Gain).

%   The gain of the split whose yes branch has YesCounts of the node's N
%   examples (All per class of Classes); both branches keep MinPos
%   examples.
branches_gain(Classes, N, All, YesCounts, MinPos, Gain) :-
    sum_list(YesCounts, NY), NN is N - NY,
    NY >= MinPos, NN >= MinPos,
    maplist(difference, All, YesCounts, NoCounts),
    tree_impurity(I),
    gain(I, Classes, All, YesCounts, NoCounts, Gain).

%   The impurity of the node less the branches' weighted impurities:
%   information gain in bits (entropy), gini, or the fall of the
%   standard deviation of the values (sd; Classes are the values).
gain(I, Classes, All, Yes, No, Gain) :-
    sum_list(All, N), sum_list(Yes, NY), sum_list(No, NN),
    impurity(I, Classes, All, H), impurity(I, Classes, Yes, HY), impurity(I, Classes, No, HN),
    Gain is H - (NY / N) * HY - (NN / N) * HN.

impurity(entropy, _, Counts, H) :- entropy(Counts, H).
impurity(gini, _, Counts, G) :-
    sum_list(Counts, N),
    (   N =:= 0 -> G = 0.0
    ;   foldl(add_share_square(N), Counts, 0.0, Sq),
        G is 1 - Sq
    ).
impurity(sd, Values, Counts, SD) :-
    sum_list(Counts, N),
    (   N =:= 0 -> SD = 0.0
    ;   foldl(add_product, Values, Counts, 0, Sum),
        Mean is Sum / N,
        foldl(add_weighted_square_from(Mean), Values, Counts, 0.0, SS),
        SD is sqrt(SS / N)
    ).

entropy(Counts, H) :-
    sum_list(Counts, N),
    (   N =:= 0 -> H = 0.0
    ;   foldl(entropy_term(N), Counts, 0.0, H)
    ).

entropy_term(N, K, H0, H) :-
    (   K =:= 0 -> H = H0 ; P is K / N, H is H0 - P * log(P) / log(2) ).

count_example(Classes, _-C-_, K0, K) :- add_count(Classes, C, K0, K).
count_pair(Classes, _-C, K0, K) :- add_count(Classes, C, K0, K).

in_ids(Ids, Id-_-_) :- memberchk(Id, Ids).

                 /*******************************
                 *          CANDIDATES          *
                 *******************************/

%   cand(Lits, NewVars, Kind): Lits extend the query; Kind is
%   test (no constant), consts(Vars) (the literal's `#` places, filled from
%   the examples' values) or threshold(Lazy, In, K) (a lazy literal: its
%   input In compared with a threshold K).
candidate(Modes, Vars, Query, s(_, _, _, Look, _), Cand) :-
    (   test_literal(Modes, Vars, Vars, Lit, Kind),
        \+ ( Kind == test, member(Q, Query), Q == Lit ),
        Cand = cand([Lit], [], Kind)
    ;   Look >= 1,
        introducers(Look, Modes, Vars, Intros, New),
        append(Vars, New, Vars1),
        (   Cand = cand(Intros, New, test)
        ;   test_literal(Modes, Vars1, New, Lit, Kind),
            append(Intros, [Lit], Lits),
            Cand = cand(Lits, New, Kind)
        )
    ).

%   A literal without outputs, its inputs bound to Vars, at least one of
%   them from Must.
test_literal(Modes, Vars, Must, Lit, Kind) :-
    member(mode(_, T, NA), Modes),
    mode_instance(T, Lit, Places),
    \+ member(place(_, out, _), Places),
    bind_inputs(Places, Vars),
    once(( member(place(V, in, _), Places), member(W-_, Must), V == W )),
    places_of(Places, const, Cs0), pairs_keys(Cs0, Cs),
    (   Cs == [] -> Kind = test
    ;   lazy_(NA), Cs = [K], member(place(In, in, _), Places)
    ->  Kind = threshold(Lit, In, K)
    ;   Kind = consts(Cs)
    ).

%   One to Look literals that introduce new variables (outputs), the
%   later ones on the earlier ones' outputs or the node's variables.
introducers(Look, Modes, Vars, [Lit|Lits], New) :-
    member(mode(_, T, NA), Modes),
    \+ lazy_(NA),
    mode_instance(T, Lit, Places),
    member(place(_, out, _), Places),
    \+ member(place(_, const, _), Places),
    bind_inputs(Places, Vars),
    places_of(Places, out, New0),
    (   Lits = [], New = New0
    ;   Look > 1,
        L1 is Look - 1,
        append(Vars, New0, Vars1),
        introducers(L1, Modes, Vars1, Lits, New1),
        append(New0, New1, New)
    ).

%   The Var-Type of every place of Role (no copies: the variables are the
%   literal's own).
places_of([], _, []).
places_of([place(V, R, T)|Ps], Role, Vs) :-
    (   R == Role -> Vs = [V-T|Vs1] ; Vs = Vs1 ),
    places_of(Ps, Role, Vs1).

bind_inputs([], _).
bind_inputs([place(V, in, Ty)|Ps], Vars) :- !,
    member(W-Ty, Vars), V = W,
    bind_inputs(Ps, Vars).
bind_inputs([_|Ps], Vars) :-
    bind_inputs(Ps, Vars).

                 /*******************************
                 *           OUTCOMES           *
                 *******************************/

%   Per example Id-Class-Outcome: true/false (test), the sorted constant
%   tuples it takes (consts), or the least and greatest value of the
%   threshold's input (threshold; none when the literals before it fail).
example_outcomes(Ctx, Query, Lits, Kind, Exs, Outs) :-
    maplist(example_outcome(Ctx, Query, Lits, Kind), Exs, Outs).

example_outcome(ctx(M, Sets, _, HeadVars), Query, Lits, Kind, Id-Class-Vals, Id-Class-Out) :-
    copy_term(t(HeadVars, Query, Lits, Kind), t(Vals, Q1, L1, K1)),
    Sets = s(_, _, _, _, MaxSols),
    outcome(K1, M, MaxSols, Q1, L1, Out).

outcome(test, M, _, Q, L, Out) :-
    append(Q, L, Gs),
    (   prove_once(M, Gs) -> Out = true ; Out = false ).
outcome(consts(Cs), M, MaxSols, Q, L, Out) :-
    append(Q, L, Gs),
    prove_all(M, Gs, Cs, MaxSols, Tuples),
    sort(Tuples, Out).
outcome(threshold(_, In, _), M, MaxSols, Q, L, Out) :-
    append(Before, [_Lazy], L),
    append(Q, Before, Gs),
    prove_all(M, Gs, In, MaxSols, Xs),
    include(number, Xs, Ns),
    (   Ns == [] -> Out = none
    ;   min_member(Lo, Ns), max_member(Hi, Ns), Out = Lo-Hi
    ).

%   The problem's goals bounded by proof_inferences (an error or the
%   bound proves nothing); at most MaxSols solutions are looked at.
prove_all(M, Gs, Template, MaxSols, Xs) :-
    list_conj(Gs, G),
    (   bounded_once(findall(Template, limit(MaxSols, M:G), Xs0)) -> Xs = Xs0 ; Xs = [] ).


                 /*******************************
                 *            PRUNING           *
                 *******************************/

%   prune(+Node, +CF, -Pruned, -Errors): C4.5's pessimistic pruning. A
%   subtree becomes a leaf when the leaf's estimated errors (N times the
%   upper CF bound of its error rate) are no more than the subtree's.
prune(leaf(C, D), CF, leaf(C, D), E) :-
    estimated_errors(D, C, CF, E).
prune(node(T, Y0, N0, D), CF, Node, E) :-
    prune(Y0, CF, Y, EY),
    prune(N0, CF, N, EN),
    Sub is EY + EN,
    majority(D, C),
    estimated_errors(D, C, CF, EL),
    (   EL =< Sub + 0.1
    ->  Node = leaf(C, D), E = EL
    ;   Node = node(T, Y, N, D), E = Sub
    ).

estimated_errors(Dist, Class, CF, Est) :-
    pairs_values(Dist, Ks), sum_list(Ks, N),
    (   memberchk(Class-KC, Dist) -> true ; KC = 0 ),
    E is N - KC,
    (   N =:= 0 -> Est = 0.0
    ;   E =:= 0 -> Est is N * (1 - CF ** (1 / N))
    ;   z_of(CF, Z),
        F is E / N,
        U is (F + Z*Z/(2*N) + Z*sqrt(F/N - F*F/N + Z*Z/(4*N*N))) / (1 + Z*Z/N),
        Est is N * U
    ).

%   The z with 1 - Phi(z) = CF, by bisection on erf/1.
z_of(CF, Z) :-
    z_bisect(0.0, 10.0, CF, 60, Z).

z_bisect(Lo, Hi, _, 0, Z) :- !, Z is (Lo + Hi) / 2.
z_bisect(Lo, Hi, CF, I, Z) :-
    Mid is (Lo + Hi) / 2,
    Tail is 0.5 * (1 - erf(Mid / sqrt(2))),
    I1 is I - 1,
    (   Tail > CF -> z_bisect(Mid, Hi, CF, I1, Z) ; z_bisect(Lo, Mid, CF, I1, Z) ).

% Named, not lambdas: their outer variables are the caller's (a lambda's
% is lost when library(yall) expands it at compile time).
add_share_square(N, K, A0, A) :- A is A0 + (K / N) ** 2.
add_weighted_square_from(Mean, V, K, Q0, Q) :- Q is Q0 + K * (V - Mean) ** 2.

% Named, not lambdas: a lambda is copied at each call (library(yall)
% loaded at run time), and one with outer variables breaks when yall is
% loaded before this file compiles.
add_weighted(V-K, S0-N0, S-N) :- S is S0 + V * K, N is N0 + K.
most_counted(C-K, B0-K0, B-K1) :- ( K > K0 -> B = C, K1 = K ; B = B0, K1 = K0 ).
zero(_, 0).
difference(X, Y, D) :- D is X - Y.
add_product(V, K, S0, S) :- S is S0 + V * K.
