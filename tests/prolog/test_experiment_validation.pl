:- module(test_experiment_validation, [test_experiment_validation/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(filesex)).
:- use_module(library(plocrl/experiment)).
:- use_module(library(plocrl/results)).

/** <module> The runner with settings chosen by inner validation (lever 5)

The tiny real experiment of tests/prolog/fixtures_runner (2 classes x 3
PDIS x 2 frames, 2 trials) with settings(validate([...])): every job
records the chosen settings, which are one of the candidates and the one
of the highest validation score (the first of equals); the inner folds
hold out one training PDIS each, so they never contain a test frame of
the trial; a folder made with other candidates is not resumed.
*/

test_experiment_validation :-
    run_tests([experiment_validation]).

candidates([[noise=2, nodes=200], [noise=0, nodes=200, minacc=0.9]]).

tiny(Out, Settings, experiment(tiny_validated, Os)) :-
    module_property(test_experiment_validation, file(Here)),
    file_directory_name(Here, Dir),
    directory_file_path(Dir, 'fixtures_runner/experiments.pl', F),
    experiment_definition(F, tiny, experiment(tiny, Os0)),
    exclude([settings(_)]>>true, Os0, Os1),
    append(Os1, [settings(Settings), out(Out)], Os).

fresh_dir(D) :- tmp_file(plocrl_validated, D), make_directory(D).
remove_dir(D) :- catch(delete_directory_and_contents(D), _, true).

example_ids(File, Ids) :-
    read_file_to_terms(File, Facts, []),
    findall(Id, ( member(class(_, Rs), Facts), member(r(Id, _), Rs) ), Ids0),
    sort(Ids0, Ids).

:- begin_tests(experiment_validation).

test(chosen_settings_recorded, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    candidates(Cs),
    tiny(D, validate(Cs), Exp),
    experiment_run(Exp, [threads(2), quiet(true), verbose(false)],
                   report(_, Results, Done, Failed, _)),
    assertion(Failed == []),
    assertion(length(Done, 4)),
    forall(member(result(T, C, Ps), Results),
           ( memberchk(settings(S), Ps),
             assertion(memberchk(S, Cs)),
             memberchk(validation(Scores), Ps),
             assertion(length(Scores, 2)),
             findall(V, member(_-score(V, _), Scores), Vs),
             max_list(Vs, Max),
             once(member(First-score(Max, _), Scores)),
             assertion(S == First),
             memberchk(validation_cpu(VC), Ps),
             assertion(VC > 0),
             % the inner folds' frames are training frames of the trial
             format(atom(JD), '~w/trial_~w/~w', [D, T, C]),
             directory_file_path(JD, 'test.f', TF), directory_file_path(JD, 'test.n', TN),
             example_ids(TF, TP), example_ids(TN, TNs), append(TP, TNs, TestIds),
             forall(member(K, [1, 2]),
                    ( format(atom(VF), '~w/validation/fold_~w/test.f', [JD, K]),
                      assertion(exists_file(VF)),
                      example_ids(VF, VIds),
                      assertion(VIds \== []),
                      forall(member(I, VIds), assertion(\+ memberchk(I, TestIds))) )) )).

test(other_candidates_not_resumed, [setup(fresh_dir(D)), cleanup(remove_dir(D)),
                                    error(permission_error(resume, _, _), _)]) :-
    candidates(Cs),
    tiny(D, validate(Cs), Exp),
    experiment_run(Exp, [threads(2), quiet(true), verbose(false), max_jobs(1)], _),
    tiny(D, validate([[noise=2, nodes=200]]), Exp2),
    experiment_run(Exp2, [threads(2), quiet(true), verbose(false)], _).

test(bad_settings, [setup(fresh_dir(D)), cleanup(remove_dir(D)),
                    error(domain_error(non_empty_candidates, []), _)]) :-
    tiny(D, validate([]), Exp),
    experiment_run(Exp, [threads(1), quiet(true), verbose(false)], _).

:- end_tests(experiment_validation).
