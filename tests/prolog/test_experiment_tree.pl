/*  The experiment runner with learner(tree) on real frames of the
    embedded uw-objects data (tests/prolog/fixtures_tree/experiments.pl):
    one tree job per trial, each class's result the tree's rules of that
    class and one-against-the-rest counts that add up to the tree's
    decisions, and the true multi-class decision equal to the tree's.
*/
:- module(test_experiment_tree, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(plocrl/experiment)).
:- use_module(library(plocrl/results)).
:- use_module(library(plocrl/classify)).
:- use_module(library(plocrl), [scene_registered/3]).

fixture(Name, Out, experiment(Name, Os)) :-
    module_property(test_experiment_tree, file(Here)),
    file_directory_name(Here, Dir),
    directory_file_path(Dir, 'fixtures_tree/experiments.pl', F),
    experiment_definition(F, Name, experiment(Name, Os0)),
    append(Os0, [out(Out)], Os).

:- dynamic run_dir/1.

run_once(Out, Results) :-
    (   run_dir(Out) -> true
    ;   tmp_file(plocrl_tree, Out), make_directory(Out),
        fixture(tree6, Out, Exp),
        experiment_run(Exp, [quiet(true), verbose(false)], _),
        assertz(run_dir(Out))
    ),
    results_load(Out, Results).

:- begin_tests(experiment_tree, [cleanup(( forall(retract(run_dir(D)),
                                                   delete_directory_and_contents(D)) ))]).

test(one_result_per_class_and_trial) :-
    run_once(_, Rs),
    findall(T-C, member(result(T, C, _), Rs), TCs),
    msort(TCs, Sorted),
    assertion(Sorted == [1-ball, 1-cereal_box, 1-spray, 1-water_bottle,
                         2-ball, 2-cereal_box, 2-spray, 2-water_bottle]),
    forall(member(result(_, _, Ps), Rs), assertion(memberchk(learner(tree), Ps))).

test(counts_are_one_decision_per_example) :-
    % per trial, TP + FN is each class's test set, and every test example
    % is predicted as exactly one class: the FP over the classes are the
    % FN over the classes (each error is one FN and one FP)
    run_once(_, Rs),
    forall(member(T, [1, 2]),
           ( findall(TP-FP-FN, ( member(result(T, _, Ps), Rs),
                                 memberchk(tp(TP), Ps), memberchk(fp(FP), Ps),
                                 memberchk(fn(FN), Ps) ), L),
             aggregate_all(sum(X), member(_-X-_, L), SFP),
             aggregate_all(sum(X), member(_-_-X, L), SFN),
             assertion(SFP =:= SFN),
             forall(member(result(T, _, Ps), Rs),
                    ( memberchk(tp(TP), Ps), memberchk(fn(FN), Ps), memberchk(tn(TN), Ps),
                      memberchk(fp(FP), Ps), memberchk(test_pos(NP), Ps),
                      memberchk(test_neg(NN), Ps),
                      assertion(TP + FN =:= NP), assertion(FP + TN =:= NN) )) )).

test(rules_are_not_ground_examples) :-
    run_once(_, Rs),
    forall(( member(result(_, C, Ps), Rs), memberchk(theory(Th), Ps), member(Cl, Th) ),
           ( Cl = (H :- _) -> assertion(H = class(C, _)), assertion(\+ ground(H))
           ; assertion(Cl = class(C, S)), assertion(var(S))
           )).

test(tree_and_log_written) :-
    run_once(Out, _),
    format(atom(Log), '~w/trial_1/multiclass_tree/aleph.log', [Out]),
    read_file_to_string(Log, S, []),
    once(sub_string(S, _, _, _, "is decided by:")),
    format(atom(TF), '~w/trial_1/ball/test.f', [Out]),
    format(atom(TN), '~w/trial_1/ball/test.n', [Out]),
    read_file_to_terms(TF, Pos, []), read_file_to_terms(TN, Neg, []),
    % the class's test positives and every other class's test example
    forall(member(E, Pos), assertion(E = class(ball, _))),
    forall(member(E, Neg), assertion(E = class(ball, _))),
    format(atom(AllF), '~w/trial_1/multiclass_tree/test.f', [Out]),
    read_file_to_terms(AllF, All, []),
    length(Pos, NP), length(Neg, NN), length(All, NA),
    assertion(NP + NN =:= NA).

test(decision_is_the_tree) :-
    % the rules of a tree exclude each other: the decision never sees two
    % classes fire nor none, and its accuracy is the tree's
    run_once(Out, Rs),
    directory_file_path(Out, 'decision_multiclass.csv', F),
    read_file_to_string(F, S, []),
    split_string(S, "\n", "\r", [_|Lines0]), exclude(==(""), Lines0, Lines),
    include([L]>>sub_string(L, 0, _, _, "1,"), Lines, [Row1|_]),
    split_string(Row1, ",", "", [_, NTe, Report, Nearest, _, Several, None|_]),
    assertion(Several == "0"), assertion(None == "0"),
    number_string(R, Report), number_string(N, Nearest), assertion(abs(R - N) < 1.0e-6),
    aggregate_all(sum(TP), ( member(result(1, _, Ps), Rs), memberchk(tp(TP), Ps) ), SumTP),
    number_string(NT, NTe),
    assertion(abs(SumTP / NT * 100 - N) < 0.01).

test(classify_with_the_trial_folder,
     [setup(( tmp_file(plocrl_tree_pic, P), make_directory(P) )),
      cleanup(delete_directory_and_contents(P))]) :-
    % the tree's rules classify a test frame of the run as the tree did:
    % the theory brings its spec's size library, the frame is segmented as
    % the experiment's frames were
    run_once(Out, Rs),
    directory_file_path(Out, trial_1, TD),
    load_theory(TD, Theory),
    theory_scene_options(TD, SOs),
    assertion(memberchk(min_region_base(10), SOs)),
    member(result(1, C, Ps), Rs), memberchk(tp(TP), Ps), TP > 0, !,
    format(atom(TF), '~w/trial_1/~w/test.f', [Out, C]),
    read_file_to_terms(TF, [class(C, [r(Id, _)|_])|_], []),
    scene_registered(Id, File, FOs),           % the run's manifest is loaded
    append(FOs, [out(P)], Os),
    classify_file(File, Theory, Os, classification(Decided, _, _, _, Details)),
    memberchk(fired(Fired), Details),
    assertion(Fired = [1-Decided]).           % one rule of one class fires

test(resumed_run_does_nothing) :-
    run_once(Out, Rs0),
    fixture(tree6, Out, Exp),
    experiment_run(Exp, [quiet(true), verbose(false)], report(_, Rs, Done, _, _)),
    assertion(Done == []),
    assertion(Rs =@= Rs0).

test(part_predicates_after_a_previous_run,
     [setup(( tmp_file(plocrl_tree9, Out), make_directory(Out) )),
      cleanup(delete_directory_and_contents(Out))]) :-
    % a previous run's spec libraries are visible from user (as after an
    % ablation's earlier variant): the part predicates are no features to
    % warm per region, and the tree9 run completes
    user:use_module(library(plocrl/adjacency)),
    user:use_module(library(plocrl/relative_size)),
    fixture(tree9, Out, Exp),
    experiment_run(Exp, [quiet(true), verbose(false)], report(_, Rs, _, Failed, _)),
    assertion(Failed == []),
    length(Rs, 4).

test(tree_settings_must_be_a_list, [error(domain_error(tree_settings_list, _))]) :-
    tmp_file(plocrl_tree_bad, Out),
    fixture(tree5, Out, experiment(N, Os0)),
    exclude([O]>>functor(O, settings, 1), Os0, Os1),
    append(Os1, [settings(validate([[minpos=2]]))], Os),
    call_cleanup(experiment_run(experiment(N, Os), [quiet(true), verbose(false)], _),
                 catch(delete_directory_and_contents(Out), _, true)).

:- end_tests(experiment_tree).
