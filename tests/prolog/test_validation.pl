:- module(test_validation, [test_validation/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(aleph), [read_all/3, aleph_induce/2, test/4]).
:- use_module(library(plocrl/validation)).

/** <module> Tests of lever 5: settings chosen by validation on training data

The inner folds on hand-made examples (folder split: two training PDIS per
class; k-fold: four training folds dealt into two groups), the scores on
hand-made confusions, and the choice with the real engine on a tiny
problem (tests/prolog/fixtures_validation) whose answer is known: red/1
covers one training negative, so noise 0 learns no rule and misses every
test positive, noise 1 learns good(A) :- red(A) and gets all of them.
*/

test_validation :-
    run_tests([validation]).

fixture(Name, Path) :-
    module_property(test_validation, file(Here)),
    file_directory_name(Here, Dir),
    atomic_list_concat([Dir, '/fixtures_validation/', Name], Path).

% The engine on the fixture: learn on good.f/good.n, test on fold K's set.
engine_eval(Settings, fold(K), confusion(TP, FP, FN, TN)) :-
    fixture('good.b', B), fixture('good.f', F), fixture('good.n', N),
    format(atom(TF0), 'fold~w_test.f', [K]), format(atom(TN0), 'fold~w_test.n', [K]),
    fixture(TF0, TF), fixture(TN0, TNF),
    with_output_to(string(_),
                   ( read_all(B, F, N),
                     aleph_induce([verbose=0|Settings], _),
                     test(TF, noshow, TP, NP),
                     test(TNF, noshow, FP, NN) )),
    FN is NP - TP, TN is NN - FP.

% Hand-made: a table of confusions per candidate and fold.
table_eval(Settings, Fold, C) :-
    once(table_conf(Settings, Fold, C)).
table_conf([noise=5], 1, confusion(3, 1, 1, 5)).
table_conf([noise=5], 2, confusion(2, 0, 2, 6)).
table_conf([noise=10], 1, confusion(4, 2, 0, 4)).
table_conf([noise=10], 2, confusion(4, 3, 0, 3)).

examples([ example(a1x, a, []), example(a1y, a, []), example(a2x, a, []), example(a3x, a, []),
           example(b1x, b, []), example(b2x, b, []), example(b3x, b, []) ]).
pdis_of([ a1x-a1, a1y-a1, a2x-a2, a3x-a3, b1x-b1, b2x-b2, b3x-b3 ]).

:- begin_tests(validation).

test(training_examples_leave_out_test_pdis) :-
    examples(Es), pdis_of(PO),
    training_examples(trial(1, [a-a3, b-b1]), Es, PO, Tr),
    findall(Id, member(example(Id, _, _), Tr), Ids),
    assertion(Ids == [a1x, a1y, a2x, b2x, b3x]).

test(inner_folds_folder_split) :-
    examples(Es), pdis_of(PO),
    training_examples(trial(1, [a-a3, b-b1]), Es, PO, Tr),
    inner_folds(Tr, PO, [], IPO, ITs),
    assertion(IPO == [a1x-g(1), a1y-g(1), a2x-g(2), b2x-g(1), b3x-g(2)]),
    assertion(ITs == [trial(1, [a-g(1), b-g(1)]), trial(2, [a-g(2), b-g(2)])]).

test(inner_folds_kfold_two_groups) :-
    Es = [ example(s1, box, []), example(s2, box, []), example(s3, box, []),
           example(s4, box, []), example(s5, cyl, []), example(s6, cyl, []) ],
    PO = [ s1-fold(1), s2-fold(2), s3-fold(4), s4-fold(5), s5-fold(2), s6-fold(4) ],
    inner_folds(Es, PO, [folds(2)], IPO, ITs),
    assertion(IPO == [s1-g(1), s2-g(2), s3-g(1), s4-g(2), s5-g(1), s6-g(2)]),
    assertion(length(ITs, 2)).

test(inner_folds_need_two_groups, [error(domain_error(validation_groups, b), _)]) :-
    Es = [ example(x, a, []), example(y, a, []), example(z, b, []) ],
    inner_folds(Es, [x-p1, y-p2, z-q1], [], _, _).

test(single_group_class_names_the_class) :-
    Es = [ example(x, a, []), example(y, a, []), example(z, b, []), example(w, c, []) ],
    single_group_class(Es, [x-p1, y-p2, z-q1, w-r1], C),
    assertion(C == b).

test(single_group_class_fails_when_every_class_has_two, [fail]) :-
    examples(Es), pdis_of(PO),
    training_examples(trial(1, [a-a3, b-b1]), Es, PO, Tr),
    single_group_class(Tr, PO, _).

test(scores) :-
    validation_score(balanced_accuracy, confusion(3, 1, 1, 5), BA),
    assertion(abs(BA - (0.75 + 5/6) / 2) < 1e-12),
    validation_score(f1, confusion(3, 1, 1, 5), F1),
    assertion(abs(F1 - 0.75) < 1e-12),
    validation_score(accuracy, confusion(3, 1, 1, 5), A),
    assertion(abs(A - 0.8) < 1e-12),
    % nothing to find and nothing claimed: both rates 1
    validation_score(balanced_accuracy, confusion(0, 0, 0, 4), B0),
    assertion(B0 =:= 1.0).

test(choice_from_summed_confusions) :-
    % noise 5: confusion(5,1,3,11), BA (5/8 + 11/12)/2 = 0.7708;
    % noise 10: confusion(8,5,0,7), BA (1 + 7/12)/2 = 0.7917
    choose_settings([[noise=5], [noise=10]], [1, 2], table_eval, [], choice(Best, Scores)),
    assertion(Best == [noise=10]),
    Scores = [[noise=5]-score(S5, C5), [noise=10]-score(S10, C10)],
    assertion(C5 == confusion(5, 1, 3, 11)),
    assertion(C10 == confusion(8, 5, 0, 7)),
    assertion(abs(S5 - (5/8 + 11/12) / 2) < 1e-12),
    assertion(abs(S10 - (1 + 7/12) / 2) < 1e-12),
    % by F1: noise 5 10/(10+1+3) = 0.714, noise 10 16/(16+5) = 0.762
    choose_settings([[noise=5], [noise=10]], [1, 2], table_eval, [score(f1)], choice(BF, _)),
    assertion(BF == [noise=10]),
    % by plain accuracy: 16/20 = 0.8 against 15/20 = 0.75
    choose_settings([[noise=5], [noise=10]], [1, 2], table_eval, [score(accuracy)], choice(BA, _)),
    assertion(BA == [noise=5]).

test(engine_choice_known) :-
    choose_settings([[noise=0], [noise=1]], [fold(1), fold(2)], engine_eval, [],
                    choice(Best, Scores)),
    assertion(Best == [noise=1]),
    assertion(Scores == [[noise=0]-score(0.5, confusion(0, 0, 3, 3)),
                         [noise=1]-score(1.0, confusion(3, 0, 0, 3))]).

test(ties_go_to_the_first_candidate) :-
    choose_settings([[noise=1], [noise=2]], [fold(1), fold(2)], engine_eval, [],
                    choice(Best, [_-score(S1, _), _-score(S2, _)])),
    assertion(S1 =:= S2),
    assertion(Best == [noise=1]).

test(bad_candidates, [error(type_error(setting, noise(1)), _)]) :-
    check_candidates([[noise(1)]]).

test(no_folds, [error(domain_error(non_empty_validation_folds, []), _)]) :-
    choose_settings([[noise=1]], [], table_eval, [], _).

:- end_tests(validation).
