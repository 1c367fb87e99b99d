:- module(plocrl_experiment_baseline,
          [ experiment_baseline/4       % +Prepared, +Out, +RunOptions, -Results
          ]).
:- autoload(library(error), [must_be/2]).
:- autoload(library(option), [option/3]).
:- autoload(library(lists), [member/2]).
:- autoload(library(plocrl/experiment), [experiment_prepared/3]).
:- autoload(library(plocrl/dataset), [dataset_action/2]).
:- autoload(library(plocrl/results), [results_load/2, result_save/2, write_file_atomically/2]).
:- autoload(library(plocrl/baseline), [baseline_run/4]).
:- autoload(library(plocrl/object_baseline), [object_baseline_run/4]).

/** <module> The non-relational baseline on an experiment's own frames and split

The SVM baseline is compared with a learner only when both see the same
test frames: experiment_baseline/4 runs it on what
library(plocrl/experiment)'s experiment_prepare/3 made (the frames used,
without those skipped as unreadable, and the trials of its split file):
library(plocrl/baseline) for frames (action `auto`),
library(plocrl/object_baseline) for the objects of labelled scenes.
The results are saved in a folder of their own, with a done.pl marker,
so a rerun loads them instead of computing them again.
*/

%!  experiment_baseline(+Prepared, +Out, +RunOptions, -Results) is det.
%
%   Results of the baseline on Prepared's frames and trials, one
%   result(Trial, Class, Properties) per trial and class
%   (baseline_run/4's), saved in the folder Out (absolute; created) with
%   Out/done.pl, or loaded from there when done.pl exists. RunOptions:
%   threads(N) (default 2).
experiment_baseline(Prep, Out, RunOs, Results) :-
    must_be(atom, Out),
    directory_file_path(Out, 'done.pl', Done),
    (   exists_file(Done)
    ->  results_load(Out, Results)
    ;   get_time(T0),
        experiment_prepared(Prep, trials, Trials),
        experiment_prepared(Prep, pdis_of, PO),
        experiment_prepared(Prep, dataset, Dataset),
        experiment_prepared(Prep, name, Name),
        dataset_action(Dataset, Action),
        (   Action == auto
        ->  experiment_prepared(Prep, scenes, Scenes),
            option(threads(T), RunOs, 2),
            baseline_run(Scenes, Trials, [pdis_of(PO), threads(T)], Results)
        ;   experiment_prepared(Prep, examples, Es),
            object_baseline_run(Es, PO, Trials, Results)
        ),
        get_time(T1), Secs is T1 - T0,
        make_directory_path(Out),
        forall(member(R, Results), result_save(Out, R)),
        write_file_atomically(Done, write_term_line(baseline(Name, Action, seconds(Secs))))
    ).

write_term_line(T, S) :- format(S, '~q.~n', [T]).

%@ ?- experiment_definition('experiments/experiments.pl', demo, Exp),
%@    experiment_prepare(Exp, [precompute(false)], Prep),
%@    experiment_baseline(Prep, '/tmp/demo_baseline', [], Rs),
%@    multiclass_accuracy(Rs, _, Acc).
