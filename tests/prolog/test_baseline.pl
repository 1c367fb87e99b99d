:- module(test_baseline, [test_baseline/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/dataset)).
:- use_module(library(plocrl/split)).
:- use_module(library(plocrl/metrics)).
:- use_module(library(plocrl/baseline)).
:- use_module(library(plocrl/experiments_path)).
:- use_module(plocrl_experiments(baseline_evaluation)).
:- use_module(library(plocrl/scene_labels)).
:- use_module(library(plocrl/labelling)).

/** <module> Tests of library(plocrl/baseline), its evaluation (plocrl_experiments(baseline_evaluation)) and library(plocrl/scene_labels)

The SVM on a toy problem with a known answer; the descriptor of a real
crop; the baseline on the embedded uw-objects subset (three classes,
folder split); regions of osd learn0 and table_1 frame 60 assigned to
their annotated objects; the error contract of each.
*/

test_baseline :-
    run_tests([plocrl_baseline, plocrl_scene_labels]).

here(Dir) :-
    source_file(test_baseline:test_baseline, F),
    file_directory_name(F, Dir).

project(Rel, Path) :-
    here(Here),
    atomic_list_concat([Here, '/../../', Rel], P0),
    absolute_file_name(P0, Path).

shared(Rel, Path) :-
    (   getenv('PLOCRL_SHARED', S), S \== '' -> true
    ;   here(Here), atomic_list_concat([Here, '/../../../shared'], S)
    ),
    atomic_list_concat([S, '/data/', Rel], P0),
    absolute_file_name(P0, Path).

% Three classes of the embedded subset (data/uw-objects, 3 PDIS each).
small_scenes(Scenes) :-
    project('data/uw-objects', Root),
    dataset_scenes(dataset(small, [ root(Root), classes([ball, cereal_box, coffee_mug]),
                                    pattern('*_depthcrop.png'), crop(640, 480),
                                    companions([loc-'_loc.txt']), camera(kinect) ]),
                   Scenes).

:- begin_tests(plocrl_baseline).

test(toy_svm, Ps == [a, a, b, c]) :-
    svm_classify([[0,0],[0,1],[1,0],[5,5],[5,6],[6,5],[0,9],[1,9],[0,10]],
                 [a,a,a,b,b,b,c,c,c],
                 [[0.5,0.5],[0.2,0.8],[5.5,5.5],[0.5,9.5]], Ps).

test(toy_svm_choice, [true(Choice = svm(_, _, 1.0, 2))]) :-
    svm_classify([[0],[1],[10],[11]], [x,x,y,y], [f1,f2,f1,f2], [[0.5]], Ps, Choice),
    assertion(Ps == [x]).

test(toy_svm_grid, [true(C-G =:= 4-0.25)]) :-
    svm_classify([[0],[1],[10],[11]], [x,x,y,y], [], [[0.5]], [grid([4], [0.25])], _,
                 svm(C, G, _, _)).

test(svm_one_class, [error(domain_error(plocrl_parameters, _), _)]) :-
    svm_classify([[0],[1]], [x,x], [[0]], _).

test(svm_ragged, [error(domain_error(plocrl_parameters, _), _)]) :-
    svm_classify([[0,1],[1]], [x,y], [[0,1]], _).

test(svm_not_numbers, [error(type_error(float, abc), _)]) :-
    svm_classify([[abc],[1]], [x,y], [[0]], _).

test(descriptor_real_crop, [true(N == K)]) :-
    descriptor_names(Names),
    length(Names, K),
    assertion(K =:= 67),
    assertion(nth0(54, Names, obb_d1)),
    shared('uw-objects/ball/ball_1/ball_1_1_5_depthcrop.png', F),
    scene_descriptor(F, [camera(kinect)], V1),
    scene_descriptor(F, [camera(kinect)], V2),
    assertion(V1 == V2),
    length(V1, N),
    nth0(57, V1, Count),
    assertion(Count > 1000),
    nth0(61, V1, RobustD1),
    assertion(RobustD1 > 0.05), assertion(RobustD1 < 0.3).

test(descriptor_no_file, [error(existence_error(file, _), _)]) :-
    scene_descriptor('/no/such/frame_depthcrop.png', [], _).

% Folder split trial 1 (seed 1) on three classes: chance is 1/3.
test(small_subset_trial_1) :-
    small_scenes(Scenes),
    class_pdis(Scenes, CP),
    folder_split_trials(CP, [seed(1), trials(1)], Trials),
    baseline_run(Scenes, Trials, [], Results),
    assertion(length(Results, 3)),
    forall(member(R, Results),
           ( R = result(1, _, Ps),
             assertion(memberchk(rules(0), Ps)),
             assertion(memberchk(method(svm_baseline), Ps)) )),
    % Every test frame is counted once: positives over classes = test frames.
    Trials = [trial(1, Choice)],
    aggregate_all(count, ( member(scene(_, _, C, P, _), Scenes), memberchk(C-P, Choice) ), NTest),
    aggregate_all(sum(TP+FN), ( member(result(_, _, Ps), Results),
                                memberchk(tp(TP), Ps), memberchk(fn(FN), Ps) ), NPos),
    assertion(NPos =:= NTest),
    multiclass_accuracy(Results, _, pm(Acc, _)),
    assertion(Acc > 0.7).

test(baseline_trial_predictions) :-
    small_scenes(Scenes),
    partition([scene(_, _, _, P, _)]>>sub_atom(P, _, _, 0, '_1'), Scenes, Test0, Train),
    length(Test, 6), append(Test, _, Test0),
    baseline_trial(Train, Test, Predictions),
    assertion(length(Predictions, 6)),
    forall(member(prediction(Id, C, P), Predictions),
           ( assertion(memberchk(scene(Id, _, C, _, _), Test)),
             assertion(memberchk(P, [ball, cereal_box, coffee_mug])) )).

% A k-fold split: folds given by pdis_of replace the scenes' PDIS.
test(kfold_pdis_of) :-
    small_scenes(Scenes),
    findall(Id-C, member(scene(Id, _, C, _, _), Scenes), IC),
    kfold_split(IC, 3, [seed(1)], PdisOf, Trials),
    Trials = [T1|_],
    baseline_run(Scenes, [T1], [pdis_of(PdisOf)], Results),
    multiclass_accuracy(Results, _, pm(Acc, _)),
    assertion(Acc > 0.7).

test(deterministic) :-
    small_scenes(Scenes),
    class_pdis(Scenes, CP),
    folder_split_trials(CP, [seed(3), trials(2)], Trials),
    baseline_run(Scenes, Trials, [], R1),
    baseline_run(Scenes, Trials, [threads(1)], R2),
    maplist(without_time, R1, S1),
    maplist(without_time, R2, S2),
    assertion(S1 == S2).

without_time(result(T, C, Ps0), result(T, C, Ps)) :-
    exclude([P]>>(P = learn_time(_)), Ps0, Ps).

% The split file is shared with the runner: a second evaluation reads it.
test(evaluate_split_file, [setup(tmp_file(split, F)), cleanup(delete_file(F))]) :-
    project('data/uw-objects', Root),
    D = dataset(small, [ root(Root), classes([ball, coffee_mug]),
                         pattern('*_depthcrop.png'), crop(640, 480),
                         companions([loc-'_loc.txt']), camera(kinect) ]),
    baseline_evaluate(D, [trials(2), seed(5), split_file(F)], evaluation(R1, pm(A, _), PT, PC, Times)),
    assertion(exists_file(F)),
    read_split_file(F, _, Trials),
    assertion(length(Trials, 2)),
    assertion(length(PT, 2)),
    assertion(length(R1, 4)),
    assertion(A > 0.7),
    assertion(memberchk(ball-_, PC)),
    assertion(memberchk(total(_), Times)),
    baseline_evaluate(D, [trials(2), seed(99), split_file(F)], evaluation(R2, _, _, _, _)),
    maplist(without_time, R1, S1),
    maplist(without_time, R2, S2),
    assertion(S1 == S2).

test(bad_trial, [error(type_error(trial, foo), _)]) :-
    small_scenes(Scenes),
    baseline_run(Scenes, [foo], [], _).

:- end_tests(plocrl_baseline).

:- begin_tests(plocrl_scene_labels).

test(osd_learn0_objects) :-
    shared('osd/learn/learn0.pcd', F),
    scene_register(test_learn0, F, []),
    region_objects(test_learn0, Pairs),
    segment(test_learn0, Regions),
    pairs_keys(Pairs, Rs),
    assertion(Rs == Regions),
    pairs_values(Pairs, Objects),
    % The table is the first, largest region; both boxes (labels 20..,
    % 30..) are found.
    assertion(Objects = [0|_]),
    assertion(memberchk(2, Objects)),
    assertion(memberchk(3, Objects)),
    region_objects(test_learn0, [class(box)], Owners),
    assertion(Owners = [_-none|_]),
    assertion(\+ member(_-object(box, 0), Owners)),
    assertion(memberchk(r(test_learn0, 3)-object(box, 2), Owners)).

test(osd_examples) :-
    shared('osd/learn/learn0.pcd', F),
    scene_register(test_learn0, F, []),
    region_objects(test_learn0, [class(box)], Owners),
    object_examples(test_learn0, Owners, Examples),
    assertion(length(Examples, 2)),
    forall(member(example(test_learn0, box, Rs), Examples), assertion(Rs \== [])).

test(pcd_without_labels, [error(domain_error(scene_file, F), _)]) :-
    shared('pcl/table_scene_mug_stereo_textured.pcd', F),
    scene_register(test_mug, F, []),
    region_objects(test_mug, _).

test(depth_image_not_labelled, [error(domain_error(scene_file, _), _)]) :-
    project('data/uw-scenes/table_1/table_1_60_depth.png', F),
    scene_register(test_table_60, F, [camera(kinect)]),
    region_objects(test_table_60, _).

test(unregistered_scene, [error(existence_error(scene, no_such_scene_id), _)]) :-
    region_objects(no_such_scene_id, _).

test(table_1_60_boxes) :-
    project('data/uw-scenes/table_1/table_1_60_depth.png', F),
    scene_register(table_1_60, F, [camera(kinect)]),
    shared('uw-scenes/table_1/bboxes.csv', CSV),
    read_boxes_csv(CSV, All),
    scene_frame_boxes(table_1_60, All, Boxes),
    assertion(length(Boxes, 7)),
    region_boxes(table_1_60, Boxes, Pairs),
    segment(table_1_60, Regions),
    pairs_keys(Pairs, Rs),
    assertion(Rs == Regions),
    % The desk and the wall belong to no box; the objects' regions do.
    assertion(Pairs = [_-none|_]),
    include([_-O]>>(O \== none), Pairs, InBoxes),
    length(InBoxes, N),
    assertion(N >= 3),
    assertion(memberchk(_-object(cereal_box, 4), Pairs)),
    % Each owner is a box of the frame.
    forall(member(_-object(C, I), InBoxes), assertion(memberchk(box(60, C, I, _, _, _, _), Boxes))).

test(no_boxes_no_owners) :-
    project('data/uw-scenes/table_1/table_1_60_depth.png', F),
    scene_register(table_1_60, F, [camera(kinect)]),
    region_boxes(table_1_60, [], Pairs),
    forall(member(_-O, Pairs), assertion(O == none)).

test(bad_box, [error(type_error(box, box(60, cap)), _)]) :-
    project('data/uw-scenes/table_1/table_1_60_depth.png', F),
    scene_register(table_1_60, F, [camera(kinect)]),
    region_boxes(table_1_60, [box(60, cap)], _).

test(frame_of_id, [error(domain_error(frame_scene_id, learnx), _)]) :-
    shared('osd/learn/learn0.pcd', F),
    scene_register(learnx, F, []),
    scene_frame_boxes(learnx, [], _).

:- end_tests(plocrl_scene_labels).
