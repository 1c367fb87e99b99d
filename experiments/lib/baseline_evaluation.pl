:- module(plocrl_baseline_evaluation,
          [ baseline_evaluate/3         % +Dataset, +Options, -Evaluation
          ]).
:- autoload(library(error), [must_be/2, domain_error/2]).
:- autoload(library(lists), [member/2]).
:- autoload(library(option), [option/2, option/3]).
:- autoload(library(plocrl/dataset), [dataset_scenes/2, class_pdis/2]).
:- autoload(library(plocrl/split), [folder_split/4, folder_split_trials/3, kfold_split/5]).
:- autoload(library(plocrl/metrics), [multiclass_accuracy/3, class_summary/3]).
:- autoload(library(plocrl/baseline), [baseline_run/4]).

/** <module> The SVM baseline alone on a dataset, with the runner's split

library(plocrl/baseline) is the SVM the product runs beside a learner
(`./plocrl learn --data`, library(plocrl/experiment_baseline)); this is
the experiment's view of it: the baseline by itself on a whole dataset,
split as the runner splits, with its accuracy and timings. Experiment
scaffolding, not library(plocrl): load it as
`use_module(plocrl_experiments(baseline_evaluation))` once
library(plocrl/experiments_path) (which declares that path) is loaded.
*/

%!  baseline_evaluate(+Dataset, +Options, -Evaluation) is det.
%
%   Runs the baseline on a dataset(Name, Options) term with the runner's
%   split: the random folder-based split (trials(N), default 10; seed(S),
%   default 1; drawn by library(plocrl/split) exactly as the runner draws
%   it, and read from / saved to split_file(File) when given, so that the
%   baseline and the learner share one split file), or split(kfold(K)).
%   Evaluation is evaluation(Results, MultiClass, PerTrial, PerClass,
%   Times): Results as baseline_run/4, MultiClass pm(Mean, Std) (fractions),
%   PerTrial Trial-Accuracy, PerClass Class-Summary (class_summary/3),
%   Times [descriptors(S), trials(S), total(S)] wall seconds. Other options
%   go to baseline_run/4 (threads(N), grid(Cs, Gs), folds(F)).
baseline_evaluate(Dataset, Options, evaluation(Results, MultiClass, PerTrial, PerClass, Times)) :-
    must_be(list, Options),
    get_time(T0),
    dataset_scenes(Dataset, Scenes),
    option(seed(Seed), Options, 1),
    option(split(Split), Options, folder),
    (   Split == folder
    ->  option(trials(NT), Options, 10),
        class_pdis(Scenes, CP),
        (   option(split_file(File), Options)
        ->  folder_split(File, CP, [seed(Seed), trials(NT)], Trials)
        ;   folder_split_trials(CP, [seed(Seed), trials(NT)], Trials)
        ),
        RunOs = Options
    ;   Split = kfold(K)
    ->  findall(Id-C, member(scene(Id, _, C, _, _), Scenes), IC),
        kfold_split(IC, K, [seed(Seed)], PdisOf, Trials),
        RunOs = [pdis_of(PdisOf)|Options]
    ;   domain_error(split, Split)
    ),
    baseline_run(Scenes, Trials, [descriptor_time(DT)|RunOs], Results),
    get_time(T1),
    multiclass_accuracy(Results, PerTrial, MultiClass),
    findall(C, member(scene(_, _, C, _, _), Scenes), Cs0),
    sort(Cs0, Classes),
    findall(C-S, ( member(C, Classes), class_summary(Results, C, S) ), PerClass),
    Total is T1 - T0,
    TrialTime is Total - DT,
    Times = [descriptors(DT), trials(TrialTime), total(Total)].

%@ ?- dataset('experiments/datasets.pl', uw_objects, D),
%@    baseline_evaluate(D, [trials(10), seed(1)], evaluation(_, Acc, _, _, Times)).
%@ Acc = pm(0.9369038884812912, 0.05289255587622861),
%@ Times = [descriptors(3.23), trials(4.62), total(7.85)].   % seconds, 2 cores
