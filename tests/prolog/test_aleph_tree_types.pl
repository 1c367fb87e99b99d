/*  induce_tree's tree types beyond classification (aleph/aleph_tree.pl):
    a regression tree with a planted split on a numeric target
    (tests/prolog/aleph/prices: red objects cost 10 to 13, the others 29
    to 31), a class_probability tree's Laplace-corrected leaves and the
    gini impurity (tests/prolog/aleph/noisy), and a model tree with a line
    per leaf (tests/prolog/aleph/costs).
*/
:- module(test_aleph_tree_types, []).
:- use_module(library(plunit)).
:- use_module(library(aleph)).
:- use_module(aleph_fixtures, [read_fixture/2]).
:- use_module(library(lists)).

tree_of(Problem, Settings, Tree) :-
    read_fixture(Problem, Settings),
    induce_tree(Tree).

:- begin_tests(aleph_tree_types).

test(regression_tree_finds_the_planted_split) :-
    %   minpos 4: the root's two branches of four are leaves
    tree_of(prices, [tree_type=regression, minpos=4], Tree),
    Tree = tree(_, Dep, _, node(Test, leaf(Yes, _), leaf(No, _), _), _),
    assertion(Dep == 2),
    assertion(Test = [color(_, red)]),
    assertion(Yes =:= 11.5),
    assertion(No =:= 30.0).

test(regression_tree_rules_and_predictions) :-
    tree_of(prices, [tree_type=regression, minpos=4], Tree),
    tree_rules(Tree, Rules),
    assertion(Rules = [(price(A, 11.5) :- color(A, red)),
                       (price(B, 30) :- \+ color(B, red))]),
    tree_predict(Tree, price(o2, _), P2), assertion(P2 =:= 11.5),
    tree_predict(Tree, price(o7, _), P7), assertion(P7 =:= 30.0).

test(regression_tree_grows_within_a_branch) :-
    %   minpos 2: the red ones split again by size (big 10, 11; small 12, 13)
    tree_of(prices, [tree_type=regression, minpos=2], Tree),
    Tree = tree(_, _, _, node([color(_, red)], node(T2, leaf(Big, _), leaf(Small, _), _), _, _), _),
    assertion(T2 = [size(_, big)]),
    assertion(Big =:= 10.5),
    assertion(Small =:= 12.5).

test(regression_needs_numbers, [error(type_error(number, _))]) :-
    tree_of(noisy, [tree_type=regression], _).

test(class_probability_leaves) :-
    %   unpruned: b7 (green) is a leaf of its own; the other leaves are
    %   pure. Laplace: a leaf of 6 a's over 2 classes gives 7/8 and 1/8.
    tree_of(noisy, [tree_type=class_probability], Tree),
    aleph_tree_rules:tree_class_probabilities(Tree, class(_, a1), Pa),
    msort(Pa, Sorted),
    assertion(Sorted = [_-b, _-a]),
    Sorted = [P2-b, P1-a],
    assertion(abs(P1 - 7/8) < 1.0e-9),
    assertion(abs(P2 - 1/8) < 1.0e-9),
    tree_predict(Tree, class(_, b3), C), assertion(C == b).

test(class_probability_is_not_pruned) :-
    tree_of(noisy, [tree_type=class_probability, prune_tree=true], T1),
    tree_of(noisy, [tree_type=classification, prune_tree=true], T2),
    tree_leaves(T1, L1), tree_leaves(T2, L2),
    assertion(L1 > L2).

test(gini_splits_as_entropy_here) :-
    tree_of(noisy, [evalfn=gini], T1),
    tree_of(noisy, [], T2),
    assertion(T1 =@= T2).

test(model_tree_fits_a_line_per_leaf) :-
    %   costs: red 2 * size + 1, blue 5 * size; lin/3 is the model
    tree_of(costs, [tree_type=model], Tree),
    Tree = tree(_, _, _, node([color(_, blue)], leaf(model(LY, _), _), leaf(model(LN, _), _), _), _),
    assertion(LY = lin(_, _, m(5, 0))),
    assertion(LN = lin(_, _, m(2, 1))),
    tree_rules(Tree, Rules),
    assertion(Rules = [(price(A, B) :- color(A, blue), lin(A, B, m(5, 0))),
                       (price(C, D) :- \+ color(C, blue), lin(C, D, m(2, 1)))]).

test(model_tree_predicts_new_objects) :-
    %   o9 and o10 (size 10) are not examples
    tree_of(costs, [tree_type=model], Tree),
    tree_predict(Tree, price(o9, _), P9), assertion(P9 =:= 21),
    tree_predict(Tree, price(o10, _), P10), assertion(P10 =:= 50).

test(model_tree_without_models_is_a_regression_tree) :-
    tree_of(prices, [tree_type=model, minpos=4], T1),
    tree_of(prices, [tree_type=regression, minpos=4], T2),
    assertion(T1 =@= T2).

:- end_tests(aleph_tree_types).
