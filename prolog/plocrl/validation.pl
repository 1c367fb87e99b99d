:- module(plocrl_validation,
          [ training_examples/4,        % +Trial, +Examples, +PdisOf, -TrainExamples
            inner_folds/5,              % +TrainExamples, +PdisOf, +Options, -InnerPdisOf, -InnerTrials
            single_group_class/3,       % +TrainExamples, +PdisOf, -Class
            choose_settings/5,          % +Candidates, +Folds, :Evaluate, +Options, -Choice
            validation_score/3,         % +Measure, +Confusion, -Score
            check_candidates/1          % +Candidates
          ]).
:- autoload(library(error), [must_be/2, domain_error/2, type_error/2, existence_error/2]).
:- autoload(library(lists), [member/2, nth1/3, max_member/2, sum_list/2]).
:- autoload(library(apply), [maplist/2, maplist/3, include/3, foldl/4]).
:- autoload(library(option), [option/3]).
:- autoload(library(assoc), [list_to_assoc/2, get_assoc/3]).
:- autoload(library(aggregate), [aggregate_all/3]).
% loaded before the clauses are compiled, so that lambdas are expanded
% at compile time and share their free variables with the clause
:- use_module(library(yall)).

:- meta_predicate choose_settings(+, +, 3, +, -).

/** <module> Search settings chosen by validation on the training split only

Lever 5 of the ablation: the engine's settings (nodes, noise, minacc,
clauselength, ...) are chosen per trial and class without looking at the
test split. The training split of a trial is cut once more, "leave one
training group out": with the folder split a class has two training PDIS,
so inner fold K holds out the K-th training PDIS of every class and trains
on the rest; with k-fold the training folds of a class are dealt into at
most folds(N) groups (default 2) by their rank. Each candidate setting
list is learned and tested on every inner fold, the test counts are summed
over the folds and scored; the best candidate (the first of equals, so
list the preferred one first) is then used on the whole training split by
the runner (library(plocrl/experiment), settings(validate(Candidates))).

The score is the balanced accuracy (TPR + TNR) / 2 by default: a class's
inner test set has about five negatives per positive, and plain accuracy
would prefer an empty theory (an all-negative classifier scores 83 percent
on uw-objects). score(f1) and score(accuracy) are the alternatives.
*/

%!  training_examples(+Trial, +Examples, +PdisOf, -TrainExamples) is det.
%
%   The example(Id, Class, Set) terms of Examples outside their class's
%   test PDIS (or fold) in Trial = trial(N, [Class-TestPdis, ...]).
%   @error existence_error(pdis_of, Id), existence_error(test_pdis, Class)
training_examples(trial(_, Choice), Examples, PdisOf, Train) :-
    must_be(list, Examples),
    list_to_assoc(PdisOf, A),
    include(training_example(A, Choice), Examples, Train).

training_example(A, Choice, example(Id, C, _)) :-
    (   get_assoc(Id, A, P) -> true ; existence_error(pdis_of, Id) ),
    (   memberchk(C-TP, Choice) -> true ; existence_error(test_pdis, C) ),
    P \== TP.

%!  inner_folds(+TrainExamples, +PdisOf, +Options, -InnerPdisOf, -InnerTrials) is det.
%
%   Groups the training examples for the inner validation. A class's
%   training PDIS (the values PdisOf gives its scenes), in standard
%   order, are dealt into at most N groups g(1)..g(N) by rank (folds(N),
%   default 2). InnerPdisOf maps each training scene to its group;
%   InnerTrials are trial(K, [Class-g(K), ...]) for K = 1..M, M the
%   largest number of groups any class has, so library(plocrl/split)'s
%   trial_sets/6 gives the inner sets as it gives the outer ones.
%   @error domain_error(validation_groups, Class) when a class has a
%          single training PDIS and folds(N) asks for more (nothing to
%          hold out).
inner_folds(Train, PdisOf, Options, InnerPdisOf, InnerTrials) :-
    must_be(list, Train),
    option(folds(N), Options, 2),
    must_be(positive_integer, N),
    (   N < 2 -> domain_error(validation_folds(at_least_2), N) ; true ),
    list_to_assoc(PdisOf, A),
    findall(C-P, ( member(example(Id, C, _), Train), pdis(A, Id, P) ), CP0),
    sort(CP0, CP),
    findall(C, member(C-_, CP), Cs0),
    sort(Cs0, Classes),
    (   Classes == [] -> domain_error(non_empty_training_split, Train) ; true ),
    findall(C-Ps, ( member(C, Classes), findall(P, member(C-P, CP), Ps) ), ClassPdis),
    forall(member(C-Ps, ClassPdis),
           ( length(Ps, L), L >= 2 -> true ; domain_error(validation_groups, C) )),
    findall(Id-g(G),
            ( member(example(Id, C, _), Train), pdis(A, Id, P),
              memberchk(C-Ps, ClassPdis), nth1(R, Ps, P),
              G is (R - 1) mod N + 1 ),
            IP0),
    sort(IP0, InnerPdisOf),
    aggregate_all(max(G), member(_-g(G), InnerPdisOf), M),
    findall(trial(K, Choice),
            ( between(1, M, K),
              findall(C-g(K), member(C, Classes), Choice) ),
            InnerTrials).

pdis(A, Id, P) :-
    (   get_assoc(Id, A, P) -> true ; existence_error(pdis_of, Id) ).

%!  single_group_class(+TrainExamples, +PdisOf, -Class) is semidet.
%
%   Class is the first class (standard order) whose training examples
%   come from a single PDIS (or fold): inner_folds/5 has nothing to hold
%   out for it. A dataset of two instance sets per class is like that
%   under the folder split.
single_group_class(Train, PdisOf, Class) :-
    must_be(list, Train),
    list_to_assoc(PdisOf, A),
    findall(C-P, ( member(example(Id, C, _), Train), pdis(A, Id, P) ), CP0),
    sort(CP0, CP),
    findall(C, member(C-_, CP), Cs0),
    sort(Cs0, Classes),
    member(Class, Classes),
    aggregate_all(count, member(Class-_, CP), 1), !.

%!  check_candidates(+Candidates) is det.
%
%   Candidates is a non-empty list of setting lists (Name=Value).
check_candidates(Cs) :-
    must_be(list, Cs),
    (   Cs == [] -> domain_error(non_empty_candidates, Cs) ; true ),
    maplist(check_candidate, Cs).

check_candidate(S) :-
    must_be(list, S),
    maplist([X]>>( X = (N=V), atom(N), ground(V) -> true ; type_error(setting, X) ), S).

%!  choose_settings(+Candidates, +Folds, :Evaluate, +Options, -Choice) is det.
%
%   Evaluates every candidate (a list of Name=Value settings) on every
%   fold of Folds by call(Evaluate, Candidate, Fold, Confusion),
%   Confusion confusion(TP, FP, FN, TN) on the fold's test examples, sums
%   the confusions per candidate and scores them (validation_score/3 with
%   score(M), default balanced_accuracy). Choice is choice(Best, Scores),
%   Scores a list Candidate-score(Score, confusion(...)) in the order of
%   Candidates, Best the first candidate of the highest score.
%   @error domain_error(non_empty_validation_folds, []) without folds.
choose_settings(Cands, Folds, Eval, Options, choice(Best, Scores)) :-
    check_candidates(Cands),
    must_be(list, Folds),
    (   Folds == [] -> domain_error(non_empty_validation_folds, Folds) ; true ),
    option(score(Measure), Options, balanced_accuracy),
    maplist(candidate_score(Eval, Folds, Measure), Cands, Scores),
    findall(S, member(_-score(S, _), Scores), Ss),
    max_member(Max, Ss),
    once(member(Best-score(Max, _), Scores)).

candidate_score(Eval, Folds, Measure, Cand, Cand-score(Score, Sum)) :-
    maplist(fold_confusion(Eval, Cand), Folds, Cs),
    foldl(add_confusion, Cs, confusion(0, 0, 0, 0), Sum),
    validation_score(Measure, Sum, Score).

fold_confusion(Eval, Cand, Fold, C) :-
    call(Eval, Cand, Fold, C),
    (   C = confusion(TP, FP, FN, TN), maplist(integer, [TP, FP, FN, TN]) -> true
    ;   type_error(confusion, C)
    ).

add_confusion(confusion(A, B, C, D), confusion(A0, B0, C0, D0), confusion(A1, B1, C1, D1)) :-
    A1 is A0 + A, B1 is B0 + B, C1 is C0 + C, D1 is D0 + D.

%!  validation_score(+Measure, +Confusion, -Score) is det.
%
%   Measure balanced_accuracy ((TP/(TP+FN) + TN/(TN+FP)) / 2, a rate
%   without examples counting 1), f1 (2 TP / (2 TP + FP + FN), 0 when all
%   three are 0) or accuracy.
validation_score(M, confusion(TP, FP, FN, TN), S) :-
    (   M == balanced_accuracy
    ->  rate(TP, FN, TPR), rate(TN, FP, TNR), S is float((TPR + TNR) / 2)
    ;   M == f1
    ->  D is 2 * TP + FP + FN, ( D =:= 0 -> S = 0.0 ; S is float(2 * TP / D) )
    ;   M == accuracy
    ->  T is TP + FP + FN + TN,
        ( T =:= 0 -> domain_error(non_empty_test_set, confusion(TP, FP, FN, TN)) ; S is float((TP + TN) / T) )
    ;   domain_error(validation_score, M)
    ).

rate(Hit, Miss, R) :- T is Hit + Miss, ( T =:= 0 -> R = 1.0 ; R is Hit / T ).
