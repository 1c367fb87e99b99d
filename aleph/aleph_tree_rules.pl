:- module(aleph_tree_rules,
          [ tree_rules/2,           % +Tree, -Clauses
            tree_rule_dists/2,      % +Tree, -ClauseDists
            tree_predict/3,         % +Tree, +Example, -Class
            tree_class_probabilities/3, % +Tree, +Example, -Probs
            print_tree/1,           % +Tree
            tree_depth/2,           % +Tree, -Depth
            tree_leaves/2,          % +Tree, -Count
            prove_once/2,           % +Module, +Goals
            input_values/3,         % +Inputs, +Example, -Values
            in_var/2                % +Input, -Var
          ]).
:- use_module(library(lists), [member/2, append/3, sum_list/2]).
:- use_module(library(apply), [maplist/3]).
:- use_module(library(pairs), [pairs_keys/2, pairs_values/2]).
:- use_module(aleph_state).
:- use_module(aleph_coverage, [bounded_once/1]).
:- use_module(aleph_tree_models, [model_prediction/5]).
:- use_module(aleph_goals, [list_conj/2]).

/** <module> What a first-order decision tree gives: classes, rules, a picture

A tree of aleph_tree's induce_tree/1, tree(Head, Dep, Inputs, Root,
Functional), classifies an example by walking its tests from the root
(tree_predict/3, tree_class_probabilities/3). It reads as nested tests
(print_tree/1) and as one rule per leaf (tree_rules/2), the tests of its
no branches negated, so that the rules exclude each other and every
example satisfies exactly one of them: they classify as the tree does
without any rule order. The query helpers at the end are shared with the
tree's growing.
*/


%!  tree_predict(+Tree, +Example, -Class) is det.
%
%   The class of the leaf Example reaches (its class place is ignored).
tree_predict(tree(_, _, Ins, Root, _), E, Class) :-
    problem_module(M),
    input_values(Ins, E, Vals),
    maplist(in_var, Ins, HeadVars),
    walk(Root, M, HeadVars, Vals, [], Class).

walk(Root, M, HVs, Vals, Query, C) :-
    walk_leaf(Root, M, HVs, Vals, Query, Leaf),
    (   Leaf = leaf(model(Lit, Out), _)-Path
    ->  copy_term(HVs-Path-Lit-Out, Vals-P1-L1-O1),
        (   model_prediction(M, P1, L1, O1, C) -> true ; C = none )
    ;   Leaf = leaf(C, _)-_
    ).

walk_leaf(leaf(C, D), _, _, _, Query, leaf(C, D)-Query).
walk_leaf(node(T, Y, N, _), M, HVs, Vals, Query, Leaf) :-
    append(Query, T, Q1),
    copy_term(HVs-Q1, Vals-Q2),
    (   prove_once(M, Q2)
    ->  walk_leaf(Y, M, HVs, Vals, Q1, Leaf)
    ;   walk_leaf(N, M, HVs, Vals, Query, Leaf)
    ).

%!  tree_class_probabilities(+Tree, +Example, -Probs) is det.
%
%   The class distribution of the leaf Example reaches, Laplace
%   corrected over the tree's classes (those of its root): Probs is a
%   list of Probability-Class, as ALEPH's class_probability trees
%   predict (they draw a class from it).
tree_class_probabilities(tree(_, _, Ins, Root, _), E, Probs) :-
    problem_module(M),
    input_values(Ins, E, Vals),
    maplist(in_var, Ins, HeadVars),
    walk_leaf(Root, M, HeadVars, Vals, [], leaf(_, Dist)-_),
    root_dist(Root, All),
    pairs_keys(All, Classes),
    length(Classes, K),
    pairs_values(Dist, Ks), sum_list(Ks, N),
    findall(P-C, ( member(C, Classes),
                   ( memberchk(C-KC, Dist) -> true ; KC = 0 ),
                   P is (KC + 1) / (N + K) ),
            Probs).

root_dist(leaf(_, D), D).
root_dist(node(_, _, _, D), D).

%!  tree_rules(+Tree, -Clauses) is det.
%
%   One clause per leaf, in the tree's order: the head with the leaf's
%   class, the yes tests of its path, then each no test as `\+ (Q, T)`
%   (the query at that node with the test, its variables its own), so
%   that every example satisfies exactly one clause.
tree_rules(Tree, Clauses) :-
    tree_rule_dists(Tree, CDs),
    pairs_keys(CDs, Clauses).

%!  tree_rule_dists(+Tree, -ClauseDists) is det.
%
%   Clause-Dist for each leaf, as tree_rules/2, Dist the Class-Count of
%   the training examples that reach the leaf.
tree_rule_dists(tree(Head, Dep, Ins, Root, Functional), CDs) :-
    maplist(in_var, Ins, HeadVars),
    findall(CD, leaf_rule(Root, Head-Dep-Functional, HeadVars, [], [], CD), CDs).

leaf_rule(leaf(C, Dist), Head-Dep-_, HVs, Yes, Negs, Clause-Dist) :-
    copy_term(HVs-Head, HVs-H),
    (   C = model(Lit, Out)             % a model tree's leaf: the model predicts
    ->  arg(Dep, H, Out),
        append(Yes, Negs, Body0), append(Body0, [Lit], Body)
    ;   arg(Dep, H, C),
        append(Yes, Negs, Body)
    ),
    (   Body == [] -> Clause = H ; list_conj(Body, B), Clause = (H :- B) ).
leaf_rule(node(T, Y, N, _), Ctx, HVs, Yes, Negs, Clause) :-
    append(Yes, T, Yes1),
    (   leaf_rule(Y, Ctx, HVs, Yes1, Negs, Clause)
    ;   Ctx = _-_-Functional,
        shared_prefix(Yes, Functional, HVs, Shared, Rest),
        append(Rest, T, Negated),
        term_variables(HVs-Shared, Keep),
        copy_term(Keep-Negated, Keep1-Neg), Keep1 = Keep,
        list_conj(Neg, NegG),
        append(Negs, [\+ NegG], Negs1),
        leaf_rule(N, Ctx, HVs, Yes, Negs1, Clause)
    ).

%   The leading literals of the yes path that a no test need not repeat:
%   each of a predicate with one answer for its inputs (recall 1, such as
%   rs_size1/2 or a threshold), its inputs the head's or such literals'
%   outputs. They hold in the rule's own yes part with the same values, so
%   `\+ (rs_size1(A, D), lteq(D, 0.35), rs_size2(A, E), lteq(E, 0.13))`
%   reads `\+ (rs_size2(A, E), lteq(E, 0.13))` after `rs_size1(A, B),
%   lteq(B, 0.35)`, with the same meaning.
shared_prefix([L|Ls], Functional, Known, [L|Shared], Rest) :-
    functor(L, N, A), memberchk(N/A, Functional),
    term_variables(Known, KVs), term_variables(L, LVs),
    one_new_output(L, LVs, KVs), !,
    shared_prefix(Ls, Functional, Known-L, Shared, Rest).
shared_prefix(Ls, _, _, [], Ls).

%   A recall-1 literal determines at most its outputs: it may bind new
%   variables only when one of its places is already known (an input).
one_new_output(_, LVs, KVs) :-
    \+ ( member(V, LVs), \+ ( member(K, KVs), K == V ) ), !.    % a test on known values
one_new_output(_, LVs, KVs) :-
    member(V, LVs), member(K, KVs), K == V, !.

%!  tree_depth(+Tree, -Depth) is det.
%!  tree_leaves(+Tree, -Count) is det.
tree_depth(tree(_, _, _, Root, _), D) :- node_depth(Root, D).
node_depth(leaf(_, _), 0).
node_depth(node(_, Y, N, _), D) :-
    node_depth(Y, DY), node_depth(N, DN), D is 1 + max(DY, DN).

tree_leaves(tree(_, _, _, Root, _), K) :- node_leaves(Root, K).
node_leaves(leaf(_, _), 1).
node_leaves(node(_, Y, N, _), K) :-
    node_leaves(Y, KY), node_leaves(N, KN), K is KY + KN.

%!  print_tree(+Tree) is det.
%
%   Prints the tree as nested tests, each leaf with its class and the
%   training examples that reach it.
print_tree(tree(Head, _, Ins, Root, _)) :-
    copy_term(Head-Ins-Root, H-_-R),
    numbervars(H-R, 0, _),
    format("~W is decided by:~n", [H, [quoted(true), numbervars(true), spacing(next_argument)]]),
    print_node(R, 1).

print_node(leaf(C, D), _) :-
    format("~q  ~w~n", [C, D]).
print_node(node(T, Y, N, _), Ind) :-
    list_conj(T, G),
    format("~W ?~n", [G, [quoted(true), numbervars(true), spacing(next_argument)]]),
    Ind1 is Ind + 1,
    tab(Ind * 2), format("yes: "), print_node(Y, Ind1),
    tab(Ind * 2), format("no:  "), print_node(N, Ind1).

                 /*******************************
                 *        QUERY HELPERS         *
                 *******************************/

%!  prove_once(+Module, +Goals) is semidet.
%
%   The conjunction of Goals proved once in Module, bounded by
%   proof_inferences (an error or the bound proves nothing).
prove_once(M, Gs) :-
    list_conj(Gs, G),
    bounded_once(M:G).

%!  input_values(+Inputs, +Example, -Values) is det.
%
%   The example's arguments at the head's input places.
input_values(Ins, E, Vals) :-
    maplist(input_value(E), Ins, Vals).

input_value(E, in(I, _), V) :- arg(I, E, V).

%!  in_var(+Input, -Var) is det.
in_var(in(_, V), V).
