:- module(plocrl_object_baseline,
          [ object_descriptor/2,        % +Regions, -Vector
            object_descriptor_names/1,  % -Names
            object_baseline_run/4       % +Examples, +PdisOf, +Trials, -Results
          ]).
:- autoload(library(error), [must_be/2, domain_error/2]).
:- autoload(library(lists), [member/2, nth1/3, sum_list/2, max_member/2, numlist/3]).
:- autoload(library(apply), [maplist/3, maplist/4, foldl/4, include/3]).
:- autoload(library(pairs), [pairs_keys_values/3]).
:- autoload(library(aggregate), [aggregate_all/3]).
% loaded before the clauses are compiled, so that lambdas are expanded
% at compile time and share their free variables with the clause
:- use_module(library(yall)).
:- autoload(library(plocrl), [region_feature/3, set_feature/3]).
:- autoload(library(plocrl/baseline), [svm_classify/6]).
:- autoload(library(plocrl/validation), [training_examples/4]).

/** <module> The non-relational baseline for examples that are region sets

library(plocrl/baseline) describes a whole frame, which is the example of
a uw-objects crop. In a labelled scene (osd) an example is an object, the
regions whose majority label it is, and several objects share a frame, so
the frame descriptor does not apply. Here an example is described by its
regions' raw values, without any relation between them: the number of
regions, their points, the region set's OBB extents (metres), the
largest region's share of the points and its OBB extents, and a histogram
(6 bins over 0..180 degrees, weighted by points) of each region normal's
angle to the largest region's normal. The same RBF SVM (C and gamma by
cross-validation on the training split only, the folds being the training
PDIS or k-fold folds) classifies them.
*/

%!  object_descriptor_names(-Names) is det.
object_descriptor_names([ n_regions, points, set_d1, set_d2, set_d3, largest_share,
                          largest_d1, largest_d2, largest_d3,
                          rel_0, rel_1, rel_2, rel_3, rel_4, rel_5 ]).

%!  object_descriptor(+Regions, -Vector) is det.
%
%   The descriptor of a non-empty list of regions r(SceneId, N) of
%   registered scenes, in the order of object_descriptor_names/1.
%   @error domain_error(non_empty_region_set, []) for no regions.
object_descriptor(Rs, V) :-
    must_be(list, Rs),
    (   Rs == [] -> domain_error(non_empty_region_set, Rs) ; true ),
    length(Rs, NR),
    maplist([R, P-R]>>region_feature(R, point_count, P), Rs, PRs),
    foldl([P-_, A0, A]>>(A is A0 + P), PRs, 0, Total),
    max_member(PL-L, PRs),
    Share is PL / max(1, Total),
    set_feature(Rs, rs_obb_d1, S1), set_feature(Rs, rs_obb_d2, S2), set_feature(Rs, rs_obb_d3, S3),
    region_feature(L, obb_d1, L1), region_feature(L, obb_d2, L2), region_feature(L, obb_d3, L3),
    unit_normal(L, NL),
    numlist(0, 5, Bins),
    maplist(rel_bin(PRs, NL, Total), Bins, Hist),
    V = [NR, Total, S1, S2, S3, Share, L1, L2, L3|Hist].

unit_normal(R, [X, Y, Z]) :-
    region_feature(R, normal_x, X), region_feature(R, normal_y, Y), region_feature(R, normal_z, Z).

rel_bin(PRs, NL, Total, B, F) :-
    aggregate_all(sum(P),
                  ( member(P-R, PRs), unit_normal(R, N), angle_deg(NL, N, A),
                    K is min(5, floor(A / 30)), K =:= B ),
                  S),
    F is S / max(1, Total).

rank_in(Values, V, K) :- once(nth1(K, Values, V)).

angle_deg([A, B, C], [X, Y, Z], D) :-
    Dot is max(-1.0, min(1.0, A*X + B*Y + C*Z)),
    D is acos(Dot) * 180 / pi.

%!  object_baseline_run(+Examples, +PdisOf, +Trials, -Results) is det.
%
%   Examples are example(SceneId, Class, Regions), PdisOf SceneId-Pdis
%   (or fold), Trials trial(N, [Class-TestPdis, ...]) as the runner makes
%   them (library(plocrl/experiment)'s experiment_prepared/3). Results are
%   result(N, Class, Properties) per trial and class in the runner's
%   shape, tp/fp/fn/tn the one-against-the-rest reading of the SVM's
%   single prediction per test example, rules(0), compression(0),
%   method(svm_object_baseline), svm(C, Gamma, Cv, NFolds), learn_time(S).
object_baseline_run(Examples, PdisOf, Trials, Results) :-
    must_be(list, Examples),
    maplist([example(Id, C, Rs), d(Id, C, Rs, V)]>>object_descriptor(Rs, V), Examples, Ds),
    findall(C, member(example(_, C, _), Examples), Cs0),
    sort(Cs0, Classes),
    findall(Rs1, ( member(T, Trials), trial_results(T, Ds, Examples, PdisOf, Classes, Rs1) ), Rss),
    foldl([X, A0, A]>>append(A0, X, A), Rss, [], Results).

trial_results(Trial, Ds, Examples, PdisOf, Classes, Results) :-
    get_time(T0),
    training_examples(Trial, Examples, PdisOf, Train),
    findall(V-(C-F),
            ( member(example(Id, C, Rs), Train), memberchk(d(Id, C, Rs, V), Ds),
              memberchk(Id-F, PdisOf) ),
            TrainRows),
    pairs_keys_values(TrainRows, TrainX, CF),
    maplist([C-_, C]>>true, CF, TrainY),
    % the SVM's folds must be atomic: the rank of each PDIS or fold term
    maplist([_-F, F]>>true, CF, Fs),
    sort(Fs, FVs),
    maplist(rank_in(FVs), Fs, Folds),
    findall(d(Id, C, Rs, V), ( member(d(Id, C, Rs, V), Ds), \+ memberchk(example(Id, C, Rs), Train) ), Test),
    maplist([d(_, _, _, V), V]>>true, Test, TestX),
    svm_classify(TrainX, TrainY, Folds, TestX, Predicted, Svm),
    get_time(T1), Seconds is T1 - T0,
    Trial = trial(N, _),
    maplist([d(_, C, _, _), P, C-P]>>true, Test, Predicted, Pairs),
    findall(result(N, C, [tp(TP), fp(FP), fn(FN), tn(TN), rules(0), compression(0),
                          method(svm_object_baseline), Svm, learn_time(Seconds)]),
            ( member(C, Classes),
              aggregate_all(count, member(C-C, Pairs), TP),
              aggregate_all(count, ( member(C-P, Pairs), P \== C ), FN),
              aggregate_all(count, ( member(O-C, Pairs), O \== C ), FP),
              length(Pairs, All), TN is All - TP - FN - FP ),
            Results).
