:- module(plocrl_baseline,
          [ scene_descriptor/3,         % +SceneOrFile, +Options, -Vector
            descriptor_names/1,         % -Names
            baseline_descriptors/3,     % +Scenes, +Options, -IdVectors
            svm_classify/4,             % +TrainVectors, +TrainLabels, +TestVectors, -Predicted
            svm_classify/6,             % +TrainVectors, +TrainLabels, +Folds, +TestVectors, -Predicted, -Choice
            svm_classify/7,             % +TrainVectors, +TrainLabels, +Folds, +TestVectors, +Options, -Predicted, -Choice
            baseline_trial/3,           % +TrainScenes, +TestScenes, -Predictions
            baseline_trial/5,           % +TrainScenes, +TestScenes, +Options, -Predictions, -Info
            baseline_run/3,             % +ScenesOrDataset, +Trials, -Results
            baseline_run/4              % +ScenesOrDataset, +Trials, +Options, -Results
          ]).
:- autoload(library(error), [must_be/2, type_error/2, domain_error/2, existence_error/2]).
:- autoload(library(lists), [member/2, nth0/3, nth1/3, append/2, append/3]).
:- autoload(library(apply), [maplist/2, maplist/3, maplist/4, include/3]).
:- autoload(library(aggregate), [aggregate_all/3]).
:- autoload(library(option), [option/2, option/3]).
:- autoload(library(pairs), [pairs_keys_values/3, pairs_values/2, pairs_keys/2]).
:- autoload(library(thread), [concurrent_maplist/3]).
:- autoload(library(assoc), [list_to_assoc/2, get_assoc/3]).
:- autoload(library(plocrl), [scene_open/3, scene_register/3, scene_id/2, scene_registered/3]).
:- autoload(library(plocrl/dataset), [dataset_scenes/2]).
:- autoload(library(plocrl/baseline_native),
            [ baseline_descriptor_native/2, baseline_descriptor_names_native/1,
              svm_classify_native/7 ]).

/** <module> A non-relational baseline: an RBF SVM on a depth descriptor

The report compares its relational learner with a non-relational one
(Table 7.6, depth kernel descriptors of Bo et al.). Ours
is an RBF SVM (OpenCV's cv::ml::SVM) on one descriptor per frame of the
whole frame (cpp/core/descriptor.hpp): a 2-D histogram of normal
directions, a histogram of the normals' angles to the dominant plane, the
sorted OBB extents of all valid points in metres, the point count and a
few region statistics. Features are standardised on the training split;
C and gamma are chosen by cross-validation on the training split only,
each fold holding out whole PDIS (cpp/core/svm_baseline.hpp).

It runs on the runner's splits: a trial is `trial(N, [Class-TestPdis,
...])` (library(plocrl/split)); a scene `scene(Id, File, Class, Pdis,
Options)` (library(plocrl/dataset)) is in the test set of trial N when
its PDIS (or its k-fold fold, given by pdis_of(Pairs)) is its class's
test PDIS. Results have the runner's shape, `result(Trial, Class,
Properties)` with tp, fp, fn, tn of the one-against-the-rest reading of
the multi-class predictions, so library(plocrl/metrics) applies as it is:
multiclass_accuracy/3 gives the true multi-class accuracy (each test frame
has exactly one predicted class). The SVM has no rules: rules(0) and
compression(0). `./plocrl learn --data` runs it beside the learner
(library(plocrl/experiment_baseline)); the baseline alone on a whole
dataset with its accuracy and timings is experiment scaffolding,
plocrl_experiments(baseline_evaluation).
*/

%!  scene_descriptor(+SceneOrFile, +Options, -Vector) is det.
%
%   The descriptor of a registered scene (handle or registered id;
%   Options ignored) or of a frame file, opened as by scene_open/3 with
%   Options. Vector is
%   a list of numbers in the order of descriptor_names/1.
%   @error domain_error(plocrl_parameters, Message) when the frame has
%          fewer than 3 valid points.
%   @error existence_error(file, File) for a missing file.
scene_descriptor(Scene, Options, Vector) :-
    must_be(list, Options),
    (   blob(Scene, plocrl_scene)
    ->  scene_id(Scene, Id)
    ;   atom(Scene), scene_registered(Scene, _, _)
    ->  Id = Scene
    ;   scene_open(Scene, S, Options),
        scene_id(S, Id)
    ),
    baseline_descriptor_native(Id, Vector).

%!  descriptor_names(-Names) is det.
%
%   The name of each descriptor component, e.g. `normal_t6_p2`, `obb_d1`,
%   `point_count`.
descriptor_names(Names) :-
    baseline_descriptor_names_native(Names).

%!  baseline_descriptors(+Scenes, +Options, -IdVectors) is det.
%
%   Registers every scene(Id, File, Class, Pdis, SceneOptions) and
%   computes its descriptor, on threads(N) threads (default: the cores).
%   IdVectors is a list Id-Vector, Vector `none` for a frame whose
%   descriptor cannot be computed (a warning says why); such a frame
%   is left out of training and predicted as class `none` in testing, so
%   it counts as a miss.
baseline_descriptors(Scenes, Options, IdVectors) :-
    must_be(list, Scenes),
    maplist(check_scene, Scenes),
    forall(member(scene(Id, File, _, _, SOs), Scenes), scene_register(Id, File, SOs)),
    threads(Options, T),
    findall(Id, member(scene(Id, _, _, _, _), Scenes), Ids),
    concurrent_maplist_n(T, safe_descriptor, Ids, Vectors),
    pairs_keys_values(IdVectors, Ids, Vectors).

safe_descriptor(Id, V) :-
    catch(baseline_descriptor_native(Id, V), E,
          ( print_message(warning, format("baseline: no descriptor for ~q: ~p", [Id, E])),
            V = none )).

concurrent_maplist_n(1, G, Xs, Ys) :- !, maplist(G, Xs, Ys).
concurrent_maplist_n(_, G, Xs, Ys) :- concurrent_maplist(G, Xs, Ys).

check_scene(S) :-
    (   S = scene(Id, File, Class, _, Os), atom(Id), atom(File), atom(Class), is_list(Os)
    ->  true
    ;   type_error(dataset_scene, S)
    ).

threads(Options, N) :-
    (   option(threads(N), Options) -> must_be(positive_integer, N)
    ;   current_prolog_flag(cpu_count, N0), N is max(1, N0)
    ).

%!  svm_classify(+TrainVectors, +TrainLabels, +TestVectors, -Predicted) is det.
%!  svm_classify(+TrainVectors, +TrainLabels, +Folds, +TestVectors, -Predicted, -Choice) is det.
%!  svm_classify(+TrainVectors, +TrainLabels, +Folds, +TestVectors, +Options, -Predicted, -Choice) is det.
%
%   Trains the RBF SVM on TrainVectors (lists of numbers, one length)
%   labelled TrainLabels (atoms or integers, at least two distinct) and
%   predicts a label for each of TestVectors. Folds gives each training
%   vector its cross-validation fold (any atomic values; `[]`: three folds
%   round robin). Choice is svm(C, Gamma, CvAccuracy, NFolds). Options:
%   grid(CValues, GammaValues), the values searched (default: C = 0.5,
%   2, ..., 2048 and gamma = 1/512, 1/128, ..., 0.5, see
%   cpp/core/svm_baseline.hpp; gamma is for standardised features).
%
%   ==
%   ?- svm_classify([[0,0],[0,1],[5,5],[5,6]], [a,a,b,b], [[0,0.5],[5,5.5]], P).
%   P = [a, b].
%   ==
%   @error domain_error(plocrl_parameters, Message) for ragged or
%          non-finite vectors, one class, or mismatched lengths.
svm_classify(TrainX, TrainY, TestX, Predicted) :-
    svm_classify(TrainX, TrainY, [], TestX, Predicted, _).

svm_classify(TrainX, TrainY, Folds, TestX, Predicted, Choice) :-
    svm_classify(TrainX, TrainY, Folds, TestX, [], Predicted, Choice).

svm_classify(TrainX, TrainY, Folds, TestX, Options, Predicted, Choice) :-
    must_be(list, Options),
    (   option(grid(Cs, Gs), Options)
    ->  must_be(list(number), Cs), must_be(list(number), Gs),
        Grid = grid(Cs, Gs)
    ;   Grid = default
    ),
    must_be(list, TrainX),
    must_be(list, TrainY),
    must_be(list, Folds),
    must_be(list, TestX),
    sort(TrainY, Labels),
    maplist(label_index(Labels), TrainY, Ys),
    sort(Folds, FoldValues),
    maplist(label_index(FoldValues), Folds, Fs),
    svm_classify_native(TrainX, Ys, Fs, TestX, Grid, Ps, Choice),
    maplist([I, L]>>nth0(I, Labels, L), Ps, Predicted).

label_index(Labels, L, I) :-
    (   nth0(I0, Labels, L0), L0 == L -> I = I0 ; domain_error(label, L) ).

%!  baseline_trial(+TrainScenes, +TestScenes, -Predictions) is det.
%!  baseline_trial(+TrainScenes, +TestScenes, +Options, -Predictions, -Info) is det.
%
%   Trains on TrainScenes, predicts TestScenes (scene/5 terms).
%   Predictions is a list prediction(Id, Class, Predicted) in the order
%   of TestScenes. The training folds are the PDIS: a training scene's
%   fold is the rank of its PDIS among its class's training PDIS.
%   Options: pdis_of(Pairs) (Id-Pdis, replacing the scenes' own PDIS, as
%   for a k-fold split), descriptors(IdVectors) (precomputed by
%   baseline_descriptors/3), threads(N), grid(Cs, Gs) (as svm_classify/7),
%   folds(F): `pdis` (default, as above) or `round_robin` (three folds
%   dealt in scene order, which keeps frames of one instance on both sides
%   of a fold). Info is
%   info(svm(C, Gamma, CvAccuracy, NFolds), TrainSize, Seconds).
baseline_trial(Train, Test, Predictions) :-
    baseline_trial(Train, Test, [], Predictions, _).

baseline_trial(Train, Test, Options, Predictions, info(Choice, NTrain, Seconds)) :-
    must_be(list, Train),
    must_be(list, Test),
    must_be(list, Options),
    (   option(descriptors(IdVs), Options)
    ->  true
    ;   append(Train, Test, All),
        baseline_descriptors(All, Options, IdVs)
    ),
    list_to_assoc(IdVs, VA),
    pdis_assoc(Options, Train, PA),
    get_time(T0),
    findall(V-(C-P),
            ( member(scene(Id, _, C, _, _), Train),
              descriptor_of(VA, Id, V), V \== none,
              get_assoc(Id, PA, P) ),
            TrainRows),
    length(TrainRows, NTrain),
    pairs_keys_values(TrainRows, TrainX, ClassPdis),
    pairs_keys(ClassPdis, TrainY),
    option(folds(FoldKind), Options, pdis),
    must_be(oneof([pdis, round_robin]), FoldKind),
    (   FoldKind == pdis
    ->  maplist(fold_rank(ClassPdis), ClassPdis, Folds)
    ;   Folds = []
    ),
    findall(Id-V, ( member(scene(Id, _, _, _, _), Test), descriptor_of(VA, Id, V) ), TestIdVs),
    include([_-V]>>(V \== none), TestIdVs, Usable),
    pairs_values(Usable, TestX),
    svm_classify(TrainX, TrainY, Folds, TestX, Options, Ps, Choice),
    pairs_keys(Usable, UsableIds),
    pairs_keys_values(Predicted0, UsableIds, Ps),
    list_to_assoc(Predicted0, PredA),
    maplist(prediction(PredA), Test, Predictions),
    get_time(T1),
    Seconds is T1 - T0.


descriptor_of(VA, Id, V) :-
    (   get_assoc(Id, VA, V) -> true ; existence_error(descriptor, Id) ).

prediction(PredA, scene(Id, _, C, _, _), prediction(Id, C, P)) :-
    (   get_assoc(Id, PredA, P) -> true ; P = none ).

pdis_assoc(Options, Scenes, A) :-
    (   option(pdis_of(Pairs), Options)
    ->  must_be(list, Pairs)
    ;   findall(Id-P, member(scene(Id, _, _, P, _), Scenes), Pairs)
    ),
    list_to_assoc(Pairs, A).

% A training frame's fold: the rank of its PDIS among its class's PDIS
% in training, so each fold holds out one instance of every class.
fold_rank(All, C-P, Rank) :-
    findall(Q, member(C-Q, All), Qs0),
    sort(Qs0, Qs),
    nth1(Rank, Qs, P), !.

%!  baseline_run(+ScenesOrDataset, +Trials, -Results) is det.
%!  baseline_run(+ScenesOrDataset, +Trials, +Options, -Results) is det.
%
%   Runs the baseline on every trial of Trials (trial(N, [Class-TestPdis,
%   ...]) terms, as library(plocrl/split) gives them) over the scenes (a
%   list of scene/5 terms, or a dataset(Name, Options) term). Results is a
%   list result(N, Class, Properties), one per trial and class, in trial
%   then class order, Properties being tp(TP), fp(FP), fn(FN), tn(TN),
%   rules(0), compression(0), method(svm_baseline), confusion_row(Pairs)
%   (Predicted-Count over Class's test frames), svm(C, Gamma, Cv, NFolds),
%   train_size(N), learn_time(Seconds), predictions(Ps) (Id-Predicted of
%   Class's test frames). Options as baseline_trial/5, plus
%   descriptor_time(-Seconds) to learn the time spent on descriptors.
%
%   ==
%   ?- dataset('experiments/datasets.pl', uw_objects, D), dataset_scenes(D, Ss),
%      class_pdis(Ss, CP), folder_split_trials(CP, [seed(1), trials(5)], Ts),
%      baseline_run(Ss, Ts, Rs), multiclass_accuracy(Rs, _, Acc).
%   ==
baseline_run(Scenes, Trials, Results) :-
    baseline_run(Scenes, Trials, [], Results).

baseline_run(ScenesOrDataset, Trials, Options, Results) :-
    must_be(list, Options),
    (   ScenesOrDataset = dataset(_, _)
    ->  dataset_scenes(ScenesOrDataset, Scenes)
    ;   Scenes = ScenesOrDataset
    ),
    must_be(list, Trials),
    get_time(T0),
    (   option(descriptors(IdVs), Options)
    ->  true
    ;   baseline_descriptors(Scenes, Options, IdVs)
    ),
    get_time(T1),
    (   option(descriptor_time(DT), Options) -> DT is T1 - T0 ; true ),
    pdis_assoc(Options, Scenes, PA),
    findall(C, member(scene(_, _, C, _, _), Scenes), Cs0),
    sort(Cs0, Classes),
    TrialOptions = [descriptors(IdVs), pdis_of_assoc(PA)|Options],
    threads(Options, NT),
    concurrent_maplist_n(NT, run_trial(Scenes, Classes, TrialOptions), Trials, PerTrial),
    append(PerTrial, Results).

run_trial(Scenes, Classes, Options, Trial, Results) :-
    (   Trial = trial(N, Choice), integer(N), is_list(Choice)
    ->  true
    ;   type_error(trial, Trial)
    ),
    memberchk(pdis_of_assoc(PA), Options),
    partition_scenes(Scenes, PA, Choice, Train, Test),
    (   Test == [] -> domain_error(non_empty_test_set, Trial) ; true ),
    baseline_trial(Train, Test, [threads(1)|Options], Predictions, info(Svm, NTrain, Seconds)),
    findall(result(N, C, Props),
            ( member(C, Classes),
              class_result(C, Predictions, Svm, NTrain, Seconds, Props) ),
            Results).

partition_scenes(Scenes, PA, Choice, Train, Test) :-
    findall(S, ( member(S, Scenes), scene_role(PA, Choice, S, test) ), Test),
    findall(S, ( member(S, Scenes), scene_role(PA, Choice, S, train) ), Train).

scene_role(PA, Choice, scene(Id, _, C, _, _), Role) :-
    (   get_assoc(Id, PA, P) -> true ; existence_error(pdis_of, Id) ),
    (   memberchk(C-TP, Choice) -> true ; existence_error(test_pdis, C) ),
    (   P == TP -> Role = test ; Role = train ).

class_result(C, Predictions, Svm, NTrain, Seconds,
             [ tp(TP), fp(FP), fn(FN), tn(TN), rules(0), compression(0),
               method(svm_baseline), confusion_row(Row), Svm, train_size(NTrain),
               learn_time(Seconds), predictions(Own) ]) :-
    aggregate_all(count, member(prediction(_, C, C), Predictions), TP),
    aggregate_all(count, ( member(prediction(_, C, P), Predictions), P \== C ), FN),
    aggregate_all(count, ( member(prediction(_, O, C), Predictions), O \== C ), FP),
    length(Predictions, Total),
    TN is Total - TP - FN - FP,
    findall(Id-P, member(prediction(Id, C, P), Predictions), Own),
    pairs_values(Own, Ps0),
    msort(Ps0, Ps),
    count_runs(Ps, Row).

count_runs([], []).
count_runs([X|Xs], [X-N|Rest]) :-
    take_same(X, Xs, 1, N, Tail),
    count_runs(Tail, Rest).

take_same(X, [Y|Ys], N0, N, Tail) :- Y == X, !, N1 is N0 + 1, take_same(X, Ys, N1, N, Tail).
take_same(_, Tail, N, N, Tail).

%@ ?- svm_classify([[0,0],[0,1],[5,5],[5,6]], [a,a,b,b], [[0,0.5],[5,5.5]], P).
%@ P = [a, b].
